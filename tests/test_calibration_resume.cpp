// test_calibration_resume.cpp: a calibration keeps its finished runs in its cache folder
// (tools/calibration/calibration_cache.hpp): rerun into the same folder it simulates nothing and
// writes the same result; stopped after some runs it resumes with only the others and reaches
// the result of an uninterrupted calibration; an entry of another scene is not used, one cut
// short is run again. The staged cases use the synthetic model (milliseconds), the command-line
// case the simulator on the tiny scene (a few seconds).
#include <catch2/catch.hpp>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "grainfrac_process.hpp"
#include "scratch.hpp"
#include "synthetic_model.hpp"
#include "tiny_scene.hpp"
#include "tools/calibration/calibration_cache.hpp"
#include "tools/calibration/calibration_run.hpp"
#include "tools/io/result_cache.hpp"

namespace {

using namespace gf;
namespace fs = std::filesystem;

// The synthetic model with a seed spread of 3 % (so that the mean correction runs too), counting
// its runs and failing every run after the first `stop_after` (the stand-in for a kill: the runs
// finished before it are in the cache, the rest are not).
struct CountedModel {
  std::shared_ptr<std::atomic<int>> runs = std::make_shared<std::atomic<int>>(0);
  int stop_after = 1 << 30;

  std::function<MacroModel(const SceneDescription&)> factory() const {
    return [runs = runs, stop_after = stop_after](const SceneDescription&) -> MacroModel {
      return [runs, stop_after](const MicroParameters& p, uint64_t seed) {
        if (++*runs > stop_after) throw std::runtime_error("stopped");
        return test::synthetic(p, seed, 0.03);
      };
    };
  }
};

StagedCalibrationOptions options(const fs::path& cache, const CountedModel& model) {
  StagedCalibrationOptions o;
  o.cache_folder = cache;
  o.make_model = model.factory();
  return o;
}

CalibrationTargets targets() {
  return test::targets_of(test::synthetic(test::with(test::paper_table3(), 530e6, 1.6, 9.0e6), 1));
}

// calibration.json without its wall times: what must be the same whether runs came from the
// cache or not.
nlohmann::json without_wall_times(nlohmann::json j) {
  if (j.is_object()) {
    j.erase("wall_s");
    j.erase("wall_time_s");
  }
  if (j.is_structured())
    for (auto& value : j) value = without_wall_times(value);
  return j;
}

size_t entries(const fs::path& folder) {
  size_t n = 0;
  for (const auto& e : fs::directory_iterator(folder)) n += e.path().extension() == ".json";
  return n;
}

}  // namespace

TEST_CASE("calibration resume: a rerun into its folder simulates nothing and gives the same result",
          "[unit][calibration]") {
  const fs::path dir = test::fresh_scratch("calibration_resume", "rerun");
  const SceneDescription scene = test::tiny_paper_scene();
  CountedModel first, second;
  const StagedCalibration a = run_staged_calibration(scene, targets(), options(dir / "cache", first));
  REQUIRE(a.status == CalibrationStatus::Converged);
  REQUIRE(a.mean_corrected);  // every stage ran: small, full, spread, correction, spread again
  CHECK(a.runs_simulated == static_cast<size_t>(first.runs->load()));
  CHECK(entries(dir / "cache") == a.runs_simulated);  // one entry per distinct run
  const StagedCalibration b = run_staged_calibration(scene, targets(), options(dir / "cache", second));
  CHECK(second.runs->load() == 0);
  CHECK(b.runs_simulated == 0);
  CHECK(b.runs_from_cache == a.runs_simulated + a.runs_from_cache);
  CHECK(without_wall_times(calibration_json(b)) == without_wall_times(calibration_json(a)));
}

TEST_CASE("calibration resume: stopped after K runs it resumes with the others to the same result",
          "[unit][calibration]") {
  const fs::path dir = test::fresh_scratch("calibration_resume", "stopped");
  const SceneDescription scene = test::tiny_paper_scene();
  CountedModel whole;
  const StagedCalibration uninterrupted =
      run_staged_calibration(scene, targets(), options(dir / "whole", whole));
  const int total = whole.runs->load();
  REQUIRE(total >= 8);
  // stops early, midway and in the last seed spread (its runs side by side)
  for (const int k : {2, total / 2, total - 2}) {
    CAPTURE(k, total);
    const fs::path cache = dir / ("cache_" + std::to_string(k));
    CountedModel killed;
    killed.stop_after = k;
    CHECK_THROWS(run_staged_calibration(scene, targets(), options(cache, killed)));
    const size_t finished = entries(cache);
    CHECK(finished == static_cast<size_t>(k));  // every run before the stop, each its own entry
    CountedModel resumed_model;
    const StagedCalibration resumed = run_staged_calibration(scene, targets(), options(cache, resumed_model));
    CHECK(resumed.runs_simulated == uninterrupted.runs_simulated - finished);
    CHECK(resumed_model.runs->load() == static_cast<int>(resumed.runs_simulated));
    CHECK(without_wall_times(calibration_json(resumed)) ==
          without_wall_times(calibration_json(uninterrupted)));
  }
}

