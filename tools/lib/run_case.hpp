// run_case.hpp: one scene end to end into its own output folder: specimen (genesis, joints),
// unconfined compression, measurement (E, nu, peak, cracks), fracture phases and mechanism,
// and the files (summary.json, history.csv, cracks.csv, scene.toml, VTK snapshots, plots).
// This is the function `grainfrac run`, the study runner and the calibrator call.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>

#include "scenes/genesis.hpp"
#include "scenes/scene.hpp"
#include "tools/lib/elastic_fit.hpp"
#include "tools/lib/fracture_phases.hpp"
#include "tools/lib/mechanism.hpp"

namespace gf {

struct RunCaseOptions {
  std::filesystem::path folder;  // output folder ("" : the scene's output.folder)
  bool progress = true;          // progress line on the terminal (only if stderr is a tty)
  bool write_files = true;       // false: measure only, write nothing (calibration inner loop)
  uint64_t max_steps = 50'000'000;  // hard cap on the compression steps
};

struct CaseResult {
  std::string name;
  uint64_t seed = 0;
  double young = 0.0;            // Pa, least squares 20-50 % of peak, pre-peak
  double poisson = 0.0;          // same window, -d eps_l / d eps_a
  double young_gauge = 0.0, poisson_gauge = 0.0;  // the same against the gauge strain
  double fit_r2 = 0.0;
  double peak_stress = 0.0;      // Pa
  double strain_at_peak = 0.0;
  uint64_t tensile_breaks = 0, shear_breaks = 0;  // at the end of the test
  uint64_t breaks_at_peak = 0;
  size_t balls = 0, bonds = 0;
  double area = 0.0;             // cross-section used for the stress, m^2
  GenesisReport genesis;
  FracturePhases phases;
  Mechanism mechanism;
  std::string stop_reason;
  uint64_t steps = 0;            // compression steps
  double wall_genesis_s = 0.0, wall_test_s = 0.0, wall_total_s = 0.0;
  std::filesystem::path folder;  // where the files went ("" if none)
};

// Runs the scene. Throws std::invalid_argument for a scene that cannot be built and
// std::runtime_error for a failure while running or writing.
CaseResult run_case(const SceneDescription& scene, const RunCaseOptions& options = {});

}  // namespace gf
