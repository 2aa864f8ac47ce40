// scene_keys.cpp: keys set in the resolved scene text, checked by the scene parser.
#include "tools/diagnosis/scene_keys.hpp"

#include <toml++/toml.h>

#include <cstdint>
#include <sstream>

#include "scenes/scene_file.hpp"

namespace gf::diagnosis {

SceneDescription with_scene_keys(const SceneDescription& scene, const SceneKeys& keys) {
  if (keys.empty()) return scene;
  toml::table root = toml::parse(write_scene(scene));  // the writer's text always parses
  for (const SceneKey& k : keys) {
    toml::table* table = &root;
    std::istringstream path(k.table);
    for (std::string part; std::getline(path, part, '.');) {
      auto [it, inserted] = table->insert(part, toml::table{});
      table = it->second.as_table();
      if (!table) throw SceneError("scene key [" + k.table + "]: '" + part + "' is not a table");
    }
    if (k.integer)
      table->insert_or_assign(k.key, static_cast<int64_t>(k.value));
    else
      table->insert_or_assign(k.key, k.value);
  }
  std::ostringstream text;
  text << root << '\n';
  // The text is generated, so a line number in it would point nowhere: a refusal names the scene
  // file and the keys set on it, then the parser's key and what it expected.
  const std::string generated = "(generated scene)";
  try {
    SceneDescription out = parse_scene_text(text.str(), generated);
    out.source_file = scene.source_file;
    return out;
  } catch (const SceneError& e) {
    std::string why = e.what();
    if (why.rfind(generated + ":", 0) == 0) why = why.substr(why.find(": ", generated.size()) + 2);
    throw SceneError((scene.source_file.empty() ? std::string("the diagnosis scene") : scene.source_file) +
                     " with " + describe(keys) + ": " + why);
  }
}

std::string describe(const SceneKeys& keys) {
  std::ostringstream out;
  out.precision(6);
  for (size_t n = 0; n < keys.size(); ++n) {
    if (n == 0 || keys[n].table != keys[n - 1].table)
      out << (n ? ", " : "") << '[' << keys[n].table << "] ";
    else
      out << ", ";
    out << keys[n].key << " = " << keys[n].value;
  }
  return out.str();
}

}  // namespace gf::diagnosis
