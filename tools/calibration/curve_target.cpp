// curve_target.cpp: the whole-curve match, the misfit of a run to its targets, the choice of fit.
#include "tools/calibration/curve_target.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "tools/lab/curve_similarity.hpp"
#include "tools/lab/least_squares.hpp"

namespace gf {
namespace {

struct Rows {
  std::vector<double> strain, stress;
  double span = 0.0;  // strain from the first row to the peak: the scale of the toe offset
};

// The top of a measured curve (header): pre-peak rows from 20 % of the peak, the peak, and the
// rows after it down to 80 % of it.
Rows top_rows(const LabCurve& c) {
  Rows out;
  if (c.stress.empty()) return out;
  const size_t peak =
      static_cast<size_t>(std::max_element(c.stress.begin(), c.stress.end()) - c.stress.begin());
  out.span = c.strain[peak] - c.strain.front();
  for (size_t k = 0; k < c.stress.size(); ++k) {
    if (k > peak && c.stress[k] < 0.8 * c.stress[peak]) break;
    if (k < peak && c.stress[k] < 0.2 * c.stress[peak]) continue;
    out.strain.push_back(c.strain[k]);
    out.stress.push_back(c.stress[k]);
  }
  return out;
}

// The scaled simulated curve at a measured strain: 0 before its start, its last stress after its end.
double scaled_stress(const LabCurve& sim, double a, double s, double strain) {
  const double at = a * strain / s;
  if (at <= sim.strain.front()) return at < sim.strain.front() ? 0.0 : s * sim.stress.front();
  if (at >= sim.strain.back()) return s * sim.stress.back();
  return s * value_at(sim.strain, sim.stress, at);
}

}  // namespace

MeasuredCurveTarget curve_target(std::string id, LabCurve curve) {
  MeasuredCurveTarget t;
  t.id = std::move(id);
  t.features = curve_features(curve);
  const CurveFeatures& f = t.features;
  const CurveSmoothing smooth = smooth_curve(curve);
  t.noise = smooth.noise;
  t.noise_known = smooth.estimated;
  t.curve = std::move(curve);
  if (t.readable() && t.noise_known) {
    // the largest of the rows within 2 noise of the smoothed top (header)
    const double top = *std::max_element(smooth.smoothed.begin(), smooth.smoothed.end());
    const auto rows_at_top = static_cast<double>(std::count_if(
        smooth.smoothed.begin(), smooth.smoothed.end(), [&](double x) { return x >= top - 2.0 * t.noise; }));
    t.peak_uncertainty =
        t.noise * std::max(1.0, std::sqrt(2.0 * std::log(std::max(rows_at_top, 1.0)))) / f.peak;
    t.modulus_uncertainty = f.elastic_strain_spread > 0.0 ? t.noise / f.elastic_strain_spread / f.modulus
                                                          : std::numeric_limits<double>::infinity();
  }
  return t;
}

CurveMatch match_curve(const LabCurve& sim, const std::vector<MeasuredCurveTarget>& measured) {
  CurveMatch out;
  std::vector<Rows> rows;
  for (const auto& m : measured) rows.push_back(top_rows(m.curve));
  const CurveFeatures fs = curve_features(sim);
  if (sim.strain.size() < 2 || !fs.valid || !(fs.peak > 0.0) || !(fs.modulus > 0.0) || measured.empty())
    return out;
  // start: the ratios of the features, the offsets 0
  std::vector<double> a0, s0;
  for (size_t t = 0; t < measured.size(); ++t) {
    if (!measured[t].readable() || rows[t].span <= 0.0) return out;
    a0.push_back(measured[t].features.modulus / fs.modulus);
    s0.push_back(measured[t].features.peak / fs.peak);
  }
  const auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  const size_t T = rows.size();
  FitProblem f;
  f.start = {std::log(median(a0)), std::log(median(s0))};
  f.lower = {f.start[0] - std::log(10.0), f.start[1] - std::log(10.0)};
  f.upper = {f.start[0] + std::log(10.0), f.start[1] + std::log(10.0)};
  f.step = {1e-6, 1e-6};
  for (const Rows& r : rows) {
    f.start.push_back(0.0);
    f.lower.push_back(-0.25 * r.span);
    f.upper.push_back(0.25 * r.span);
    f.step.push_back(1e-6 * r.span);
  }
  f.residuals = [&](const std::vector<double>& x, std::vector<double>& res) {
    res.clear();
    const double a = std::exp(x[0]), s = std::exp(x[1]);
    for (size_t t = 0; t < T; ++t) {
      const double w = 1.0 / std::sqrt(static_cast<double>(std::max<size_t>(rows[t].strain.size(), 1)) *
                                       static_cast<double>(T));
      for (size_t i = 0; i < rows[t].strain.size(); ++i)
        res.push_back(w * (scaled_stress(sim, a, s, rows[t].strain[i] - x[2 + t]) - rows[t].stress[i]));
    }
  };
  const FitResult r = least_squares(f);
  out.modulus_factor = std::exp(r.x[0]);
  out.strength_factor = std::exp(r.x[1]);
  out.valid = std::isfinite(out.modulus_factor) && std::isfinite(out.strength_factor) &&
              out.modulus_factor > 0.0 && out.strength_factor > 0.0 && std::isfinite(r.cost);
  out.strain_offsets.assign(r.x.begin() + 2, r.x.end());
  out.rmse = std::sqrt(r.cost);
  return out;
}

TargetMisfit target_misfit(const MacroProperties& m, const CalibrationTargets& t) {
  TargetMisfit out;
  if (!(std::isfinite(m.young) && std::isfinite(m.poisson) && std::isfinite(m.peak) && m.young > 0.0 &&
        m.peak > 0.0))
    return out;
  out.poisson = t.poisson ? m.poisson - *t.poisson : 0.0;
  if (t.fit != CalibrationFit::WholeCurve) {  // Features (Automatic is resolved before a search)
    out.valid = std::isfinite(out.poisson);
    out.young = std::log(m.young / t.young);
    out.peak = std::log(m.peak / t.peak);
    return out;
  }
  out.curve = match_curve(m.curve, t.curves);
  out.valid = out.curve.valid;
  out.young = -std::log(out.curve.modulus_factor);
  out.peak = -std::log(out.curve.strength_factor);
  return out;
}

void choose_fit(CalibrationTargets& t, double young_tolerance, double peak_tolerance) {
  if (t.fit == CalibrationFit::WholeCurve) {
    if (t.curves.empty())
      throw std::invalid_argument("--fit whole_curve: " + (t.no_whole_curve.empty()
                                                               ? std::string("the targets have no curves")
                                                               : t.no_whole_curve));
    for (const auto& c : t.curves)
      if (!c.readable())
        throw std::invalid_argument("--fit whole_curve: test '" + c.id +
                                    "': its curve has no modulus and peak to match (fewer than 3 rows "
                                    "between 20 % and 50 % of the peak before it, or no rise to the peak)");
    t.fit_reason = "asked for (--fit whole_curve)";
    return;
  }
  if (t.fit == CalibrationFit::Features) {
    t.fit_reason = "asked for (--fit features)";
    return;
  }
  t.fit = CalibrationFit::Features;  // unless the noise says otherwise, below
  if (t.curves.empty()) {
    t.fit_reason = t.no_whole_curve.empty() ? "the targets are numbers" : t.no_whole_curve;
    return;
  }
  for (const auto& c : t.curves) {
    if (c.has_summary) {
      t.fit_reason = "test '" + c.id + "' gives its own E and peak ([test.summary])";
      return;
    }
    if (!c.noise_known) {
      t.fit_reason = "test '" + c.id + "': too few rows (" + std::to_string(c.curve.strain.size()) +
                     ") to estimate its noise: E and peak as read off the curves";
      return;
    }
  }
  const MeasuredCurveTarget* worst = &t.curves.front();
  double worst_ratio = -1.0;
  for (const auto& c : t.curves) {
    const double ratio =
        std::max(c.peak_uncertainty / peak_tolerance, c.modulus_uncertainty / young_tolerance);
    if (ratio > worst_ratio) {
      worst_ratio = ratio;
      worst = &c;
    }
  }
  char figures[300];
  std::snprintf(
      figures, sizeof figures,
      ": noise %.3g MPa per row, so the peak read off it is uncertain by %.2f %% and its modulus by "
      "%.2f %% (tolerances %.2f %% and %.2f %%)",
      worst->noise * 1e-6, 100.0 * worst->peak_uncertainty, 100.0 * worst->modulus_uncertainty,
      100.0 * peak_tolerance, 100.0 * young_tolerance);
  t.fit_reason = "test '" + worst->id + "'" + figures;
  if (worst_ratio > 1.0) {
    t.fit = CalibrationFit::WholeCurve;
    t.fit_reason += ": the whole curve is the better target";
  } else {
    t.fit = CalibrationFit::Features;
    t.fit_reason += ": E and peak are known within the tolerances";
  }
}

}  // namespace gf
