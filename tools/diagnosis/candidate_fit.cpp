// candidate_fit.cpp: prediction, fit, folds and uncertainty of a candidate model.
#include "tools/diagnosis/candidate_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tools/diagnosis/statistics.hpp"
#include "tools/lab/curve_similarity.hpp"
#include "tools/lab/least_squares.hpp"

namespace gf::diagnosis {
namespace {

constexpr double kMPa = 1e6;

std::vector<double> cause_part(const std::vector<double>& theta) { return {theta.begin() + 2, theta.end()}; }

// Residuals of one test whose squares sum to its squared error (MPa); fixed count per test.
// The rows compared are fixed by the measured curve, not by the prediction: every measured row
// up to the measured peak, and the post-peak rows up to the end of the shorter curve (a run
// stops on its own post-peak drop, a lab curve wherever the lab stopped; header). A prediction
// that ends before the measured peak has failed there: it carries its last stress at the rows
// it did not reach. Without this the compared range moved with the parameters and the fit could
// shrink it: strengths x 0.06 and moduli x 0.35 made a specimen that fails at 0.7 % strain and
// 0.7 MPa, compared with the toe of a curve that peaks at 13 MPa and 4 % (README, status).
void append_residuals(const LabCurve& p, const TestInput& t, std::vector<double>& out) {
  if (t.curve) {
    const LabCurve& c = *t.curve;
    const double measured_peak_strain = t.strain_at_peak.value_or(0.0);
    const size_t first = out.size();
    size_t n = 0;
    for (size_t k = 0; k < c.strain.size(); ++k) {
      const bool unreached = c.strain[k] > p.strain.back() && c.strain[k] <= measured_peak_strain;
      const double m = unreached ? p.stress.back() : value_at(p.strain, p.stress, c.strain[k]);
      const bool inside = !std::isnan(m) && (unreached || c.strain[k] <= p.strain.back());
      out.push_back(inside ? (m - c.stress[k]) / kMPa : 0.0);
      n += inside;
    }
    const double w = n ? 1.0 / std::sqrt(static_cast<double>(n)) : 0.0;
    for (size_t k = first; k < out.size(); ++k) out[k] *= w;
    return;
  }
  const CurveFeatures f = curve_features(p);
  const double half = 0.5 * t.strain_at_peak.value_or(t.peak / t.modulus);
  out.push_back((f.peak - t.peak) / kMPa / std::sqrt(2.0));
  out.push_back((f.modulus - t.modulus) * half / kMPa / std::sqrt(2.0));
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 1.0 : v[v.size() / 2];
}

}  // namespace

LabCurve predict(const CandidateModel& m, const std::vector<double>& theta, const TestInput& t, int seed) {
  const std::vector<double> p = cause_part(theta);
  const bool shape = m.cause && m.cause->shape_cause();
  const LabCurve base = shape ? m.library->curve(t.conditions.geometry, m.cause->name(), p, seed)
                              : m.library->curve(t.conditions.geometry, "none", {0.0}, seed);
  Factors f;
  if (m.cause && !shape) f = m.cause->factors(p, t.conditions, *m.references);
  return similar_curve(base, std::exp(theta[0]) * f.modulus, std::exp(theta[1]) * f.strength);
}

double test_error(const LabCurve& prediction, const TestInput& t) {
  std::vector<double> r;
  append_residuals(prediction, t, r);
  double s = 0.0;
  for (double x : r) s += x * x;
  return std::sqrt(s) * kMPa;
}

Split make_split(const std::vector<std::string>& roles) {
  Split s;
  std::vector<size_t> free;  // tests without a role: the tool splits them
  for (size_t k = 0; k < roles.size(); ++k) {
    if (roles[k] == "validate") {
      s.validation.push_back(k);
      continue;
    }
    s.calibration.push_back(k);
    if (roles[k] != "calibrate") free.push_back(k);
  }
  if (!s.validation.empty() && !s.calibration.empty()) {
    s.kind = "roles";  // the tests without a role calibrate beside those that say so
    s.train = {s.calibration};
    s.held_out = {s.validation};
  } else if (s.validation.empty() && !free.empty() && s.calibration.size() >= 2) {
    s.kind = "leave_one_out";  // each test without a role in turn, "calibrate" ones always fitted
    for (size_t k : free) {
      std::vector<size_t> train;
      for (size_t j : s.calibration)
        if (j != k) train.push_back(j);
      s.train.push_back(train);
      s.held_out.push_back({k});
    }
  } else {
    s.kind = "none";  // one test, or every test "calibrate": nothing to hold out
  }
  return s;
}

double rmse_over(const CandidateModel& m, const std::vector<double>& theta,
                 const std::vector<TestInput>& tests, const std::vector<size_t>& which, int seed) {
  double s = 0.0;
  for (size_t t : which) {
    const double e = test_error(predict(m, theta, tests[t], seed), tests[t]);
    s += e * e;
  }
  return which.empty() ? 0.0 : std::sqrt(s / static_cast<double>(which.size()));
}

std::vector<double> fit_candidate(const CandidateModel& m, const std::vector<TestInput>& tests,
                                  const std::vector<size_t>& train, int seed) {
  FitProblem f;
  f.start = {0.0, 0.0};
  f.lower = {std::log(0.05), std::log(0.05)};
  f.upper = {std::log(20.0), std::log(20.0)};
  f.step = {1e-4, 1e-4};
  for (const auto& p : m.parameters) {
    f.start.push_back(p.start);
    f.lower.push_back(p.lower);
    f.upper.push_back(p.upper);
    f.step.push_back(p.step);
  }
  f.residuals = [&](const std::vector<double>& x, std::vector<double>& r) {
    r.clear();
    for (size_t t : train) append_residuals(predict(m, x, tests[t], seed), tests[t], r);
  };
  std::vector<std::vector<double>> starts = {f.start};
  if (m.cause && m.cause->shape_cause())
    for (const std::vector<double>& v : grid_points(*m.cause, *m.references)) {
      std::vector<double> s = f.start;
      std::copy(v.begin(), v.end(), s.begin() + 2);
      starts.push_back(s);
    }
  std::vector<double> best;
  double best_cost = std::numeric_limits<double>::infinity();
  for (auto start : starts) {
    std::vector<double> e_ratio, p_ratio;  // scaling start: E and peak ratios at unit factors
    for (size_t t : train) {
      const CurveFeatures pf = curve_features(predict(m, start, tests[t], seed));
      if (!pf.valid) continue;
      e_ratio.push_back(tests[t].modulus / pf.modulus);
      p_ratio.push_back(tests[t].peak / pf.peak);
    }
    start[0] = std::log(median(e_ratio));
    start[1] = std::log(median(p_ratio));
    f.start = start;
    const FitResult r = least_squares(f);
    if (r.cost < best_cost) {
      best_cost = r.cost;
      best = r.x;
    }
  }
  return best;
}

CandidateScore score_candidate(const CandidateModel& m, const std::vector<TestInput>& tests,
                               const Split& split, int seeds) {
  CandidateScore s;
  s.theta = fit_candidate(m, tests, split.calibration);
  s.fit_rmse = rmse_over(m, s.theta, tests, split.calibration);
  s.heldout_error.assign(tests.size(), std::numeric_limits<double>::quiet_NaN());
  s.fold_of.assign(tests.size(), -1);
  double sum = 0.0;
  size_t n = 0;
  for (size_t f = 0; f < split.train.size(); ++f) {
    s.fold_theta.push_back(split.kind == "roles" ? s.theta : fit_candidate(m, tests, split.train[f]));
    for (size_t t : split.held_out[f]) {
      const double e = test_error(predict(m, s.fold_theta.back(), tests[t]), tests[t]);
      s.heldout_error[t] = e;
      s.fold_of[t] = static_cast<int>(f);
      sum += e * e;
      ++n;
    }
  }
  s.heldout_rmse = n ? std::sqrt(sum / static_cast<double>(n)) : s.fit_rmse;
  s.score = s.heldout_rmse;  // the parameters' penalty is in the held-out error itself (header)
  // uncertainty: jackknife over the calibration tests, and the seeds
  std::vector<std::vector<double>> jack;
  if (split.kind == "leave_one_out") {
    jack = s.fold_theta;
  } else if (split.calibration.size() >= 2) {
    for (size_t leave : split.calibration) {
      std::vector<size_t> train;
      for (size_t t : split.calibration)
        if (t != leave) train.push_back(t);
      jack.push_back(fit_candidate(m, tests, train));
    }
  }
  std::vector<std::vector<double>> by_seed;
  if (seeds >= 2)
    for (int k = 0; k < seeds; ++k) by_seed.push_back(fit_candidate(m, tests, split.calibration, k));
  const auto column = [](const std::vector<std::vector<double>>& v, size_t j) {
    std::vector<double> c;
    for (const auto& x : v) c.push_back(x[j]);
    return c;
  };
  for (size_t j = 0; j < s.theta.size(); ++j) {
    const double J = static_cast<double>(jack.size()), K = static_cast<double>(by_seed.size());
    double var = 0.0;
    if (J >= 2) var += squared_deviations(column(jack, j)) * (J - 1.0) / J;     // jackknife variance
    if (K >= 2) var += squared_deviations(column(by_seed, j)) / (K - 1.0) / K;  // of the mean of K seeds
    s.theta_sd.push_back(std::sqrt(var));
  }
  return s;
}

}  // namespace gf::diagnosis
