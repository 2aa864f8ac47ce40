// test_stop_rules.cpp: runs that must end, and end at the right place, whatever the history
// sampling (tools/lab/compression_protocol.hpp); a platen speed no step can follow refused; a
// failed elastic fit stored as "no value", never as 0 (tools/lab/elastic_fit.hpp,
// tools/io/case_summary.hpp). All on the bonded 4 x 4 x 6 lattice of grainfrac_process.hpp.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "grainfrac_process.hpp"
#include "scenes/scene_file.hpp"
#include "scenes/specimen_builder.hpp"
#include "scratch.hpp"
#include "tools/io/case_summary.hpp"
#include "tools/lab/compression_protocol.hpp"
#include "tools/lab/elastic_fit.hpp"

using namespace gf;
namespace fs = std::filesystem;

namespace {

SceneDescription tiny_lattice() { return parse_scene_text(test::tiny_lattice_scene(), "tiny-lattice.toml"); }

}  // namespace

TEST_CASE("a 0.003 strain limit ends within one step of it, whatever the history sampling",
          "[uniaxial][reliability]") {
  // Before: the rules were tested only at history rows: a 0.003 limit ended at 0.24, and a huge
  // history_every_steps never ended (until the 50 M step cap).
  SceneDescription scene = tiny_lattice();
  scene.loading.max_strain = 0.003;
  scene.loading.post_peak_fraction = 0.0;
  scene.output.history_every = 1'000'000'000'000ull;  // no history row before the stop
  World w;
  const Specimen sp = build_specimen(w, scene);
  const CompressionResult r = run_scene_compression(w, scene, sp);
  CHECK(r.stop_reason == "strain limit");
  REQUIRE(r.history.size() == 1);  // the stop has a row of its own
  const double strain = r.history.back().axial_strain;
  // Both platens move v dt per step: the strain grows by 2 v dt / h0 per step, and the rule
  // tested after every step overshoots the limit by less than one such increment.
  const double per_step = 2.0 * scene.loading.platen_speed * w.clock.dt / r.initial_height;
  CHECK(strain >= 0.003);
  CHECK(strain < 0.003 + per_step);
  CHECK(r.history.back().step == w.clock.step);
}

TEST_CASE("a platen speed that moves a platen beyond the travel limit in one step is refused",
          "[uniaxial][reliability]") {
  // Before: 1e6 m/s gave a strain of 2530 and exit 0.
  SceneDescription scene = tiny_lattice();
  scene.loading.platen_speed = 1e6;
  World w;
  const Specimen sp = build_specimen(w, scene);
  CHECK_THROWS_WITH(
      run_scene_compression(w, scene, sp),
      Catch::Contains("loading.platen_speed_m_s: 1e+06 m/s moves each platen") && Catch::Contains("at most"));
}

TEST_CASE("an elastic fit of fewer than 3 points is no value, with its reason and point count",
          "[elastic][reliability]") {
  // Before: E and nu were written as 0.00 and the run exited 0.
  std::vector<HistoryRow> rows(2);
  rows[0].axial_strain = 1e-4, rows[0].axial_stress = 1e5;
  rows[1].axial_strain = 2e-4, rows[1].axial_stress = 2e5;
  const ElasticFit fit = fit_elastic(rows);
  CHECK_FALSE(fit.valid());
  CHECK(std::isnan(fit.young));
  CHECK(std::isnan(fit.poisson));
  CHECK(fit.points < 3);
  CHECK_THAT(fit.failure, Catch::Contains("fewer than 3 history rows in the fit window"));

  const fs::path dir = test::scratch_root() / "stop_rules" / "null_fit";
  fs::remove_all(dir);
  CaseSummary s;
  s.results.elastic = fit;
  write_case_summary(dir, s);
  const nlohmann::json j = nlohmann::json::parse(test::file_text(dir / "summary.json"));
  const nlohmann::json& res = j.at("results");
  CHECK(res.at("young_modulus_Pa").is_null());
  CHECK(res.at("poisson_ratio").is_null());
  CHECK(res.at("fit_status") == "failed");
  CHECK(res.at("fit_points") == fit.points);
  CHECK_THAT(res.at("fit_reason").get<std::string>(), Catch::Contains("fewer than 3"));
  const std::optional<CaseSummary> back = read_case_summary(dir);
  REQUIRE(back);
  CHECK(std::isnan(back->results.elastic.young));  // read back as no value, not 0
}

TEST_CASE("grainfrac run warns and stores null when the fit window holds too few rows",
          "[cli][reliability]") {
  // One history row (the stop's) leaves the fit window empty: exit 0 (the run itself is
  // fine), E and nu null in summary.json, a warning on stderr, no made-up number on stdout.
  const fs::path dir = test::scratch_root() / "stop_rules" / "cli_null_fit";
  fs::remove_all(dir);
  const fs::path scene =
      test::write_file(dir / "tiny.toml", test::tiny_lattice_scene("history_every_steps = 100000000\n"));
  const test::ProcessResult r =
      test::run_grainfrac({"-t", "1", "run", scene.string(), "-o", (dir / "out").string()}, dir / "log.txt");
  INFO(r.output);
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.output,
             Catch::Contains("warning: tiny-lattice (seed 1): no Young's modulus or Poisson's ratio"));
  CHECK_THAT(r.output, Catch::Contains("E and nu: none"));
  const nlohmann::json j = nlohmann::json::parse(test::file_text(dir / "out" / "summary.json"));
  CHECK(j.at("results").at("young_modulus_Pa").is_null());
  CHECK(j.at("results").at("fit_status") == "failed");
}

TEST_CASE("grainfrac run warns when E rests on few history rows and says which interval gives enough",
          "[cli][reliability]") {
  // 300 steps between rows leave 4 rows in the 20-50 % window of this lattice (11 at the
  // default 100): E is given, with a warning that names the interval for 20 rows.
  const fs::path dir = test::scratch_root() / "stop_rules" / "cli_few_fit_rows";
  fs::remove_all(dir);
  const fs::path scene =
      test::write_file(dir / "tiny.toml", test::tiny_lattice_scene("history_every_steps = 300\n"));
  const test::ProcessResult r =
      test::run_grainfrac({"-t", "1", "run", scene.string(), "-o", (dir / "out").string()}, dir / "log.txt");
  INFO(r.output);
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.output, Catch::Contains("warning: tiny-lattice (seed 1): E and nu from only 4 history rows"));
  CHECK_THAT(r.output, Catch::Contains("history_every_steps = 300; about 60 would give 20 rows"));
  const nlohmann::json j = nlohmann::json::parse(test::file_text(dir / "out" / "summary.json"));
  CHECK(j.at("results").at("fit_status") == "ok");
  CHECK(j.at("results").at("fit_points") == 4);
}
