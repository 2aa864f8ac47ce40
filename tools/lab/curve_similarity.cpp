// curve_similarity.cpp: interpolation, the similarity map, seed means and grid interpolation.
#include "tools/lab/curve_similarity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gf {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

size_t peak_row(const LabCurve& c) {
  return static_cast<size_t>(std::max_element(c.stress.begin(), c.stress.end()) - c.stress.begin());
}

// Every column of `c` at strain `at` (the lateral and crack columns only if present).
void append_at(const LabCurve& c, double at, LabCurve& out, double weight, bool first) {
  const auto add = [&](std::vector<double>& column, const std::vector<double>& source, size_t k) {
    const double v = weight * value_at(c.strain, source, at);
    if (first)
      column.push_back(v);
    else if (k < column.size())
      column[k] += v;
  };
  const size_t k = first ? 0 : out.strain.size() - 1;
  add(out.stress, c.stress, k);
  if (!c.lateral.empty()) add(out.lateral, c.lateral, k);
  if (!c.cracks.empty()) add(out.cracks, c.cracks, k);
}

// The weighted mean of curves at equal normalised strain eps / eps_peak, the strain at peak
// averaged with the same weights, at the normalised strains of the first curve up to the
// shortest end.
LabCurve weighted_mean(const std::vector<const LabCurve*>& curves, const std::vector<double>& weights) {
  std::vector<double> peak_strain;
  double mean_peak = 0.0, end = 1e300;
  for (size_t k = 0; k < curves.size(); ++k) {
    peak_strain.push_back(curves[k]->strain[peak_row(*curves[k])]);
    mean_peak += weights[k] * peak_strain[k];
    if (peak_strain[k] > 0.0) end = std::min(end, curves[k]->strain.back() / peak_strain[k]);
  }
  LabCurve out;
  for (double e : curves.front()->strain) {
    const double u = peak_strain[0] > 0.0 ? e / peak_strain[0] : 0.0;
    if (u > end) break;
    out.strain.push_back(u * mean_peak);
    for (size_t k = 0; k < curves.size(); ++k)
      append_at(*curves[k], u * peak_strain[k], out, weights[k], k == 0);
  }
  return out;
}

}  // namespace

double value_at(const std::vector<double>& x, const std::vector<double>& y, double at) {
  if (x.empty() || !(at >= x.front()) || !(at <= x.back())) return kNaN;
  const size_t hi = static_cast<size_t>(std::lower_bound(x.begin(), x.end(), at) - x.begin());
  if (hi == 0 || x[hi] == at) return y[hi];
  const size_t lo = hi - 1;
  const double t = (at - x[lo]) / (x[hi] - x[lo]);
  return y[lo] + t * (y[hi] - y[lo]);
}

LabCurve similar_curve(const LabCurve& c, double a, double s) {
  LabCurve out = c;
  const double strain = s / a;
  for (double& e : out.strain) e *= strain;
  for (double& x : out.stress) x *= s;
  for (double& l : out.lateral) l *= strain;
  return out;
}

LabCurve seed_mean(const std::vector<LabCurve>& seeds) {
  if (seeds.size() == 1) return seeds.front();
  std::vector<const LabCurve*> curves;
  for (const auto& c : seeds) curves.push_back(&c);
  return weighted_mean(curves, std::vector<double>(seeds.size(), 1.0 / static_cast<double>(seeds.size())));
}

double seed_stress_spread(const std::vector<LabCurve>& seeds) {
  if (seeds.size() < 2) return 0.0;
  const LabCurve mean = seed_mean(seeds);
  double sum = 0.0;
  for (const auto& c : seeds) {
    const double e = curve_rmse(mean, c);
    sum += e * e;
  }
  const double K = static_cast<double>(seeds.size());
  return std::sqrt(sum / K * K / (K - 1.0));
}

LabCurve between(const LabCurve& a, const LabCurve& b, double w) {
  if (w <= 0.0) return a;
  if (w >= 1.0) return b;
  return weighted_mean({&a, &b}, {1.0 - w, w});
}

double curve_rmse(const LabCurve& model, const LabCurve& measured, size_t* rows) {
  double sum = 0.0;
  size_t n = 0;
  for (size_t k = 0; k < measured.strain.size(); ++k) {
    const double m = value_at(model.strain, model.stress, measured.strain[k]);
    if (std::isnan(m)) {
      if (measured.strain[k] > model.strain.back()) break;
      continue;  // before the model's first row
    }
    const double d = m - measured.stress[k];
    sum += d * d;
    ++n;
  }
  if (rows) *rows = n;
  return n ? std::sqrt(sum / static_cast<double>(n)) : 0.0;
}

}  // namespace gf
