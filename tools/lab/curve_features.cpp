// curve_features.cpp: the features and the noise estimate of curve_features.hpp.
#include "tools/lab/curve_features.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

#include "tools/lab/elastic_fit.hpp"
#include "tools/lab/fracture_phases.hpp"

namespace gf {
namespace {

constexpr double kCrackScale = 1e6;  // cumulative crack count at its largest value (header)
constexpr size_t kWindow = 7;        // rows of the local quadratic fit

std::vector<HistoryRow> history_of(const LabCurve& c) {
  double most = 0.0;
  for (double n : c.cracks) most = std::max(most, n);
  std::vector<HistoryRow> rows(c.strain.size());
  for (size_t k = 0; k < rows.size(); ++k) {
    rows[k].axial_strain = rows[k].gauge_strain = c.strain[k];
    rows[k].axial_stress = c.stress[k];
    if (!c.lateral.empty()) rows[k].lateral_strain = c.lateral[k];
    if (most > 0.0)
      rows[k].tensile_breaks =
          static_cast<uint64_t>(std::llround(kCrackScale * std::max(0.0, c.cracks[k]) / most));
  }
  return rows;
}

}  // namespace

LabCurve lab_curve_of(const std::vector<HistoryRow>& history) {
  LabCurve c;
  for (const auto& r : history) {
    c.strain.push_back(r.axial_strain);
    c.stress.push_back(r.axial_stress);
    c.lateral.push_back(r.lateral_strain);
    c.cracks.push_back(static_cast<double>(r.tensile_breaks + r.shear_breaks));
  }
  return c;
}

CurveFeatures curve_features(const LabCurve& c) {
  CurveFeatures f;
  if (c.strain.size() < 2) return f;
  const std::vector<HistoryRow> rows = history_of(c);
  for (size_t k = 0; k < rows.size(); ++k)
    if (rows[k].axial_stress > f.peak) {
      f.peak = rows[k].axial_stress;
      f.peak_row = k;
    }
  f.strain_at_peak = c.strain[f.peak_row];
  const ElasticFit fit = fit_elastic(rows);
  f.valid = fit.points >= 3 && fit.young > 0.0 && f.strain_at_peak > 0.0;
  if (!f.valid) return f;
  f.modulus = fit.young;
  f.elastic_strain_spread = fit.strain_spread;
  if (!c.lateral.empty()) {
    f.poisson = fit.poisson;
    f.lateral_at_peak = c.lateral[f.peak_row];
  }
  f.toe = fit.strain_intercept / f.strain_at_peak;
  f.curvature = 1.0 - f.peak / (f.modulus * (f.strain_at_peak - fit.strain_intercept));
  for (size_t k = f.peak_row + 1; k < rows.size(); ++k)
    if (c.stress[k] <= 0.8 * f.peak) {
      if (c.strain[k] > f.strain_at_peak)
        f.post_peak_slope = (c.stress[k] - f.peak) / (c.strain[k] - f.strain_at_peak) / f.modulus;
      break;
    }
  if (!c.cracks.empty()) {
    const FracturePhases phases = detect_fracture_phases(rows);
    if (phases.initiation.found) f.crack_onset = phases.initiation.stress_ratio;
  }
  return f;
}

CurveSmoothing smooth_curve(const LabCurve& c) {
  CurveSmoothing s;
  const size_t n = c.strain.size();
  s.smoothed = c.stress;
  if (n < kWindow + 1) return s;
  s.estimated = true;
  const size_t peak_row =
      static_cast<size_t>(std::max_element(c.stress.begin(), c.stress.end()) - c.stress.begin());
  double residual2 = 0.0, dof = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const size_t lo = std::min(i >= kWindow / 2 ? i - kWindow / 2 : 0, n - kWindow);
    // quadratic in x = strain - strain_i, so the value at row i is the constant term and the
    // hat diagonal h_ii is the (0, 0) entry of (X^T X)^-1
    Eigen::Matrix3d xtx = Eigen::Matrix3d::Zero();
    Eigen::Vector3d xty = Eigen::Vector3d::Zero();
    for (size_t k = lo; k < lo + kWindow; ++k) {
      const double x = c.strain[k] - c.strain[i];
      const Eigen::Vector3d row(1.0, x, x * x);
      xtx += row * row.transpose();
      xty += row * c.stress[k];
    }
    const Eigen::FullPivLU<Eigen::Matrix3d> lu(xtx);
    if (!lu.isInvertible()) continue;  // fewer than 3 distinct strains in the window
    const Eigen::Matrix3d inverse = lu.inverse();
    s.smoothed[i] = (inverse * xty)(0);
    if (i > peak_row) continue;
    const double r = c.stress[i] - s.smoothed[i];
    residual2 += r * r;
    dof += 1.0 - inverse(0, 0);
  }
  s.noise = dof > 0.0 ? std::sqrt(residual2 / dof) : 0.0;
  return s;
}

}  // namespace gf
