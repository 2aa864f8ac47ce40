// cmd_calibrate.cpp: `grainfrac calibrate TARGETS [--scene SCENE] [--fit auto|features|whole_curve]`:
// search the micro-parameters that reproduce measured E, nu and peak strength, or the whole
// measured curves (tools/calibration/calibration_run.hpp; which target is chosen when, and why:
// tools/calibration/curve_target.hpp), print every run, and write calibration.json and
// calibrated.toml (a scene `grainfrac run` takes directly). With the whole curve, the E and peak
// errors printed are those of the best match (what the search drives to its tolerances), and
// the last lines add the errors against the E and peak read off the curves.
// Exit codes: 0 converged, 1 not converged within the run limits, 2 bad input or a target the
// model cannot reach (the explanation names the reachable range). Every model run is kept in
// OUT/cache as it finishes (tools/calibration/calibration_cache.hpp): the same calibration rerun
// into OUT, or after a kill, reads them back and simulates only the rest; the terminal says how
// many came from the cache. Under mpirun every rank runs the same search and the seed spread
// goes over the ranks; every rank reads and fills the cache, rank 0 alone prints and writes the
// results.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <utility>

#include "scenes/mesh_level_set.hpp"
#include "scenes/scene_file.hpp"
#include "tools/calibration/calibration_run.hpp"
#include "tools/calibration/calibration_targets.hpp"
#include "tools/calibration/curve_target.hpp"
#include "tools/calibration/measured_data.hpp"
#include "tools/commands/commands.hpp"
#include "tools/io/output_files.hpp"
#include "tools/io/output_folder.hpp"
#include "tools/jobs/jobs.hpp"

