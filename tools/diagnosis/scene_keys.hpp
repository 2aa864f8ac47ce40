// scene_keys.hpp: how a cause writes its extension into a scene. A cause names scene-file keys
// (scenes/README.md), e.g. [platens] friction or [extensions.rate] strength_log_slope; they are
// set in the resolved scene text (write_scene) with toml++, tables created as needed, and the
// text is parsed back by the scene parser, which checks every key like any scene file's. A value
// it refuses (e.g. a temperature whose WLF shift is beyond |log10 a_T| <= 300) makes it throw
// SceneError, naming the key and what was expected: a cause whose keys it refuses at some test
// is not simulated directly.
#pragma once
#include <string>
#include <vector>

#include "scenes/scene.hpp"

namespace gf::diagnosis {

struct SceneKey {
  std::string table;  // dotted table path, e.g. "extensions.rate"
  std::string key;    // e.g. "strength_log_slope"
  double value = 0.0;
  bool integer = false;  // written as a TOML integer (seeds)
};
using SceneKeys = std::vector<SceneKey>;

// The scene with the keys set; throws SceneError if the parser rejects one: "SCENE with [table]
// key = value, ...: table.key: what was expected" (no line: the text it parses is generated).
SceneDescription with_scene_keys(const SceneDescription& scene, const SceneKeys& keys);

// "[platens] friction = 0.2, [extensions.rate] strength_log_slope = 0.03" (for reports).
std::string describe(const SceneKeys& keys);

}  // namespace gf::diagnosis
