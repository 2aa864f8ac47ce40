// cmd_check.cpp: `grainfrac check SCENE...`: validates scene files without running them; prints
// each resolved scene's key figures, or the first error (file, line, key) with exit code 2.
// A mesh grain's file is read and its level set built, so a bad mesh fails here too.
#include <cstdio>
#include <iostream>
#include <memory>
#include <vector>

#include "scenes/genesis.hpp"
#include "scenes/grain_shape.hpp"
#include "scenes/mesh_level_set.hpp"
#include "scenes/specimen_builder.hpp"
#include "scenes/scene_file.hpp"
#include "tools/commands/commands.hpp"

namespace gf::cli {
namespace {

int check(const std::vector<std::string>& files, bool print) {
  for (const auto& f : files) {
    try {
      const SceneDescription s = load_scene_file(f);
      if (print) {
        std::printf("%s", write_scene(s).c_str());
        continue;
      }
      size_t balls = 0;  // a mesh is read and its level set built before "ok" is printed
      if (s.grain.shape != "lattice") {
        const GrainShape g = scene_grain_shape(s.grain);
        balls = genesis_ball_count(s.packing, g.vessel_area * g.height());
      }
      std::printf("%s: ok: scene '%s', shape %s, %zu joint plane(s)", f.c_str(), s.name.c_str(),
                  s.grain.shape.c_str(), s.joints.size());
      if (balls > 0) std::printf(", about %zu balls", balls);
      std::printf("\n");
    } catch (const SceneError& e) {
      std::cerr << "grainfrac check: " << e.what() << '\n';
      return kExitBadInput;
    } catch (const MeshFileError& e) {
      std::cerr << "grainfrac check: " << f << ": grain.mesh_file: " << e.what() << '\n';
      return kExitBadInput;
    }
  }
  return 0;
}

}  // namespace

Runner add_check_command(CLI::App& app) {
  auto files = std::make_shared<std::vector<std::string>>();
  auto print = std::make_shared<bool>(false);
  auto* cmd = app.add_subcommand("check", "validate scene files without running them");
  cmd->add_option("scene", *files, "scene file(s)")->required();
  cmd->add_flag("--print", *print, "print the resolved scene (extends applied) as TOML");
  return [cmd, files, print]() { return *cmd ? check(*files, *print) : -1; };
}

}  // namespace gf::cli