namespace gf::cli {
namespace {

struct CalibrateOptions {
  std::string targets, scene, out = "runs/calibration", fit = "auto";
  StagedCalibrationOptions staged;
};

void print_iteration(const CalibrationIteration& it) {
  std::printf(
      "#%-2d %-14s %-40s E*=%7.2f MPa kappa=%5.3f sigma_b=%6.3f MPa | E=%8.2f MPa (%+6.2f %%) "
      "nu=%.4f (%+.4f) peak=%6.3f MPa (%+6.2f %%) | %.1f s\n",
      it.evaluation, it.stage.c_str(), it.step.c_str(), it.params.contact_modulus * 1e-6,
      it.params.contact_stiffness_ratio, it.params.tensile_strength * 1e-6, it.simulated.young * 1e-6,
      100.0 * it.young_error, it.simulated.poisson, it.poisson_error, it.simulated.peak * 1e-6,
      100.0 * it.peak_error, it.wall_s);
  if (it.curve_rmse > 0.0)
    std::printf(
        "     whole-curve match: stress RMSE %.3f MPa (the errors of E and peak: against the best match)\n",
        it.curve_rmse * 1e-6);
  std::fflush(stdout);
}

// The relative errors of E and peak the search drives to its tolerances: against the targets, or
// with the whole curve against the best match (NaN when there is none).
std::pair<double, double> matched_errors(const MacroProperties& m, const CalibrationTargets& t) {
  const TargetMisfit r = target_misfit(m, t);
  if (!r.valid) return {std::nan(""), std::nan("")};
  return {r.young_error(), r.peak_error()};
}

int calibrate_command(CalibrateOptions o) {
  CalibrationTargets targets;
  SceneDescription scene;
  try {
    targets = read_calibration_targets(o.targets);
    targets.fit = *calibration_fit_named(o.fit);  // the option's check allows only the names
    choose_fit(targets, o.staged.young_tolerance, o.staged.peak_tolerance);
    scene = o.scene.empty() ? paper_intact_scene() : load_scene_file(o.scene);
  } catch (const DataError& e) {
    std::cerr << "grainfrac calibrate: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const SceneError& e) {
    std::cerr << "grainfrac calibrate: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << "grainfrac calibrate: " << o.targets << ": " << e.what() << '\n';
    return kExitBadInput;
  }
  try {
    if (!scene_fits_memory(scene, "grainfrac calibrate")) return kExitBadInput;
    if (const std::string w = perforation_warning(scene); !w.empty())
      std::cerr << "grainfrac calibrate: warning: " << w << '\n';
    if (const std::string w = specimen_mismatch_warning(targets, scene.grain); !w.empty())
      std::cerr << "grainfrac calibrate: warning: " << w << '\n';
  } catch (const MeshFileError& e) {
    std::cerr << "grainfrac calibrate: " << e.what() << '\n';
    return kExitBadInput;
  }
  if (!scene.joints.empty()) {
    std::cerr << "grainfrac calibrate: " << scene.source_file
              << ": calibrate on the intact material: the scene has [[joint]] defects\n";
    return kExitBadInput;
  }
  try {
    check_output_folder(o.out, {"calibration.json", "cache"}, "calibrate output");
  } catch (const std::invalid_argument& e) {
    std::cerr << "grainfrac calibrate: -o " << e.what() << '\n';
    return kExitBadInput;
  }
  const bool coordinator = rank_place().rank == 0;
  if (coordinator) {
    for (const std::string& w : targets.warnings) std::cerr << "grainfrac calibrate: warning: " << w << '\n';
    std::printf("grainfrac calibrate: targets E = %.2f MPa, nu = %s, peak = %.3f MPa (%s); scene %s\n",
                targets.young * 1e-6, targets.poisson ? std::to_string(*targets.poisson).c_str() : "(none)",
                targets.peak * 1e-6, targets.source.c_str(), scene.name.c_str());
    std::printf("grainfrac calibrate: fit %s: %s\n",
                targets.fit == CalibrationFit::WholeCurve ? "the whole curves (E and peak as they match them)"
                                                          : "E, nu and peak",
                targets.fit_reason.c_str());
    o.staged.on_iteration = print_iteration;
  }
  o.staged.cache_folder = std::filesystem::path(o.out) / "cache";
  StagedCalibration c;
  try {
    c = run_staged_calibration(scene, targets, o.staged);
  } catch (const std::invalid_argument& e) {
    std::cerr << "grainfrac calibrate: " << scene.source_file << ": " << e.what() << '\n';
    return kExitBadInput;
  }
  const int rc = c.status == CalibrationStatus::Unreachable ? kExitBadInput
                 : c.status == CalibrationStatus::Converged ? 0
                                                            : 1;
  if (!coordinator) return rc;
  const std::filesystem::path dir(o.out);
  write_json(dir / "calibration.json", calibration_json(c));
  c.calibrated_scene.output.folder = (dir / "calibrated-run").string();
  write_text(dir / "calibrated.toml", write_scene(c.calibrated_scene));
  std::printf("model runs: %zu simulated, %zu read from the cache %s%s\n", c.runs_simulated,
              c.runs_from_cache, o.staged.cache_folder.string().c_str(),
              rank_place().size > 1 ? " (this rank's; the other ranks ran some of the seed spread)" : "");
  std::printf("status: %s: %s\n", to_string(c.status), c.explanation.c_str());
  if (c.status != CalibrationStatus::Unreachable) {
    const MicroParameters& p = c.params;
    std::printf(
        "calibrated: contact modulus %.2f MPa, bond modulus %.2f MPa, stiffness ratio %.3f, "
        "bond strengths %.3f / %.3f MPa (paper Tab. 3: 424, 424, 1.175, 11.2 / 11.2)\n",
        p.contact_modulus * 1e-6, p.bond_modulus * 1e-6, p.contact_stiffness_ratio, p.tensile_strength * 1e-6,
        p.cohesion * 1e-6);
    const bool whole_curve = targets.fit == CalibrationFit::WholeCurve;
    const auto [young_error, peak_error] = matched_errors(c.simulated, targets);
    std::printf(
        "full specimen, search packing: E = %.2f MPa (%+.2f %%), nu = %.4f, peak = %.3f MPa (%+.2f %%)%s\n",
        c.simulated.young * 1e-6, 100.0 * young_error, c.simulated.poisson, c.simulated.peak * 1e-6,
        100.0 * peak_error, whole_curve ? " against the best whole-curve match" : "");
    const auto print_spread = [&](const char* what, const SeedSpread& sp) {
      const auto [mean_young_error, mean_peak_error] = matched_errors(sp.mean, targets);
      std::printf(
          "%s (%zu seeds, pinned packings): E = %.2f +- %.2f MPa (%+.2f %%), nu = %.4f +- %.4f, "
          "peak = %.3f +- %.3f MPa (%+.2f %%)%s\n",
          what, sp.runs.size(), sp.mean.young * 1e-6, sp.sd.young * 1e-6, 100.0 * mean_young_error,
          sp.mean.poisson, sp.sd.poisson, sp.mean.peak * 1e-6, sp.sd.peak * 1e-6, 100.0 * mean_peak_error,
          whole_curve ? " (the mean curve against its best match)" : "");
    };
    if (c.mean_corrected) print_spread("seed spread before the mean correction", c.spread_before_correction);
    if (!c.spread.runs.empty())
      print_spread(c.mean_corrected ? "seed spread after the mean correction" : "seed spread", c.spread);
    if (!c.spread.runs.empty())
      std::printf("seed mean %s the tolerances\n", c.mean_within_tolerance ? "meets" : "misses");
    if (whole_curve) {
      const MacroProperties& at = c.spread.runs.empty() ? c.simulated : c.spread.mean;
      const TargetMisfit m = target_misfit(at, targets);
      std::printf(
          "against the targets E = %.2f MPa and peak = %.3f MPa (%s): E %+.2f %%, peak %+.2f %%; whole-curve "
          "stress RMSE %.3f MPa\n",
          targets.young * 1e-6, targets.peak * 1e-6, c.spread.runs.empty() ? "search packing" : "seed mean",
          100.0 * (at.young / targets.young - 1.0), 100.0 * (at.peak / targets.peak - 1.0),
          m.curve.rmse * 1e-6);
    }
  }
  std::printf("wall time %.1f s -> %s\n", c.wall_s, dir.string().c_str());
  return rc;
}

}  // namespace

Runner add_calibrate_command(CLI::App& app) {
  auto o = std::make_shared<CalibrateOptions>();
  auto* cmd = app.add_subcommand("calibrate",
                                 "find the micro-parameters that reproduce measured E, nu and peak strength");
  cmd->add_option("targets", o->targets,
                  "targets: TOML [targets] / JSON with modulus_mpa, poisson, peak_mpa, or a measured "
                  "data set (folder or dataset.toml; its summaries, or the E, nu and peak of its curves)")
      ->required();
  cmd->add_option("--scene", o->scene, "scene to calibrate (default: the paper's intact grain)");
  cmd->add_option("--fit", o->fit,
                  "target: E, nu and peak (features), the whole measured curves (whole_curve), or auto: "
                  "the whole curves where their noise leaves E or the peak less certain than its tolerance")
      ->check(CLI::IsMember({to_string(CalibrationFit::Automatic), to_string(CalibrationFit::Features),
                             to_string(CalibrationFit::WholeCurve)}))
      ->capture_default_str();
  cmd->add_option("-o,--out", o->out, "output folder")->capture_default_str();
  cmd->add_option("--small-scale", o->staged.small_scale,
                  "geometry factor of the first-stage specimen (0: no small stage)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--small-runs", o->staged.small_runs, "model runs at most on the small specimen")
      ->check(decimal_count(1, 100))
      ->capture_default_str();
  cmd->add_option("--full-runs", o->staged.full_runs, "model runs at most on the full specimen")
      ->check(decimal_count(1, 100))
      ->capture_default_str();
  cmd->add_option("--seeds", o->staged.seeds, "packing seeds for the spread")
      ->check(decimal_count(1, 100))
      ->capture_default_str();
  cmd->add_flag("!--no-mean-correction", o->staged.mean_correction, "skip the secant step on the seed mean");
  cmd->add_option("--tol-modulus", o->staged.young_tolerance, "relative tolerance on E")
      ->check(CLI::Range(1e-6, 1.0))
      ->capture_default_str();
  cmd->add_option("--tol-poisson", o->staged.poisson_tolerance, "absolute tolerance on nu")
      ->check(CLI::Range(1e-6, 1.0))
      ->capture_default_str();
  cmd->add_option("--tol-peak", o->staged.peak_tolerance, "relative tolerance on the peak")
      ->check(CLI::Range(1e-6, 1.0))
      ->capture_default_str();
  return [cmd, o]() { return *cmd ? calibrate_command(*o) : -1; };
}

}  // namespace gf::cli
