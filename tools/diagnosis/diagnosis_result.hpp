// diagnosis_result.hpp: everything a diagnosis found, as the outputs (diagnosis_json.cpp,
// diagnosis_report.cpp) write it. Stresses in Pa, strains as fractions.
#pragma once
#include <string>
#include <vector>

#include "tools/calibration/calibration.hpp"
#include "tools/diagnosis/candidate_fit.hpp"
#include "tools/diagnosis/discrepancies.hpp"
#include "tools/diagnosis/stiffness_ratio.hpp"

namespace gf::diagnosis {

struct CandidateReport {
  std::string cause, extension;
  Verdict identifiable, signature;
  bool simulable = false;        // the scene parser takes its keys at every test's conditions
  std::string simulable_reason;  // else "at test 'ID': " and the parser's message (key, what was expected)
  bool fitted = false;           // fitted and scored (else: reason)
  std::string reason;            // why not fitted, or ""
  std::vector<CauseParameter> parameters;
  CandidateScore score;  // fitted: its own; not fitted: the baseline's
  double gain = 0.0;     // 1 - heldout / baseline heldout
};

struct TestReport {
  std::string id, role;  // role in the split: calibrate | validate | held out in turn
  TestInput input;
  double noise = 0.0;  // Pa (curves)
  FeatureComparison features;
  LabCurve baseline, baseline_direct, extended, extended_direct;  // held-out predictions
  bool has_extended_direct = false;
  double baseline_error = 0.0, baseline_direct_error = 0.0;  // Pa
  double extended_error = 0.0, extended_direct_error = 0.0;
  double peak_error = 0.0, modulus_error = 0.0;  // baseline held-out, relative
  double surrogate_error = 0.0;                  // RMSE of the surrogate against the direct baseline run, Pa
  size_t balls = 0;
};

struct DiagnosisResult {
  std::string dataset, dataset_folder, base_scene, version;
  References references;
  Split split;
  std::string criterion;
  double min_gain = 0.0;
  size_t balls_target = 0;
  double radius_min = 0.0;  // m
  int seeds = 0;
  StiffnessRatioFit stiffness_ratio;
  MicroParameters baseline_params;  // micro-parameters of the calibrated baseline
  // the library's moduli and strengths against the base scene's (re-centring, diagnosis.hpp);
  // a candidate's fitted factors exp(theta[0..1]) are relative to the library
  double centre_modulus = 1.0, centre_strength = 1.0;
  std::vector<TestReport> tests;
  std::vector<Discrepancy> discrepancies;   // every analysed one
  std::vector<CandidateReport> candidates;  // best first
  CandidateReport baseline;                 // `none`
  std::string cause = "none", naming;       // the named cause and why
  CandidateReport extended;                 // the final model
  std::string extended_route;               // "direct" or why the surrogate
  double gain_before = 0.0, gain_after = 0.0, gain_relative = 0.0;
  std::string gain_route;
  double noise = 0.0, seed_spread = 0.0, noise_floor = 0.0;  // Pa
  double surrogate_error = 0.0, surrogate_error_relative = 0.0;
  double rate_mapping_error = 0.0, rate_mapping_error_relative = 0.0;
  std::vector<std::string> warnings;  // limits of this diagnosis a reader must know
  size_t simulations_run = 0, simulations_cached = 0, specimens_packed = 0;
  double simulation_wall_s = 0.0, wall_s = 0.0;
};

}  // namespace gf::diagnosis
