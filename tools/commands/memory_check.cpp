// memory_check.cpp: a command refuses a scene whose specimen cannot fit this machine's memory
// (scenes/specimen_memory.hpp), with the estimate in the message, before anything is built.
#include <iostream>

#include "scenes/specimen_memory.hpp"
#include "tools/commands/commands.hpp"

namespace gf::cli {

bool scene_fits_memory(const SceneDescription& scene, const std::string& command) {
  const SpecimenMemory m = judge_specimen_memory(scene);
  if (!m.warning.empty())
    std::cerr << command << ": warning: " << scene.source_file << ": " << m.warning << '\n';
  if (m.refusal.empty()) return true;
  std::cerr << command << ": " << scene.source_file << ": " << m.refusal << '\n';
  return false;
}

}  // namespace gf::cli
