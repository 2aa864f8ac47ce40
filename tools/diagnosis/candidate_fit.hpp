// candidate_fit.hpp: a candidate model (the baseline or the baseline with one cause), its
// prediction of a test, its fit and its held-out score.
//
// Parameters theta = (ln a, ln s, the cause's parameters): a and s are the baseline's modulus
// and strength factors (tools/lab/curve_similarity.hpp), fitted with every cause. A test t of geometry g is
// predicted as s_t sigma_g(a_t eps / s_t; p) with sigma_g the library curve of g (seed mean,
// or one seed) at the shape parameter p, and (a_t, s_t) = (a, s) x the cause's factors at the
// test's conditions.
// Error of a test: the stress RMSE at the measured strains, every measured row up to the
// measured peak (a prediction that fails before it carries its last stress there) and the
// post-peak rows up to the end of the shorter curve;
// for a summary-only test, the RMS of the peak error and of the modulus error x half the
// strain at peak (or half peak / E without it). The fit minimises the sum over its tests of
// the squared errors (each test weighs the same, however many rows it has) by
// tools/lab/least_squares.hpp, from the median ratios of measured to predicted E and peak, and from each
// simulated point of a shape cause's parameters in turn (the best is kept).
// Held-out score: every test of the split's held-out sets predicted by the fold that did not
// see it; heldout RMSE = sqrt(mean of the squared test errors); score = heldout RMSE, the one
// criterion (cross-validated error). Extra parameters are penalised by it already: a parameter
// that fits the calibration tests' noise instead of an effect raises the error of the tests it
// did not see. A factor such as sqrt(1 + 2 k / n) (Akaike's final prediction error) turns an
// error on the fitted tests into an estimate of the error on new ones; applied on top of a
// held-out error it counted the parameters twice (a 2-parameter cause fitted on 3 tests had
// its held-out error x 1.53, and a real temperature effect lost to the baseline).
// Uncertainty: jackknife over the calibration tests (the leave-one-out folds, or refits that
// leave each calibration test out) combined with the spread of refits on each packing seed
// alone, sd^2 = jackknife variance + seed variance / K.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "tools/diagnosis/cause.hpp"
#include "tools/diagnosis/response_library.hpp"

namespace gf::diagnosis {

struct TestInput {
  TestConditions conditions;
  std::optional<LabCurve> curve;     // measured, stress in Pa
  double modulus = 0.0, peak = 0.0;  // measured (summary, else the curve's features), Pa
  std::optional<double> strain_at_peak, poisson;
};

struct CandidateModel {
  const Cause* cause = nullptr;
  std::vector<CauseParameter> parameters;  // the cause's
  const ResponseLibrary* library = nullptr;
  const References* references = nullptr;
};

LabCurve predict(const CandidateModel& m, const std::vector<double>& theta, const TestInput& t,
                 int seed = -1);
double test_error(const LabCurve& prediction, const TestInput& t);  // Pa

// The tests' roles as the data set gives them ("calibrate", "validate" or "" for none). "roles":
// the "validate" tests are held out, all others calibrate. "leave_one_out" (no "validate"): each
// test without a role is held out in turn, the "calibrate" ones are in every fit. "none": one test,
// or all "calibrate". Every test "validate" leaves nothing to fit: the caller refuses it first.
struct Split {
  std::string kind;                                  // "roles" | "leave_one_out" | "none"
  std::vector<size_t> calibration, validation;       // test indices: fitted by the final fit, held out
  std::vector<std::vector<size_t>> train, held_out;  // folds
};
Split make_split(const std::vector<std::string>& roles);

std::vector<double> fit_candidate(const CandidateModel& m, const std::vector<TestInput>& tests,
                                  const std::vector<size_t>& train, int seed = -1);
double rmse_over(const CandidateModel& m, const std::vector<double>& theta,
                 const std::vector<TestInput>& tests, const std::vector<size_t>& which, int seed = -1);  // Pa

struct CandidateScore {
  std::vector<double> theta, theta_sd;          // fit on the calibration tests, uncertainty
  std::vector<std::vector<double>> fold_theta;  // per fold
  std::vector<double> heldout_error;            // per test (Pa); NaN where not held out
  std::vector<int> fold_of;                     // per test: the fold that held it out (-1: none)
  double fit_rmse = 0.0, heldout_rmse = 0.0, score = 0.0;
};
CandidateScore score_candidate(const CandidateModel& m, const std::vector<TestInput>& tests,
                               const Split& split, int seeds);

}  // namespace gf::diagnosis
