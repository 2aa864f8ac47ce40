// test_scene_file.cpp: scene files: the paper scene equals the built-in default, round trip
// (write, load: same description and same world), extends, and one test per error class with
// the message (file, line, key, what was expected) checked.
#include <catch2/catch.hpp>

#include "scratch.hpp"
#include "small_scene.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "scenes/scene_file.hpp"
#include "scenes/specimen_builder.hpp"

namespace {

namespace fs = std::filesystem;

const fs::path kPaper = fs::path(GRAINFRAC_SOURCE_DIR) / "scenes/paper/intact.toml";

fs::path scratch(const std::string& name, const std::string& text) {
  const fs::path dir = gf::test::scratch_root() / "grainfrac_scene_tests";
  fs::create_directories(dir);
  fs::path p = dir / name;
  std::ofstream(p) << text;
  return p;
}

// A valid small scene; `extra` is appended (later keys of a table must not repeat earlier ones).
const std::string& kSmall = gf::test::kSmallScene;

std::string error_of(const std::string& text, const std::string& name = "bad.toml") {
  try {
    gf::parse_scene_text(text, name);
  } catch (const gf::SceneError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("the paper scene file equals the built-in default scene", "[scene]") {
  const gf::SceneDescription file = gf::load_scene_file(kPaper);
  CHECK(gf::write_scene(file) == gf::write_scene(gf::paper_intact_scene()));
  CHECK(file.packing.radius_min == 0.20e-3);
  CHECK(file.materials.bond.tensile_strength == 11.2e6);
}

TEST_CASE("a written scene loads back to the same description and the same world", "[scene]") {
  const std::string text = kSmall + R"(
[[joint]]
name = "mid"
point_mm = [0.0, 0.0, 1.5]
normal = [0.0, 1.0, 1.0]
extent = "disc"
radius_mm = 1.0
activated_ratio = 0.3
dilation_deg = 3.0
)";
  const gf::SceneDescription a = gf::parse_scene_text(text, "a.toml");
  const std::string written = gf::write_scene(a);
  const gf::SceneDescription b = gf::parse_scene_text(written, "b.toml");
  CHECK(gf::write_scene(b) == written);
  CHECK(b.joints.at(0).dilation == a.joints.at(0).dilation);  // deg -> rad -> deg exact
  CHECK(b.grain.height == a.grain.height);
  gf::SceneDescription a0 = a, b0 = b;  // the world without the joint: genesis only
  a0.joints.clear();
  b0.joints.clear();
  gf::World wa, wb;
  gf::build_specimen(wa, a0);
  gf::build_specimen(wb, b0);
  REQUIRE(wa.particles.size() == wb.particles.size());
  bool same = wa.bonds.size() == wb.bonds.size();
  for (size_t p = 0; same && p < wa.particles.size(); ++p)
    same = wa.particles.position[p].x == wb.particles.position[p].x &&
           wa.particles.position[p].y == wb.particles.position[p].y &&
           wa.particles.position[p].z == wb.particles.position[p].z &&
           wa.particles.radius[p] == wb.particles.radius[p];
  CHECK(same);
}

TEST_CASE("extends: a defect scene is the intact scene plus a joint plane", "[scene]") {
  const fs::path base = scratch("base.toml", kSmall);
  const fs::path defect = scratch("defect.toml", R"(extends = "base.toml"
name = "defect"
[packing]
seed = 9
[[joint]]
point_mm = [0.0, 0.0, 1.5]
normal = [0.0, 0.0, 1.0]
activated_ratio = 0.25
)");
  const gf::SceneDescription s = gf::load_scene_file(defect);
  CHECK(s.name == "defect");
  CHECK(s.packing.seed == 9);
  CHECK(s.packing.porosity == 0.3);  // inherited
  REQUIRE(s.joints.size() == 1);
  CHECK(s.joints[0].activated_ratio == 0.25);
  CHECK(s.output.folder == "runs/defect");
  const fs::path cycle = scratch("cycle.toml", "extends = \"cycle.toml\"\n");
  CHECK_THROWS_WITH(gf::load_scene_file(cycle), Catch::Contains("cycle"));
  const fs::path missing = scratch("missing.toml", "extends = \"nowhere.toml\"\n");
  CHECK_THROWS_WITH(gf::load_scene_file(missing),
                    Catch::Contains("nowhere.toml: cannot open") && Catch::Contains("missing.toml:1"));
}

TEST_CASE("scene errors name the file, the line and the key", "[scene]") {
  // unknown key (a misspelling must not be ignored)
  CHECK_THAT(error_of(kSmall + "radius_mx_mm = 0.3\n"),
             Catch::Contains("bad.toml:11: packing.radius_mx_mm: unknown key in [packing]"));
  CHECK_THAT(error_of(kSmall + "[grains]\nshape = \"box\"\n"),
             Catch::Contains("bad.toml:11: grains: unknown key or section"));
  // wrong type
  CHECK_THAT(error_of(kSmall + "bond_gap_ratio = \"small\"\n"),
             Catch::Contains("bad.toml:11: packing.bond_gap_ratio: expected a number >= 0, got a string"));
  CHECK_THAT(error_of(kSmall + "[output]\nvtk = 1\n"),
             Catch::Contains("bad.toml:12: output.vtk: expected true or false, got an integer"));
  CHECK_THAT(error_of(kSmall + "[[joint]]\npoint_mm = [0, 0]\nnormal = [0, 0, 1]\nactivated_ratio = 0.1\n"),
             Catch::Contains("bad.toml:12: joint.point_mm: expected an array of 3 numbers"));
  // missing required values
  CHECK_THAT(error_of("[grain]\nshape = \"hex_prism\"\nside_mm = 2.0\n[packing]\nradius_min_mm = 0.2\n"
                      "radius_ratio = 1.5\nporosity = 0.3\n"),
             Catch::Contains("bad.toml:1: grain.height_mm: missing required key"));
  CHECK_THAT(error_of(kSmall + "[[joint]]\nnormal = [0, 0, 1]\nactivated_ratio = 0.1\n"),
             Catch::Contains("bad.toml:11: joint.point_mm: missing required key in [[joint]]"));
  // physically impossible values
  CHECK_THAT(error_of(kSmall + "[material]\nfriction = -0.5\n"),
             Catch::Contains("bad.toml:12: material.friction: expected a number >= 0, got -0.5"));
  std::string neg = kSmall;
  neg.replace(neg.find("radius_min_mm = 0.2"), 19, "radius_min_mm = -0.2");
  CHECK_THAT(error_of(neg),
             Catch::Contains("bad.toml:7: packing.radius_min_mm: expected a number > 0, got -0.2"));
  std::string por = kSmall;
  por.replace(por.find("porosity = 0.3"), 14, "porosity = 1.3");
  CHECK_THAT(error_of(por),
             Catch::Contains("bad.toml:9: packing.porosity: expected a number in (0, 1), got 1.3"));
  CHECK_THAT(
      error_of(kSmall + "[[joint]]\npoint_mm = [0, 0, 1]\nnormal = [0, 0, 1]\nactivated_ratio = 1.5\n"),
      Catch::Contains("bad.toml:14: joint.activated_ratio: expected a number in [0, 1], got 1.5"));
  CHECK_THAT(
      error_of(kSmall + "[[joint]]\npoint_mm = [0, 0, 9]\nnormal = [0, 0, 1]\nactivated_ratio = 0.1\n"),
      Catch::Contains("bad.toml:11: joint.point_mm: the plane of joint 'joint1' misses the grain"));
  CHECK_THAT(error_of(kSmall + "[grain]\n"), Catch::Contains("bad.toml:11"));  // table defined twice
  std::string big = kSmall;
  big.replace(big.find("radius_min_mm = 0.2"), 19, "radius_min_mm = 0.9");
  CHECK_THAT(error_of(big), Catch::Contains("bad.toml:7: packing.radius_min_mm: balls too large"));
  CHECK_THAT(error_of(kSmall + "[grain]\nperforated = true\n", "holes.toml"),
             Catch::Contains("holes.toml:11"));
  CHECK_THAT(error_of("[grain]\nshape = \"sphere\"\n"),
             Catch::Contains("bad.toml:2: grain.shape: expected one of \"hex_prism\""));
  // TOML syntax
  CHECK_THAT(error_of("[grain\n"), Catch::Contains("bad.toml:1: TOML syntax"));
}

TEST_CASE("grainfrac check exits 2 on a bad scene and 0 on the paper scene", "[scene][cli]") {
  const fs::path bad = scratch("cli_bad.toml", kSmall + "porosty = 0.3\n");
  const std::string bin = GRAINFRAC_BINARY;
  CHECK(std::system((bin + " check " + kPaper.string() + " > /dev/null").c_str()) == 0);
  const int rc = std::system((bin + " check " + bad.string() + " 2> /dev/null").c_str());
  CHECK(WEXITSTATUS(rc) == 2);
}
