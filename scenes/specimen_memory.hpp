// specimen_memory.hpp: whether a scene's specimen fits this machine's memory, judged before
// anything is built (a run that fails with bad_alloc after minutes of genesis, or a check that
// says "ok" to it, is the failure this prevents). The estimate is estimate_specimen_size()
// (scenes/specimen_builder.hpp); the memory is MemTotal of /proc/meminfo, or the process's
// cgroup limit if lower. Above MemAvailable (memory other processes use now) it only warns.
#pragma once
#include <string>

#include "scenes/scene.hpp"

namespace gf {

struct SpecimenMemory {
  std::string
      refusal;  // "KEY: the specimen would have about N balls and need ... (expected ...)"; empty: fits
  std::string warning;  // set when it fits the machine but not the memory available now
};

// Throws MeshFileError for a bad mesh grain (its file is read for the estimate).
SpecimenMemory judge_specimen_memory(const SceneDescription& scene);

}  // namespace gf
