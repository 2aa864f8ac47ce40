// test_study.cpp: parameter studies: study-file errors (file, line, key), the case list and the
// parameter applied to each scene, resumption (finished cases skipped, failed or interrupted
// ones rerun), shards that partition the cases, and the three-case lattice study end to end
// through `grainfrac study` (tables, figures, rerun skips everything).
#include <catch2/catch.hpp>

#include "scratch.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "tools/io/case_summary.hpp"
#include "tools/io/run_identity.hpp"
#include "tools/studies/study.hpp"

using namespace gf;
namespace fs = std::filesystem;

namespace {

const fs::path kSource = GRAINFRAC_SOURCE_DIR;

fs::path scratch_dir(const std::string& name) {
  fs::path d = gf::test::scratch_root() / "grainfrac_test_study" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A study file in `dir` over the lattice scene; `extra` is appended (to break it on purpose).
fs::path study_file(const fs::path& dir, const std::string& body) {
  fs::path f = dir / "study.toml";
  std::ofstream(f) << body;
  return f;
}

std::string good_study(const fs::path& out) {
  return "[study]\nname = \"t\"\nout = \"" + out.string() +
         "\"\nseeds = [1, 2]\n\n"
         "[parameter]\nname = \"defect_percent\"\nkey = \"joints.activated_ratio\"\n"
         "values = [0, 10, 25]\nscale = 0.01\n\n"
         "[[series]]\nname = \"surface\"\nscene = \"" +
         (kSource / "scenes/paper/surface_defects_lattice.toml").string() + "\"\ncrack_view = 25\n";
}

std::string error_of(const fs::path& file) {
  try {
    const StudySpec s = load_study_file(file);
    enumerate_cases(s);
  } catch (const StudyError& e) {
    return e.what();
  }
  return "";
}

// A stand-in for run_case: writes a complete summary with a peak that depends on the case.
void fake_case(const StudyCase& c) {
  CaseSummary s;
  s.scene_hash = scene_hash(c.scene);
  s.results.peak_stress = 1e6 * (30.0 - c.value);
  s.results.tensile_breaks = 3;
  s.results.shear_breaks = 4;
  s.mechanism.name = "local_shear";
  write_case_summary(c.folder, s);
}

}  // namespace

TEST_CASE("study file errors name the file, the line and the key", "[study][errors]") {
  const fs::path dir = scratch_dir("errors");
  const std::string ok = good_study(dir / "out");
  REQUIRE(error_of(study_file(dir, ok)).empty());
  auto broken = [&](const std::string& from, const std::string& to) {
    std::string s = ok;
    s.replace(s.find(from), from.size(), to);
    return error_of(study_file(dir, s));
  };
  const std::string f = (dir / "study.toml").string();
  CHECK_THAT(broken("seeds = [1, 2]", "seeds = [1, 2]\nthreads = 4"),
             Catch::Contains(f + ":5: study.threads: unknown key"));
  CHECK_THAT(broken("seeds = [1, 2]\n", ""), Catch::Contains("study.seeds: missing required key"));
  CHECK_THAT(broken("seeds = [1, 2]", "seeds = [1, 1]"),
             Catch::Contains(":4: study.seeds: seed listed twice"));
  CHECK_THAT(broken("joints.activated_ratio", "joints.ratio"),
             Catch::Contains(":8: parameter.key: ") && Catch::Contains("no joint field 'ratio'"));
  CHECK_THAT(broken("joints.activated_ratio", "grain.colour"),
             Catch::Contains("unknown parameter key 'grain.colour'"));
  CHECK_THAT(broken("values = [0, 10, 25]", "values = [0, 25, 250]"),
             Catch::Contains("parameter.key") && Catch::Contains("outside its range"));
  CHECK_THAT(broken("values = [0, 10, 25]", "values = []"),
             Catch::Contains("parameter.values: expected a non-empty array"));
  CHECK_THAT(broken("crack_view = 25", "crack_view = 5"),
             Catch::Contains("series.crack_view: must be one of parameter.values"));
  CHECK_THAT(broken("surface_defects_lattice.toml", "nowhere.toml"),
             Catch::Contains("series.scene: no such file"));
  CHECK_THAT(broken("joints.activated_ratio", "joint.middle.activated_ratio"),
             Catch::Contains("the scene has no joint named 'middle'"));
  CHECK_THAT(broken("[study]", "[study\n"), Catch::Contains(f + ":1: TOML syntax"));
}

TEST_CASE("study cases: fixed order, own folders, parameter and seed applied", "[study]") {
  const fs::path dir = scratch_dir("cases");
  const StudySpec spec = load_study_file(study_file(dir, good_study(dir / "out")));
  const std::vector<StudyCase> cases = enumerate_cases(spec);
  REQUIRE(cases.size() == 6);  // 1 series x 3 values x 2 seeds
  std::set<fs::path> folders;
  for (size_t k = 0; k < cases.size(); ++k) {
    const StudyCase& c = cases[k];
    CHECK(c.index == k);
    CHECK(c.value == spec.parameter.values[k / 2]);
    CHECK(c.seed == spec.seeds[k % 2]);
    CHECK(c.scene.packing.seed == c.seed);
    REQUIRE(c.scene.joints.size() == 2);
    for (const JointSpec& j : c.scene.joints)
      CHECK(j.activated_ratio == Approx(0.01 * c.value).epsilon(1e-15));
    CHECK(c.scene.output.folder == c.folder.string());
    folders.insert(c.folder);
  }
  CHECK(folders.size() == cases.size());
  CHECK(cases[3].folder == dir / "out" / "surface" / "defect_percent_10" / "seed_2");
}

TEST_CASE("study runs resume: done cases are skipped, failed and truncated ones rerun", "[study]") {
  const fs::path dir = scratch_dir("resume");
  const StudySpec spec = load_study_file(study_file(dir, good_study(dir / "out")));
  const std::vector<StudyCase> cases = enumerate_cases(spec);
  StudyRunReport r = run_study_cases(
      cases,
      [](const StudyCase& c) {
        if (c.index == 4) throw std::runtime_error("boom");
        fake_case(c);
      },
      2);
  CHECK(r.total == 6);
  CHECK(r.ran == 5);
  REQUIRE(r.failures.size() == 1);
  CHECK_THAT(r.failures[0], Catch::Contains("boom"));
  CHECK(fs::exists(cases[4].folder / "error.txt"));
  std::ofstream(cases[1].folder / "summary.json") << "{\"results\": {\"peak_str";  // interrupted write
  CHECK_FALSE(case_done(cases[1]));
  std::vector<size_t> ran;
  r = run_study_cases(
      cases,
      [&](const StudyCase& c) {
        ran.push_back(c.index);
        fake_case(c);
      },
      1);
  CHECK(r.skipped == 4);
  CHECK(r.ran == 2);
  std::sort(ran.begin(), ran.end());
  CHECK(ran == std::vector<size_t>{1, 4});
  CHECK_FALSE(fs::exists(cases[4].folder / "error.txt"));
  const StudyOutputs out = write_study_outputs(spec, cases);
  CHECK(out.cases_done == 6);
  std::ifstream series(spec.out / "series.csv");
  std::stringstream text;
  text << series.rdbuf();
  // value 10: peak 20 MPa for both seeds, 2/3 of the value-0 peak of 30 MPa, 7 bond failures
  CHECK_THAT(text.str(),
             Catch::Contains("surface,10,2,20,0,0.6666666667,0,7,0,0.4285714286,local_shear local_shear"));
}

TEST_CASE("a resumed study reruns the cases whose base scene changed", "[study][reliability]") {
  // Before: a study resumed after its base scene was edited kept every old result (a peak of
  // 18.45 MPa where the edited scene gives 5.75).
  const fs::path dir = scratch_dir("edited_scene");
  const fs::path base = dir / "base.toml";
  const auto write_base = [&](const std::string& extra) {
    std::ofstream(base) << "extends = \"" << (kSource / "scenes/paper/surface_defects_lattice.toml").string()
                        << "\"\n"
                        << extra;
  };
  write_base("");
  std::string study = good_study(dir / "out");
  study.replace(study.find((kSource / "scenes/paper/surface_defects_lattice.toml").string()),
                (kSource / "scenes/paper/surface_defects_lattice.toml").string().size(), base.string());
  const fs::path file = study_file(dir, study);
  StudyRunReport r = run_study_cases(enumerate_cases(load_study_file(file)), fake_case, 1);
  REQUIRE(r.ran == 6);
  r = run_study_cases(enumerate_cases(load_study_file(file)), fake_case, 1);
  CHECK(r.skipped == 6);  // unchanged: nothing reruns
  write_base("[material]\nbond_tensile_strength_mpa = 5.0\n");
  const std::vector<StudyCase> edited = enumerate_cases(load_study_file(file));
  CHECK_FALSE(case_done(edited[0]));
  CHECK(write_study_outputs(load_study_file(file), edited).cases_done == 0);  // stale results left out
  r = run_study_cases(edited, fake_case, 1);
  CHECK(r.skipped == 0);
  CHECK(r.ran == 6);
  CHECK(case_done(edited[0]));
}

TEST_CASE("study shards partition the cases", "[study]") {
  const fs::path dir = scratch_dir("shards");
  const StudySpec spec = load_study_file(study_file(dir, good_study(dir / "out")));
  const std::vector<StudyCase> cases = enumerate_cases(spec);
  std::multiset<size_t> seen;
  for (size_t i = 0; i < 4; ++i) {
    const StudyRunReport r = run_study_cases(
        cases,
        [&](const StudyCase& c) {
          seen.insert(c.index);
          fake_case(c);
        },
        1, StudyShard{i, 4});
    CHECK(r.total == (i < 2 ? 2u : 1u));  // 6 cases over 4 shards
  }
  CHECK(seen == std::multiset<size_t>{0, 1, 2, 3, 4, 5});
}

TEST_CASE("grainfrac study runs the three-case lattice study end to end and resumes", "[study][cli][e2e]") {
  // scenes/studies/lattice_smoke.toml: 3 runs of a 360-ball lattice, a few seconds each.
  const fs::path out = scratch_dir("e2e") / "lattice_smoke";
  const std::string cmd = std::string(GRAINFRAC_BINARY) + " study " +
                          (kSource / "scenes/studies/lattice_smoke.toml").string() + " --out " + out.string();
  const fs::path log = out.parent_path() / "log.txt";
  int rc = std::system((cmd + " > " + log.string() + " 2>&1").c_str());
  REQUIRE(WEXITSTATUS(rc) == 0);
  for (const char* f : {"cases.csv", "series.csv", "study.json", "study.md", "fig13_peak_strength.dat",
                        "fig10_bond_failures.dat", "fig13_relative_strength.gp"})
    CHECK(fs::exists(out / f));
  std::ifstream csv(out / "cases.csv");
  std::string line;
  size_t rows = 0, done = 0;
  std::getline(csv, line);
  while (std::getline(csv, line)) {
    ++rows;
    done += line.find("surface,") == 0 && line.find(",1,1,") != std::string::npos;  // seed 1, done 1
  }
  CHECK(rows == 3);
  CHECK(done == 3);
  rc = std::system((cmd + " > " + log.string() + " 2>&1").c_str());
  CHECK(WEXITSTATUS(rc) == 0);
  std::ifstream l(log);
  std::stringstream text;
  text << l.rdbuf();
  CHECK_THAT(text.str(), Catch::Contains("3 skipped (done before), 0 ran, 0 failed"));
  rc = std::system(
      (std::string(GRAINFRAC_BINARY) + " study " + (out / "nope.toml").string() + " > /dev/null 2>&1")
          .c_str());
  CHECK(WEXITSTATUS(rc) == 2);
}

TEST_CASE("study parameter keys set one joint, every joint or a scene value", "[study][unit]") {
  SceneDescription s;
  s.joints.resize(2);
  s.joints[0].name = "bottom_surface";
  s.joints[1].name = "top_surface";
  apply_study_parameter(s, "joint.top_surface.point_z_mm", 3.0);
  CHECK(s.joints[1].point.z == Approx(3e-3).epsilon(1e-15));
  CHECK(s.joints[0].point.z == 0.0);
  apply_study_parameter(s, "joints.friction", 0.2);
  CHECK(s.joints[0].friction == 0.2);
  CHECK(s.joints[1].friction == 0.2);
  apply_study_parameter(s, "material.bond_tensile_strength_mpa", 9.0);
  CHECK(s.materials.bond.tensile_strength == Approx(9e6));
  CHECK_THROWS_WITH(apply_study_parameter(s, "joints.activated_ratio", 1.5),
                    Catch::Contains("outside its range"));
  CHECK_THROWS_WITH(apply_study_parameter(s, "joint.side.friction", 0.1),
                    Catch::Contains("no joint named 'side'"));
}

TEST_CASE("published reference values are read and checked and drawn beside the study own values",
          "[study][errors]") {
  const fs::path dir = scratch_dir("reference");
  const std::string ref =
      "reference_label = \"paper\"\nreference_values = [0, 25]\nreference_peak_mpa = [15.21, 10.82]\n";
  const std::string ok = good_study(dir / "out") + ref;
  const StudySpec spec = load_study_file(study_file(dir, ok));
  REQUIRE(spec.series[0].reference_values == std::vector<double>{0, 25});
  REQUIRE(spec.series[0].reference_peak_mpa == std::vector<double>{15.21, 10.82});
  auto broken = [&](const std::string& from, const std::string& to) {
    std::string s = ok;
    s.replace(s.find(from), from.size(), to);
    return error_of(study_file(dir, s));
  };
  CHECK_THAT(
      broken("[15.21, 10.82]", "[15.21]"),
      Catch::Contains(":18: series.reference_peak_mpa: expected as many entries as reference_values (2)"));
  CHECK_THAT(broken("[15.21, 10.82]", "[15.21, -1]"),
             Catch::Contains("series.reference_peak_mpa: expected a peak > 0 MPa"));
  CHECK_THAT(broken("reference_values = [0, 25]\n", ""),
             Catch::Contains("series.reference_values: reference_values and reference_peak_mpa go together"));

  // The outputs: the figures' data hold the reference block (absolute and relative to its first
  // value), study.md a reference column at the published values only.
  study_file(dir, ok);
  const StudySpec s = load_study_file(dir / "study.toml");
  const std::vector<StudyCase> cases = enumerate_cases(s);
  for (const StudyCase& c : cases) fake_case(c);
  write_study_outputs(s, cases);
  auto text_of = [](const fs::path& f) {
    std::ifstream in(f);
    std::stringstream t;
    t << in.rdbuf();
    return t.str();
  };
  CHECK_THAT(text_of(s.out / "fig13_peak_strength.dat"), Catch::Contains("25 10.82"));
  CHECK_THAT(text_of(s.out / "fig13_relative_strength.dat"), Catch::Contains("25 71.13"));
  const std::string md = text_of(s.out / "study.md");
  CHECK_THAT(md, Catch::Contains("| paper |") && Catch::Contains("| 10.82 (71.1 %) |") &&
                     Catch::Contains("| 15.21 (100.0 %) |"));
}
