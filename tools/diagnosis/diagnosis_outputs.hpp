// diagnosis_outputs.hpp: the files of a diagnosis in OUT_DIR: diagnosis.json, report.md and the
// plots under plots/ (PNG with its .dat and .gp, tools/io/plots.hpp). Every file is written
// under a temporary name and renamed (plots: a temporary folder renamed over plots/), and
// diagnosis.json last, so a folder with a diagnosis.json holds a complete diagnosis.
//
// diagnosis.json (stresses in MPa, errors in MPa, relative values as fractions unless *_pct):
//   dataset, dataset_folder, version, base_scene, wall_time_s, warnings [text]
//   baseline: params {modulus_factor, strength_factor, stiffness_ratio, contact_modulus_mpa,
//             bond_modulus_mpa, platen_modulus_mpa, bond_tensile_strength_mpa,
//             bond_cohesion_mpa}, params_sd {modulus_factor, strength_factor}, fit_rmse_mpa,
//             heldout_rmse_mpa (direct runs), surrogate_heldout_rmse_mpa, score,
//             stiffness_ratio {fitted, ratio, base_ratio, target_poisson, probe_ratios,
//             probe_poisson, note},
//             per_test [{id, role, rmse_mpa (direct), surrogate_rmse_mpa, peak_error_pct,
//             modulus_error_pct, noise_mpa, balls}]
//   discrepancies: the significant ones [{feature, varies_with (platen_speed_m_s |
//             temperature_c | height_to_width | none), size, text, regressor, slope,
//             standard_error, threshold, floor, per_test {id: difference}}]
//   discrepancy_analysis: every (feature, condition) analysed, same keys plus significant
//   candidates: every cause, the fitted ones by score (best first), then those not fitted
//             [{cause, extension, identifiable, identifiability_reason, signature,
//             signature_text, simulable, simulable_reason (why the scene refuses its keys, or
//             ""), fitted, reason, params {modulus_factor,
//             strength_factor, <cause parameters>}, params_sd, fit_rmse_mpa, heldout_rmse_mpa,
//             score, gain_relative}] (not fitted: params {}, the baseline's RMSEs and score)
//   cause, naming (the sentence that decided it)
//   extended {cause, params, params_sd, heldout_rmse_mpa, surrogate_heldout_rmse_mpa, route}
//   gain {heldout_rmse_before_mpa, heldout_rmse_after_mpa, relative, route}
//   split {kind (roles | leave_one_out | none), calibrate [ids], validate [ids]}
//   criterion {text, min_gain, noise_floor_mpa}
//   noise {rms_mpa, per_test {id: mpa}, method}; seed_spread {rms_mpa, seeds, method}
//   surrogate_error {rmse_mpa, relative_to_peak, method}
//   rate_mapping {simulated_platen_speed_m_s, rmse_mpa, relative_to_peak, method}
//   identifiability {cause: {identifiable, reason}}
//   references {strain_rate_per_s, temperature_c, wlf_c1, wlf_c2_k, closure_grid_max_mm}
//   resolution {balls_target, radius_min_mm, balls_per_test {id: balls}}
//   simulations {run, cached, specimens_packed, simulation_wall_s}
#pragma once
#include <filesystem>

#include <nlohmann/json.hpp>

#include "tools/diagnosis/diagnosis_result.hpp"

namespace gf::diagnosis {

nlohmann::json diagnosis_json(const DiagnosisResult& r);

// A candidate's modulus and strength factors against the base scene's micro-parameters (the
// library's re-centring times the fitted ones), with their sd.
struct BaseFactors {
  double modulus = 1.0, strength = 1.0, modulus_sd = 0.0, strength_sd = 0.0;
};
BaseFactors base_factors(const DiagnosisResult& r, const CandidateReport& c);

// Writes the plots into `folder` and returns report.md's text (plots referenced as plots/...).
std::string diagnosis_report(const DiagnosisResult& r, const std::filesystem::path& folder);

void write_diagnosis_outputs(const DiagnosisResult& r, const std::filesystem::path& out);

}  // namespace gf::diagnosis
