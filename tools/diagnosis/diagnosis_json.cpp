// diagnosis_json.cpp: diagnosis.json (keys in diagnosis_outputs.hpp).
#include <cmath>

#include "tools/diagnosis/diagnosis_outputs.hpp"

namespace gf::diagnosis {
namespace {

nlohmann::json number(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }
nlohmann::json mpa(double pa) { return number(pa * 1e-6); }

// params {modulus_factor, strength_factor, cause parameters}; sd: the same keys
nlohmann::json params_json(const DiagnosisResult& r, const CandidateReport& c, bool sd) {
  if (!c.fitted || (sd && c.score.theta_sd.size() < c.score.theta.size())) return nlohmann::json::object();
  const BaseFactors f = base_factors(r, c);
  const std::vector<double>& v = sd ? c.score.theta_sd : c.score.theta;
  nlohmann::json p = {{"modulus_factor", number(sd ? f.modulus_sd : f.modulus)},
                      {"strength_factor", number(sd ? f.strength_sd : f.strength)}};
  for (size_t k = 0; k < c.parameters.size() && k + 2 < v.size(); ++k)
    p[c.parameters[k].name] = number(v[k + 2]);
  if (!sd && p.contains("strength_factor_variance") && p["strength_factor_variance"].get<double>() > 0.0)
    p["weibull_modulus"] = weibull_modulus_of_variance(p["strength_factor_variance"].get<double>());
  return p;
}

nlohmann::json discrepancy_json(const Discrepancy& d, bool with_flag) {
  nlohmann::json j = {{"feature", d.feature},
                      {"varies_with", d.varies_with},
                      {"size", number(d.size)},
                      {"text", d.text},
                      {"regressor", d.regressor},
                      {"slope", number(d.slope)},
                      {"standard_error", number(d.standard_error)},
                      {"threshold", number(d.threshold)},
                      {"floor", number(d.floor)}};
  nlohmann::json per_test = nlohmann::json::object();
  for (size_t k = 0; k < d.ids.size(); ++k) per_test[d.ids[k]] = number(d.difference[k]);
  j["per_test"] = per_test;
  if (with_flag) j["significant"] = d.significant;
  return j;
}

}  // namespace

BaseFactors base_factors(const DiagnosisResult& r, const CandidateReport& c) {
  BaseFactors f;
  f.modulus = r.centre_modulus * std::exp(c.score.theta[0]);
  f.strength = r.centre_strength * std::exp(c.score.theta[1]);
  if (c.score.theta_sd.size() >= 2) {  // sd of exp(x): exp(x) sd(x)
    f.modulus_sd = f.modulus * c.score.theta_sd[0];
    f.strength_sd = f.strength * c.score.theta_sd[1];
  }
  return f;
}

nlohmann::json diagnosis_json(const DiagnosisResult& r) {
  nlohmann::json j;
  j["dataset"] = r.dataset;
  j["dataset_folder"] = r.dataset_folder;
  j["version"] = r.version;
  j["base_scene"] = r.base_scene;
  const MicroParameters& m = r.baseline_params;
  nlohmann::json bp = params_json(r, r.baseline, false);
  bp["stiffness_ratio"] = m.contact_stiffness_ratio;
  bp["contact_modulus_mpa"] = m.contact_modulus * 1e-6;
  bp["bond_modulus_mpa"] = m.bond_modulus * 1e-6;
  bp["platen_modulus_mpa"] = m.platen_modulus * 1e-6;
  bp["bond_tensile_strength_mpa"] = m.tensile_strength * 1e-6;
  bp["bond_cohesion_mpa"] = m.cohesion * 1e-6;
  nlohmann::json per_test = nlohmann::json::array();
  for (const auto& t : r.tests)
    per_test.push_back({{"id", t.id},
                        {"role", t.role},
                        {"rmse_mpa", mpa(t.baseline_direct_error)},
                        {"surrogate_rmse_mpa", mpa(t.baseline_error)},
                        {"peak_error_pct", number(100.0 * t.peak_error)},
                        {"modulus_error_pct", number(100.0 * t.modulus_error)},
                        {"noise_mpa", mpa(t.noise)},
                        {"balls", t.balls}});
  const StiffnessRatioFit& k = r.stiffness_ratio;
  j["baseline"] = {{"params", bp},
                   {"params_sd", params_json(r, r.baseline, true)},
                   {"fit_rmse_mpa", mpa(r.baseline.score.fit_rmse)},
                   {"heldout_rmse_mpa", mpa(r.gain_before)},
                   {"surrogate_heldout_rmse_mpa", mpa(r.baseline.score.heldout_rmse)},
                   {"score", mpa(r.baseline.score.score)},
                   {"per_test", per_test},
                   {"stiffness_ratio",
                    {{"fitted", k.fitted},
                     {"ratio", k.ratio},
                     {"base_ratio", k.base_ratio},
                     {"target_poisson", k.target_poisson},
                     {"probe_ratios", k.probe_ratios},
                     {"probe_poisson", k.probe_poisson},
                     {"note", k.reason}}}};
  nlohmann::json found = nlohmann::json::array(), all = nlohmann::json::array();
  for (const auto& d : r.discrepancies) {
    if (d.significant) found.push_back(discrepancy_json(d, false));
    all.push_back(discrepancy_json(d, true));
  }
  j["discrepancies"] = found;
  j["discrepancy_analysis"] = all;
  nlohmann::json candidates = nlohmann::json::array(), identifiability = nlohmann::json::object();
  for (const auto& c : r.candidates) {
    candidates.push_back({{"cause", c.cause},
                          {"extension", c.extension},
                          {"identifiable", c.identifiable.yes},
                          {"identifiability_reason", c.identifiable.reason},
                          {"signature", c.signature.yes},
                          {"signature_text", c.signature.reason},
                          {"simulable", c.simulable},
                          {"simulable_reason", c.simulable_reason},
                          {"fitted", c.fitted},
                          {"reason", c.reason},
                          {"params", params_json(r, c, false)},
                          {"params_sd", params_json(r, c, true)},
                          {"fit_rmse_mpa", mpa(c.score.fit_rmse)},
                          {"heldout_rmse_mpa", mpa(c.score.heldout_rmse)},
                          {"score", mpa(c.score.score)},
                          {"gain_relative", number(c.gain)}});
    identifiability[c.cause] = {{"identifiable", c.identifiable.yes}, {"reason", c.identifiable.reason}};
  }
  j["candidates"] = candidates;
  j["cause"] = r.cause;
  j["naming"] = r.naming;
  j["extended"] = {{"cause", r.extended.cause},
                   {"params", params_json(r, r.extended, false)},
                   {"params_sd", params_json(r, r.extended, true)},
                   {"heldout_rmse_mpa", mpa(r.gain_after)},
                   {"surrogate_heldout_rmse_mpa", mpa(r.extended.score.heldout_rmse)},
                   {"route", r.extended_route}};
  j["gain"] = {{"heldout_rmse_before_mpa", mpa(r.gain_before)},
               {"heldout_rmse_after_mpa", mpa(r.gain_after)},
               {"relative", number(r.gain_relative)},
               {"route", r.gain_route}};
  nlohmann::json cal = nlohmann::json::array(), val = nlohmann::json::array();
  for (size_t t : r.split.calibration) cal.push_back(r.tests[t].id);
  for (size_t t : r.split.validation) val.push_back(r.tests[t].id);
  j["split"] = {{"kind", r.split.kind}, {"calibrate", cal}, {"validate", val}};
  j["criterion"] = {{"text", r.criterion}, {"min_gain", r.min_gain}, {"noise_floor_mpa", mpa(r.noise_floor)}};
  nlohmann::json noise = nlohmann::json::object();
  for (const auto& t : r.tests)
    if (t.input.curve) noise[t.id] = mpa(t.noise);
  j["noise"] = {{"rms_mpa", mpa(r.noise)},
                {"per_test", noise},
                {"method",
                 "RMS residual of the measured stress about a local quadratic over 7 rows, pre-peak, "
                 "corrected for the fit's degrees of freedom"}};
  j["seed_spread"] = {{"rms_mpa", mpa(r.seed_spread)},
                      {"seeds", r.seeds},
                      {"method",
                       "RMS difference of the calibrated baseline's curves over packing seeds from their "
                       "mean at equal strain, sample-corrected, RMS over the geometries"}};
  j["surrogate_error"] = {{"rmse_mpa", mpa(r.surrogate_error)},
                          {"relative_to_peak", number(r.surrogate_error_relative)},
                          {"method",
                           "similarity surrogate against direct runs at the fitted modulus and strength "
                           "factors of every test (seed means), RMS over the tests"}};
  j["rate_mapping"] = {
      {"simulated_platen_speed_m_s", r.references.simulated_platen_speed},
      {"rmse_mpa", mpa(r.rate_mapping_error)},
      {"relative_to_peak", number(r.rate_mapping_error_relative)},
      {"method", "the median specimen's baseline at the simulated platen speed against half that speed"}};
  j["identifiability"] = identifiability;
  j["references"] = {{"strain_rate_per_s", r.references.strain_rate},
                     {"temperature_c", r.references.temperature_c},
                     {"wlf_c1", r.references.wlf_c1},
                     {"wlf_c2_k", r.references.wlf_c2_k},
                     {"closure_grid_max_mm", r.references.closure_mm}};
  nlohmann::json balls = nlohmann::json::object();
  for (const auto& t : r.tests) balls[t.id] = t.balls;
  j["resolution"] = {
      {"balls_target", r.balls_target}, {"radius_min_mm", r.radius_min * 1e3}, {"balls_per_test", balls}};
  j["simulations"] = {{"run", r.simulations_run},
                      {"cached", r.simulations_cached},
                      {"specimens_packed", r.specimens_packed},
                      {"simulation_wall_s", r.simulation_wall_s}};
  j["warnings"] = r.warnings;
  j["wall_time_s"] = r.wall_s;
  return j;
}

}  // namespace gf::diagnosis
