// cause_heterogeneity.cpp: `strength_heterogeneity`: bond strengths x w, w ~ Weibull(m) with
// mean 1, per bond, seeded (scene table [extensions.heterogeneity] weibull_modulus, seed). A
// shape cause. Its parameter is the variance of the factor, v = Var(w) = Gamma(1 + 2/m) /
// Gamma(1 + 1/m)^2 - 1 (the squared coefficient of variation), simulated at v = 0 (uniform
// strengths, the baseline) and at the variances of m = 8, 4 and 2 (0.022, 0.079, 0.273) and
// interpolated linearly in v between them.
// Why the variance and not 1/m: the specimen's response at a given strain is a function of every
// bond's factor w_b = 1 + d_b; over independent factors of mean 1 its expectation is the
// unscattered response plus (1/2) sum_b (its second derivative in w_b) Var(d) to leading order, the
// first-order and the cross terms vanishing with E[d_b] = 0 and independence. So the response is
// linear in v near the baseline, where a fit that wants a small effect lands, and quadratic in 1/m
// there (Var(w) is about (1.2/m)^2 at these m): a curve interpolated linearly in 1/m a fraction f
// of the way to m = 8 carries f times the m = 8 run's change, a run at that m about f^2 times. At
// commit 0fefdd9 the fit at 300 balls was 1/m = 0.026 (f = 0.21): by this estimate its curve
// carried about 1/f = 5 times the effect of the direct run that checked it, whose held-out gain
// fell short of the surrogate's (README, status).
// Needs curves (a summary cannot show the shape); signature: a rounder pre-peak curve
// (curvature above the baseline's) or earlier crack onset than the baseline, significant on
// average.
// The extension must draw one factor per bond for both strengths (tensile and cohesion), from
// the seed and the bond's identity (the same packing and seed give the same draws at any
// thread count), Weibull with shape m scaled to mean 1 (scale 1 / Gamma(1 + 1/m)).
#include <cmath>

#include "tools/diagnosis/cause.hpp"

namespace gf::diagnosis {
namespace {

double weibull_factor_variance(double m) {
  const double g1 = std::tgamma(1.0 + 1.0 / m);
  return std::tgamma(1.0 + 2.0 / m) / (g1 * g1) - 1.0;
}

class HeterogeneityCause final : public Cause {
 public:
  std::string name() const override { return "strength_heterogeneity"; }
  std::string extension() const override { return "[extensions.heterogeneity]"; }
  Verdict identifiable(const DatasetConditions& d) const override {
    if (d.curves > 0) return {true, std::to_string(d.curves) + " curves"};
    return {false, "summaries alone cannot show the shape of the curve"};
  }
  Verdict signature(const std::vector<Discrepancy>& found) const override {
    if (const Discrepancy* d = significant(found, "curvature", "none"); d && d->size > 0.0)
      return {true, d->text};
    if (const Discrepancy* d = significant(found, "crack_onset", "none"); d && d->size < 0.0)
      return {true, d->text};
    return {false,
            "the curves are not significantly rounder than the baseline's, nor do cracks start earlier"};
  }
  std::vector<CauseParameter> parameters(const std::vector<Discrepancy>&,
                                         const References& r) const override {
    const double top = grid(r)[0].back();
    return {{"strength_factor_variance", "", 0.0, 0.0, top, 1e-3 * top}};
  }
  bool shape_cause() const override { return true; }
  std::vector<std::vector<double>> grid(const References&) const override {
    return {{0.0, weibull_factor_variance(8.0), weibull_factor_variance(4.0), weibull_factor_variance(2.0)}};
  }
  SceneKeys scene_keys(const std::vector<double>& p, const TestConditions&, const References&,
                       uint64_t seed) const override {
    if (p[0] <= 0.0) return {};
    return {{"extensions.heterogeneity", "weibull_modulus", weibull_modulus_of_variance(p[0])},
            {"extensions.heterogeneity", "seed", static_cast<double>(seed), true}};
  }
};

}  // namespace

double weibull_modulus_of_variance(double v) {
  // Var(w) falls monotonically in m; bisection in ln m over m in [0.2, 1e4] (variances from
  // about 250 down to 1.6e-8) to a relative width of 1e-12.
  double lo = std::log(0.2), hi = std::log(1e4);
  while (hi - lo > 1e-12) {
    const double mid = 0.5 * (lo + hi);
    (weibull_factor_variance(std::exp(mid)) > v ? lo : hi) = mid;
  }
  return std::exp(0.5 * (lo + hi));
}

std::unique_ptr<Cause> make_heterogeneity_cause() { return std::make_unique<HeterogeneityCause>(); }

}  // namespace gf::diagnosis
