// calibration_run.cpp: the stages of calibration_run.hpp and calibration.json.
#include "tools/calibration/calibration_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

#include "scenes/genesis.hpp"
#include "tools/calibration/calibration_cache.hpp"
#include "tools/calibration/calibration_model.hpp"
#include "tools/calibration/curve_target.hpp"

namespace gf {

nlohmann::json micro_parameters_json(const MicroParameters& p) {
  return {{"contact_modulus_Pa", p.contact_modulus},
          {"bond_modulus_Pa", p.bond_modulus},
          {"contact_stiffness_ratio", p.contact_stiffness_ratio},
          {"bond_stiffness_ratio", p.bond_stiffness_ratio},
          {"bond_tensile_strength_Pa", p.tensile_strength},
          {"bond_cohesion_Pa", p.cohesion},
          {"friction", p.friction},
          {"platen_modulus_Pa", p.platen_modulus}};
}

namespace {

nlohmann::json macro_json(const MacroProperties& m) {
  return {{"young_modulus_Pa", m.young}, {"poisson_ratio", m.poisson}, {"peak_stress_Pa", m.peak}};
}

// The errors the search minimised (with the whole curve: E and peak over those of the best match)
// and, with the whole curve, its RMSE and the errors against the targets' E and peak.
nlohmann::json errors_json(const MacroProperties& m, const CalibrationTargets& t) {
  const TargetMisfit r = target_misfit(m, t);
  if (!r.valid)
    return {{"young_relative", nullptr}, {"peak_relative", nullptr}, {"poisson_absolute", nullptr}};
  nlohmann::json j = {{"young_relative", r.young_error()}, {"peak_relative", r.peak_error()}};
  j["poisson_absolute"] = t.poisson ? nlohmann::json(r.poisson) : nlohmann::json(nullptr);
  if (t.fit == CalibrationFit::WholeCurve) {
    j["curve_rmse_Pa"] = r.curve.rmse;
    j["young_relative_to_targets"] = m.young / t.young - 1.0;  // read off the curves or the summaries
    j["peak_relative_to_targets"] = m.peak / t.peak - 1.0;
  }
  return j;
}

nlohmann::json iteration_json(const CalibrationIteration& it) {
  return {{"evaluation", it.evaluation},
          {"stage", it.stage},
          {"step", it.step},
          {"seed", it.seed},
          {"params", micro_parameters_json(it.params)},
          {"simulated", macro_json(it.simulated)},
          {"young_error", it.young_error},
          {"poisson_error", it.poisson_error},
          {"peak_error", it.peak_error},
          {"curve_rmse_Pa", it.curve_rmse},
          {"worst_over_tolerance", it.worst},
          {"wall_s", it.wall_s}};
}

double worst_over_tolerance(const MacroProperties& m, const CalibrationTargets& t,
                            const StagedCalibrationOptions& o) {
  const TargetMisfit r = target_misfit(m, t);
  if (!r.valid) return std::numeric_limits<double>::infinity();
  double worst =
      std::max(std::abs(r.young_error()) / o.young_tolerance, std::abs(r.peak_error()) / o.peak_tolerance);
  if (t.poisson) worst = std::max(worst, std::abs(r.poisson) / o.poisson_tolerance);
  return worst;
}

nlohmann::json spread_json(const SeedSpread& s, const CalibrationTargets& t) {
  nlohmann::json j = {{"seeds", s.seeds},
                      {"mean", macro_json(s.mean)},
                      {"sd", macro_json(s.sd)},
                      {"runs", nlohmann::json::array()}};
  for (const auto& r : s.runs) j["runs"].push_back(macro_json(r));
  if (!s.runs.empty()) j["mean_error"] = errors_json(s.mean, t);
  return j;
}

}  // namespace

StagedCalibration run_staged_calibration(const SceneDescription& given, const CalibrationTargets& chosen,
                                         const StagedCalibrationOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  CalibrationTargets targets = chosen;
  if (targets.fit == CalibrationFit::Automatic) choose_fit(targets, o.young_tolerance, o.peak_tolerance);
  // The packing contacts are pinned to the given scene's, so that every run, the spread and the
  // calibrated scene pack alike whatever micro-parameters they carry.
  SceneDescription scene = given;
  const ContactMaterial packed_with = packing_contact(given.packing, given.materials);
  scene.packing.modulus = packed_with.modulus;
  scene.packing.stiffness_ratio = packed_with.stiffness_ratio;
  const auto counts = std::make_shared<CalibrationRunCounts>();
  const auto model_of = [&](const std::function<MacroModel(const SceneDescription&)>& make,
                            const SceneDescription& model_scene) {
    MacroModel m = make(model_scene);
    return o.cache_folder.empty() ? m : cached_model(std::move(m), model_scene, o.cache_folder, counts);
  };
  const auto make_model = [&](const SceneDescription& model_scene) {
    return model_of(o.make_model ? o.make_model : packed_simulator_model, model_scene);
  };
  StagedCalibration c;
  c.targets = targets;
  c.start = c.params = micro_parameters_of(scene.materials);
  const uint64_t seed = scene.packing.seed;
  CalibrationSettings s;
  s.seed = seed;
  s.on_iteration = o.on_iteration;
  int runs = 0;
  const bool small_stage = o.small_scale > 0.0 && o.small_scale < 1.0;
  if (small_stage) {
    s.stage = "small specimen";
    s.max_evaluations = o.small_runs;
    s.young_tolerance = 0.5 * o.young_tolerance;
    s.poisson_tolerance = 0.5 * o.poisson_tolerance;
    s.peak_tolerance = 0.5 * o.peak_tolerance;
    c.stages.push_back(calibrate(make_model(scaled_specimen(scene, o.small_scale)), c.params, targets, s));
    runs = static_cast<int>(c.stages.back().iterations.size());
    c.params = c.stages.back().params;
    s.jacobian = c.stages.back().jacobian;
  }
  const bool stop = small_stage && c.stages.back().status == CalibrationStatus::Unreachable;
  const MacroModel full = make_model(scene);
  if (!stop) {
    s.stage = "full specimen";
    s.max_evaluations = o.full_runs;
    s.first_evaluation = runs + 1;
    s.young_tolerance = o.young_tolerance;
    s.poisson_tolerance = o.poisson_tolerance;
    s.peak_tolerance = o.peak_tolerance;
    c.stages.push_back(calibrate(full, c.params, targets, s));
    c.params = c.stages.back().params;
    c.simulated = c.stages.back().simulated;
    if (c.stages.back().status != CalibrationStatus::Unreachable && !c.stages.back().iterations.empty()) {
      std::vector<uint64_t> seeds;
      for (int k = 0; k < o.seeds; ++k) seeds.push_back(seed + static_cast<uint64_t>(k));
      const MacroModel check = o.make_check_model ? model_of(o.make_check_model, scene) : full;
      c.spread = seed_spread(check, c.params, seeds);
      c.mean_within_tolerance = worst_over_tolerance(c.spread.mean, targets, o) <= 1.0;
      if (o.mean_correction && !c.mean_within_tolerance) {
        const MicroParameters corrected =
            secant_correction(c.params, c.spread.mean, targets, c.stages.back().jacobian);
        SeedSpread again = seed_spread(check, corrected, seeds);
        if (worst_over_tolerance(again.mean, targets, o) < worst_over_tolerance(c.spread.mean, targets, o)) {
          c.spread_before_correction = c.spread;
          c.spread = again;
          c.params = corrected;
          c.mean_corrected = true;
          c.mean_within_tolerance = worst_over_tolerance(c.spread.mean, targets, o) <= 1.0;
        }
      }
    }
  }
  c.status = c.stages.back().status;
  c.explanation = c.stages.back().explanation;
  c.calibrated_scene = scene;
  apply_micro_parameters(c.params, c.calibrated_scene.materials);
  c.calibrated_scene.name = scene.name + "-calibrated";
  c.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  c.runs_simulated = counts->simulated;
  c.runs_from_cache = counts->from_cache;
  return c;
}

nlohmann::json calibration_json(const StagedCalibration& c) {
  nlohmann::json j;
  j["version"] = GRAINFRAC_VERSION;
  j["targets"] = {
      {"young_modulus_Pa", c.targets.young},
      {"peak_stress_Pa", c.targets.peak},
      {"poisson_ratio", c.targets.poisson ? nlohmann::json(*c.targets.poisson) : nlohmann::json(nullptr)},
      {"source", c.targets.source},
      {"fit", to_string(c.targets.fit)},
      {"fit_reason", c.targets.fit_reason}};
  j["status"] = to_string(c.status);
  j["explanation"] = c.explanation;
  j["method"] =
      std::string(
          c.targets.fit == CalibrationFit::WholeCurve
              ? "the whole measured curves as the target (the moduli and strengths factors that match "
                "the simulated curve to them best, by similarity; a strain offset per curve for its "
                "toe); "
              : "E, nu and peak as the targets; ") +
      "scaling step (E ~ moduli, peak ~ bond strengths) + stiffness-ratio probe, then "
      "Levenberg-Marquardt with Broyden Jacobian updates; small specimen first, then full";
  nlohmann::json stages = nlohmann::json::array(), runs = nlohmann::json::array();
  for (const auto& s : c.stages) {
    nlohmann::json st = {{"status", to_string(s.status)},
                         {"explanation", s.explanation},
                         {"runs", s.iterations.size()},
                         {"best", iteration_json(s.best)}};
    if (s.poisson_at_min_ratio) st["poisson_at_min_stiffness_ratio"] = *s.poisson_at_min_ratio;
    if (s.poisson_at_max_ratio) st["poisson_at_max_stiffness_ratio"] = *s.poisson_at_max_ratio;
    if (!s.iterations.empty()) st["stage"] = s.iterations.front().stage;
    stages.push_back(st);
    for (const auto& it : s.iterations) runs.push_back(iteration_json(it));
  }
  j["stages"] = stages;
  j["iterations"] = runs;
  j["start_params"] = micro_parameters_json(c.start);
  j["params"] = micro_parameters_json(c.params);
  j["simulated_stage_result"] = macro_json(c.simulated);  // full specimen, packing of the search
  j["remaining_error_stage_result"] = errors_json(c.simulated, c.targets);
  j["seed_spread"] = spread_json(c.spread, c.targets);
  j["seed_spread"]["fresh_genesis"] = true;
  j["mean_within_tolerance"] = c.mean_within_tolerance;
  j["mean_corrected"] = c.mean_corrected;
  if (c.mean_corrected)
    j["seed_spread_before_correction"] = spread_json(c.spread_before_correction, c.targets);
  j["paper_table3"] = {
      {"contact_modulus_Pa", 424e6}, {"stiffness_ratio", 1.175}, {"bond_strength_Pa", 11.2e6}};
  j["wall_time_s"] = c.wall_s;
  return j;
}

}  // namespace gf
