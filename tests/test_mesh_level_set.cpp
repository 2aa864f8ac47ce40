// test_mesh_level_set.cpp: grain shapes from triangle meshes: the generated seven-hole rosette
// grain is closed with the analytic volume, the shipped mesh is what the generator makes, STL
// (ascii and binary) and OBJ readers, the level set against the analytic perforated prism, bad
// files rejected with the file named (exit code 2 through the CLI), and genesis filling a mesh.
#include <catch2/catch.hpp>

#include "scratch.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>

#include "scenes/genesis.hpp"
#include "scenes/grain_mesh.hpp"
#include "scenes/grain_shape.hpp"
#include "scenes/mesh_level_set.hpp"

using namespace gf;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path dir = gf::test::scratch_root() / "grainfrac_test_mesh";
  fs::create_directories(dir);
  return dir / name;
}

void write_text(const fs::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary) << text;
}

// Unit cube [0,1]^3 as 12 outward triangles.
TriangleMesh unit_cube() {
  TriangleMesh m;
  for (int k = 0; k < 8; ++k)
    m.vertices.push_back({double(k & 1), double((k >> 1) & 1), double((k >> 2) & 1)});
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

std::string ascii_stl(const TriangleMesh& m) {
  std::ostringstream s;
  s << "solid cube\n";
  for (const auto& t : m.triangles) {
    s << "  facet normal 0 0 0\n    outer loop\n";
    for (uint32_t v : t)
      s << "      vertex " << m.vertices[v].x << ' ' << m.vertices[v].y << ' ' << m.vertices[v].z << '\n';
    s << "    endloop\n  endfacet\n";
  }
  s << "endsolid cube\n";
  return s.str();
}

std::string binary_stl(const TriangleMesh& m) {
  std::string b(80, ' ');
  const uint32_t n = static_cast<uint32_t>(m.triangles.size());
  b.append(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : m.triangles) {
    float rec[12] = {0, 0, 0};
    for (int k = 0; k < 3; ++k) {
      rec[3 + 3 * k] = float(m.vertices[t[k]].x);
      rec[4 + 3 * k] = float(m.vertices[t[k]].y);
      rec[5 + 3 * k] = float(m.vertices[t[k]].z);
    }
    b.append(reinterpret_cast<const char*>(rec), 48);
    b.append(2, '\0');
  }
  return b;
}

std::string error_of(const fs::path& file) {
  try {
    make_mesh_grain_shape(file);
  } catch (const MeshFileError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("rosette grain mesh is closed and has the analytic volume", "[mesh][unit]") {
  const RosetteGrainSettings s;
  const TriangleMesh m = make_rosette_grain_mesh(s);
  REQUIRE_NOTHROW(check_solid_mesh(m, "generated"));
  // Inscribed hole polygons (48 sides) lose 0.29 % of the hole area and the 24-chord scallops
  // about 0.04 mm^2: together below 0.1 % of the 68 mm^2 section; tolerance 0.2 %.
  CHECK(mesh_volume(m) == Approx(rosette_section_area(s) * s.height).epsilon(2e-3));
  CHECK_THROWS_AS(make_rosette_grain_mesh([] {
                    RosetteGrainSettings b;
                    b.hole_circle_radius = 4.6;
                    return b;
                  }()),
                  std::invalid_argument);
}

TEST_CASE("the shipped rosette mesh is the generator's output", "[mesh]") {
  // scenes/meshes/seven_hole_rosette.obj is written by `grainfrac mesh`; regenerate and compare.
  const fs::path shipped = fs::path(GRAINFRAC_SOURCE_DIR) / "scenes/meshes/seven_hole_rosette.obj";
  const fs::path fresh = scratch("rosette.obj");
  write_obj(fresh, make_rosette_grain_mesh({}), rosette_mesh_comment({}));
  std::ifstream a(shipped), b(fresh);
  REQUIRE(a.good());
  std::stringstream sa, sb;
  sa << a.rdbuf();
  sb << b.rdbuf();
  CHECK(sa.str() == sb.str());
}

TEST_CASE("mesh readers: ascii STL, binary STL and OBJ give the same solid", "[mesh][unit]") {
  const TriangleMesh cube = unit_cube();
  write_text(scratch("cube_ascii.stl"), ascii_stl(cube));
  write_text(scratch("cube_binary.stl"), binary_stl(cube));
  write_obj(scratch("cube.obj"), cube, "cube");
  for (const char* name : {"cube_ascii.stl", "cube_binary.stl", "cube.obj"}) {
    CAPTURE(name);
    const TriangleMesh m = read_triangle_mesh(scratch(name));
    CHECK(m.vertices.size() == 8);  // STL facets welded
    CHECK(m.triangles.size() == 12);
    CHECK_NOTHROW(check_solid_mesh(m, name));
    CHECK(mesh_volume(m) == Approx(1.0).epsilon(1e-12));
    MeshGrainSettings set;
    set.scale = 1e-3;
    const GrainShape g = make_mesh_grain_shape(scratch(name), set);
    CHECK(g.volume == Approx(1e-9).epsilon(1e-12));
    CHECK(g.vessel_area == Approx(1e-6).epsilon(1e-12));
    CHECK(g.side_walls.size() == 4);
    CHECK(g.signed_distance({0.5e-3, 0.5e-3, 0.5e-3}) < 0.0);
    CHECK(g.signed_distance({1.5e-3, 0.5e-3, 0.5e-3}) > 0.0);
  }
}

TEST_CASE("mesh level set agrees with the analytic perforated prism", "[mesh][analytic]") {
  // The rosette generator with a flat face (depth 0) is the analytic perforated hex prism of
  // scenes/grain_shape.hpp up to the hole polygons (sagitta 0.001 mm). At points farther than two
  // voxels from the analytic surface the signs must agree everywhere; near a flat cap the level
  // set is a linear field sampled trilinearly, so its value is the distance to within float
  // rounding and the narrow-band construction (tolerance a quarter voxel).
  RosetteGrainSettings r;
  r.scallop_depth = 0.0;
  write_obj(scratch("flat.obj"), make_rosette_grain_mesh(r), "flat");
  MeshGrainSettings set;
  set.voxel = 0.1e-3;
  const GrainShape mesh = make_mesh_grain_shape(scratch("flat.obj"), set);
  GrainSpec spec;
  spec.perforated = true;
  spec.hole_diameter = r.hole_diameter * 1e-3;
  spec.hole_circle_radius = r.hole_circle_radius * 1e-3;
  const GrainShape exact = make_grain_shape(spec);
  CHECK(mesh.vessel_area == Approx(exact.vessel_area).epsilon(1e-9));  // hull = hexagon
  CHECK(mesh.volume == Approx(exact.volume).epsilon(2e-3));            // hole polygons
  CHECK(mesh.lo.z == 0.0);
  CHECK(mesh.hi.z == Approx(exact.hi.z).epsilon(1e-12));
  std::mt19937_64 rng(11);
  auto uniform = [&](double a, double b) { return a + (b - a) * double(rng() >> 11) * 0x1.0p-53; };
  size_t tested = 0, agree = 0;
  for (int k = 0; k < 20000; ++k) {
    const Vec3 x{uniform(-6e-3, 6e-3), uniform(-6e-3, 6e-3), uniform(-1e-3, 12.4e-3)};
    const double d = exact.signed_distance(x);
    if (std::fabs(d) < 2 * set.voxel) continue;
    ++tested;
    agree += (mesh.signed_distance(x) < 0) == (d < 0);
  }
  CHECK(tested > 10000);
  CHECK(agree == tested);
  for (double depth : {0.5, 1.5, 2.5}) {  // below the top cap, between the holes
    const Vec3 x{1.3e-3, 1.3e-3 * std::tan(0.5), 11.4e-3 - depth * set.voxel};
    CHECK(mesh.signed_distance(x) == Approx(-depth * set.voxel).margin(0.25 * set.voxel));
  }
}

TEST_CASE("rosette mesh: the scallops are carved, the lobes are solid", "[mesh]") {
  const RosetteGrainSettings r;
  MeshGrainSettings set;
  set.voxel = 0.1e-3;
  const GrainShape g =
      make_mesh_grain_shape(fs::path(GRAINFRAC_SOURCE_DIR) / "scenes/meshes/seven_hole_rosette.obj", set);
  const double apothem = r.side * std::sqrt(3.0) / 2.0;  // mm
  const double mid = 0.5 * r.height * 1e-3;
  auto at = [&](double radius_mm, double deg) {
    const double a = deg * 3.14159265358979323846 / 180.0;
    return Vec3{radius_mm * 1e-3 * std::cos(a), radius_mm * 1e-3 * std::sin(a), mid};
  };
  CHECK(g.signed_distance(at(apothem - 0.25, 30)) > 0.0);        // inside the hexagon, in the scallop
  CHECK(g.signed_distance(at(apothem - 0.8, 30)) < 0.0);         // below the scallop
  CHECK(g.signed_distance(at(r.side - 0.3, 0)) < 0.0);           // corner lobe
  CHECK(g.signed_distance(at(0.0, 0)) > 0.0);                    // central perforation
  CHECK(g.signed_distance(at(r.hole_circle_radius, 60)) > 0.0);  // an outer perforation
  CHECK(g.cross_section * 1e6 == Approx(rosette_section_area(r)).epsilon(2e-3));
}

TEST_CASE("bad mesh files are rejected with the file named", "[mesh][errors]") {
  const TriangleMesh cube = unit_cube();
  CHECK_THAT(error_of(scratch("nope.stl")), Catch::Contains("nope.stl") && Catch::Contains("cannot open"));
  write_text(scratch("empty.obj"), "");
  CHECK_THAT(error_of(scratch("empty.obj")), Catch::Contains("empty.obj") && Catch::Contains("empty"));
  write_text(scratch("cube.ply"), "ply\n");
  CHECK_THAT(error_of(scratch("cube.ply")), Catch::Contains("unknown mesh format '.ply'"));
  std::string bad = ascii_stl(cube);
  bad.replace(bad.find("vertex"), 6, "vertx");
  write_text(scratch("typo.stl"), bad);
  CHECK_THAT(error_of(scratch("typo.stl")),  // the line, not its word (the file may be anything)
             Catch::Contains("typo.stl', line 4") && Catch::Contains("not an ascii STL keyword"));
  std::string trunc = binary_stl(cube);
  trunc.resize(trunc.size() - 10);
  trunc[0] = 'x';  // not "solid": must be binary, and the size is wrong
  write_text(scratch("trunc.stl"), trunc);
  CHECK_THAT(error_of(scratch("trunc.stl")), Catch::Contains("binary STL (size 84 + 50 n"));
  write_text(scratch("index.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
  CHECK_THAT(error_of(scratch("index.obj")),
             Catch::Contains("index.obj', line 4") && Catch::Contains("out of range"));
  TriangleMesh open = cube;
  open.triangles.pop_back();
  write_obj(scratch("open.obj"), open, "open");
  CHECK_THAT(error_of(scratch("open.obj")), Catch::Contains("not closed: 3 edges"));
  TriangleMesh flipped = cube;
  std::swap(flipped.triangles[0][1], flipped.triangles[0][2]);
  write_obj(scratch("flipped.obj"), flipped, "flipped");
  CHECK_THAT(error_of(scratch("flipped.obj")), Catch::Contains("inconsistent orientation"));
}

TEST_CASE("grainfrac mesh --check exits 2 on a bad mesh and 0 on a good one", "[mesh][cli]") {
  write_text(scratch("broken.stl"), "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0\n");
  const std::string bin = GRAINFRAC_BINARY;
  const int bad =
      std::system((bin + " mesh --check " + scratch("broken.stl").string() + " > /dev/null 2>&1").c_str());
  CHECK(WEXITSTATUS(bad) == 2);
  write_obj(scratch("ok.obj"), unit_cube(), "cube");
  const int good =
      std::system((bin + " mesh --check " + scratch("ok.obj").string() + " > /dev/null 2>&1").c_str());
  CHECK(WEXITSTATUS(good) == 0);
}

TEST_CASE("grainfrac check reads a mesh grain's file and exits 2 when it is bad", "[mesh][cli]") {
  write_text(scratch("broken.stl"), "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0\n");
  write_obj(scratch("ok.obj"), unit_cube(), "cube");
  const auto scene = [](const char* mesh) {
    const fs::path f = scratch(std::string("scene_") + mesh + ".toml");
    write_text(f, std::string("name = \"m\"\n[grain]\nshape = \"mesh\"\nmesh_file = \"") + mesh +
                      "\"\n[packing]\nradius_min_mm = 0.05\nradius_ratio = 1.5\nporosity = 0.3\n");
    return f.string();
  };
  const std::string bin = GRAINFRAC_BINARY;
  const fs::path log = scratch("check.log");
  const int bad =
      std::system((bin + " check " + scene("broken.stl") + " > " + log.string() + " 2>&1").c_str());
  CHECK(WEXITSTATUS(bad) == 2);
  std::ifstream in(log);
  const std::string said((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK_THAT(said, Catch::Contains("grain.mesh_file") && Catch::Contains("broken.stl"));
  CHECK_THAT(said, !Catch::Contains(": ok:"));
  const int good = std::system((bin + " check " + scene("ok.obj") + " > /dev/null 2>&1").c_str());
  CHECK(WEXITSTATUS(good) == 0);
}

TEST_CASE("genesis fills a mesh grain and carves its perforations", "[mesh][genesis][slow]") {
  // The rosette grain scaled to a quarter (side 1.4 mm, holes 0.25 mm with Rmin 0.1 mm): small
  // enough for the test budget, still a seven-hole section.
  MeshGrainSettings set;
  set.scale = 0.25e-3;
  const GrainShape g =
      make_mesh_grain_shape(fs::path(GRAINFRAC_SOURCE_DIR) / "scenes/meshes/seven_hole_rosette.obj", set);
  PackingSpec pack;
  pack.radius_min = 0.1e-3;
  pack.seed = 3;
  World w;
  const GenesisReport r = run_genesis(w, g, pack, Materials{});
  CHECK(r.balls_carved > 0);  // holes and scallops removed balls
  REQUIRE(r.balls > 100);
  // Carving removes every centre outside the solid; the packing is still stressed then, so in
  // the relaxation after carving surface balls bulge out by a fraction of a radius (measured
  // up to about 0.6 Rmin here), but no ball ends up wholly outside the solid (sd > R).
  double worst = -1.0;
  for (size_t p = 0; p < w.particles.size(); ++p)
    worst = std::max(worst, g.signed_distance(w.particles.position[p]) / w.particles.radius[p]);
  INFO("largest centre distance outside the solid / R: " << worst);
  CHECK(worst < 1.0);
  CHECK(r.bonds > r.balls);
}