TEST_CASE("calibration resume: an entry of another scene or key is not used, a corrupt one is run again",
          "[unit][calibration]") {
  const fs::path dir = test::fresh_scratch("calibration_resume", "changed");
  const SceneDescription scene = test::tiny_paper_scene();
  CountedModel first;
  const StagedCalibration a = run_staged_calibration(scene, targets(), options(dir / "cache", first));
  // one entry cut short (a corrupt file), then holding another key (a hash collision, or an
  // entry another version wrote under that name): each is run again and its entry replaced
  const fs::path entry = fs::directory_iterator(dir / "cache")->path();
  const std::string text = test::file_text(entry);
  const nlohmann::json stored = without_wall_times(nlohmann::json::parse(text));
  const std::string key = nlohmann::json::parse(text).at("key").get<std::string>();
  for (const std::string& damaged :
       {text.substr(0, text.size() / 2), ResultCache::text(key + "changed", nlohmann::json::object())}) {
    test::write_file(entry, damaged);
    CountedModel again;
    const StagedCalibration b = run_staged_calibration(scene, targets(), options(dir / "cache", again));
    CHECK(again.runs->load() == 1);
    CHECK(without_wall_times(calibration_json(b)) == without_wall_times(calibration_json(a)));
    CHECK(without_wall_times(nlohmann::json::parse(test::file_text(entry))) == stored);
  }
  // another scene (a loading key the runs depend on) into the same folder: nothing is reused
  SceneDescription changed = scene;
  changed.loading.platen_speed *= 1.01;
  CountedModel in_used, in_fresh;
  const StagedCalibration c = run_staged_calibration(changed, targets(), options(dir / "cache", in_used));
  const StagedCalibration d = run_staged_calibration(changed, targets(), options(dir / "fresh", in_fresh));
  CHECK(in_used.runs->load() == in_fresh.runs->load());
  CHECK(c.runs_simulated == d.runs_simulated);
  CHECK(c.runs_from_cache == d.runs_from_cache);  // only its own repeated runs
  CHECK(entries(dir / "cache") == a.runs_simulated + c.runs_simulated);
  CHECK(calibration_run_key(scene, a.start, 1) != calibration_run_key(changed, a.start, 1));
  CHECK(calibration_run_key(scene, a.start, 1) != calibration_run_key(scene, a.start, 2));
}

TEST_CASE("grainfrac calibrate: a second run into the same folder reads every run from the cache",
          "[calibration][cli]") {
  const fs::path dir = test::fresh_scratch("calibration_resume", "cli");
  test::write_file(dir / "tiny.toml", write_scene(test::tiny_paper_scene()));
  test::write_file(dir / "targets.toml", "[targets]\nmodulus_mpa = 500\npoisson = 0.18\npeak_mpa = 9\n");
  // 2 search runs on the full specimen, the spread over 2 seeds (its first seed's run at the
  // search's best parameters is a cache hit already in the first calibration): 3 simulations
  const std::vector<std::string> args = {"-t",
                                         "2",
                                         "calibrate",
                                         (dir / "targets.toml").string(),
                                         "--scene",
                                         (dir / "tiny.toml").string(),
                                         "-o",
                                         (dir / "out").string(),
                                         "--small-scale",
                                         "0",
                                         "--full-runs",
                                         "2",
                                         "--seeds",
                                         "2",
                                         "--no-mean-correction"};
  // "model runs: S simulated, C read from the cache ..." as (S, C)
  const auto counts = [](const std::string& output) {
    size_t simulated = 0, cached = 0;
    const size_t at = output.find("model runs: ");
    if (at == std::string::npos ||
        std::sscanf(output.c_str() + at, "model runs: %zu simulated, %zu read", &simulated, &cached) != 2)
      FAIL("no model runs line");
    return std::make_pair(simulated, cached);
  };
  const test::ProcessResult first = test::run_grainfrac(args, dir / "first.log");
  INFO(first.output);
  REQUIRE((first.exit_code == 0 || first.exit_code == 1));  // converged or not: either is a result
  const auto [simulated, cached] = counts(first.output);
  CHECK(simulated == 3);
  CHECK(cached == 1);
  const std::string json = test::file_text(dir / "out" / "calibration.json");
  const std::string toml = test::file_text(dir / "out" / "calibrated.toml");
  const auto same_result = [&](const test::ProcessResult& r) {
    CHECK(r.exit_code == first.exit_code);
    CHECK(without_wall_times(nlohmann::json::parse(test::file_text(dir / "out" / "calibration.json"))) ==
          without_wall_times(nlohmann::json::parse(json)));
    CHECK(test::file_text(dir / "out" / "calibrated.toml") == toml);
  };
  const test::ProcessResult second = test::run_grainfrac(args, dir / "second.log");
  INFO(second.output);
  CHECK(counts(second.output) == std::make_pair(size_t{0}, simulated + cached));
  same_result(second);
  // one entry cut short: warned, run again, the same result
  const fs::path entry = fs::directory_iterator(dir / "out" / "cache")->path();
  const std::string text = test::file_text(entry);
  test::write_file(entry, text.substr(0, text.size() - 10));
  const test::ProcessResult third = test::run_grainfrac(args, dir / "third.log");
  INFO(third.output);
  CHECK(third.output.find("unreadable cache entry") != std::string::npos);
  CHECK(counts(third.output) == std::make_pair(size_t{1}, simulated + cached - 1));
  same_result(third);
}
