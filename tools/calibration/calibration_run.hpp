// calibration_run.hpp: the staged calibration of `grainfrac calibrate`: a first search on a
// smaller specimen (geometry scaled, ball radii kept: few balls, fast runs) with half the final
// tolerances; then the full specimen, started from those parameters with the secant Jacobian
// of the first stage (usually one to three runs); then the seed-to-seed spread of the result
// on the full specimen over several packing seeds, run side by side. The stages pack once per
// seed and re-assign the parameters (packed_simulator_model); the spread uses the full stage's
// packings. The packing contacts (packing.modulus_mpa, packing.stiffness_ratio) are pinned to
// the given scene's in every run and in the calibrated scene, so these are the specimens
// `grainfrac run calibrated.toml` builds for those seeds (to 1e-6 Rmin, test_genesis.cpp): the
// spread is what a user gets. If the seed mean misses a tolerance, one secant step on the mean (the exact
// scalings E ~ moduli, peak ~ strengths dominate it) corrects the parameters and the spread is run again
// (kept only if the mean got closer).
// With a cache folder every model run is kept there as it finishes (calibration_cache.hpp): a
// rerun of the same calibration into it, or one after a kill, reads the finished runs and takes
// the same steps to the same result, simulating only the rest.
#pragma once
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenes/scene.hpp"
#include "tools/calibration/calibration.hpp"

namespace gf {

struct StagedCalibrationOptions {
  double small_scale = 0.6;       // geometry factor of the first stage (<= 0 or >= 1: none)
  int small_runs = 10;            // model runs at most, first stage
  int full_runs = 4;              // model runs at most, full specimen
  int seeds = 3;                  // packing seeds for the spread (incl. the scene's)
  bool mean_correction = true;    // if the seed mean misses a tolerance: one secant step
                                  // on the mean, then the spread again
  double young_tolerance = 0.01;  // final tolerances (first stage: half)
  double poisson_tolerance = 0.01;
  double peak_tolerance = 0.01;
  std::function<void(const CalibrationIteration&)> on_iteration;
  // build the model of a scene for the stages and for the spread; defaults:
  // packed_simulator_model, and for the spread the full stage's model (its packings)
  std::function<MacroModel(const SceneDescription&)> make_model, make_check_model;
  // finished runs read from and stored in this folder (calibration_cache.hpp; empty: none), so
  // that a rerun or a resumed calibration simulates only what is not there
  std::filesystem::path cache_folder;
};

struct StagedCalibration {
  CalibrationTargets targets;
  std::vector<CalibrationResult> stages;
  CalibrationStatus status = CalibrationStatus::NotConverged;
  std::string explanation;
  MicroParameters start, params;        // start (the scene's) and calibrated
  MacroProperties simulated;            // full specimen, scene seed, calibrated parameters
  SeedSpread spread;                    // full specimen over `seeds` packing seeds (final params)
  bool mean_corrected = false;          // the final params are the mean-corrected ones
  SeedSpread spread_before_correction;  // the spread at the stage result, if corrected
  bool mean_within_tolerance = false;   // the final spread's mean meets every tolerance
  SceneDescription calibrated_scene;    // the scene with the calibrated micro-parameters
  double wall_s = 0.0;
  size_t runs_simulated = 0, runs_from_cache = 0;  // model runs of this process (not in the JSON)
};

StagedCalibration run_staged_calibration(const SceneDescription& scene, const CalibrationTargets& targets,
                                         const StagedCalibrationOptions& options);

// The micro-parameters as calibration.json holds them (SI units; doubles in their shortest
// round-trip decimals, so the text names the parameters exactly).
nlohmann::json micro_parameters_json(const MicroParameters& p);

// calibration.json: targets, every run, final parameters and errors, spread, wall time.
nlohmann::json calibration_json(const StagedCalibration& c);

}  // namespace gf
