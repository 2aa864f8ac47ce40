// elastic_fit.cpp: least-squares slopes over the elastic window of the history.
#include "tools/lab/elastic_fit.hpp"

#include <algorithm>
#include <cmath>

namespace gf {
namespace {

struct Line {
  double slope = 0.0, intercept = 0.0, r2 = 0.0;
  double x_spread = 0.0;  // sqrt(sum (x - mean x)^2)
};                        // y = slope x + intercept

Line least_squares(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
  for (size_t k = 0; k < x.size(); ++k) {
    sx += x[k];
    sy += y[k];
    sxx += x[k] * x[k];
    sxy += x[k] * y[k];
    syy += y[k] * y[k];
  }
  const double vx = sxx - sx * sx / n, vy = syy - sy * sy / n, cxy = sxy - sx * sy / n;
  Line l;
  if (vx <= 0.0) return l;
  l.x_spread = std::sqrt(vx);
  l.slope = cxy / vx;
  l.intercept = (sy - l.slope * sx) / n;
  l.r2 = vy > 0.0 ? cxy * cxy / (vx * vy) : 1.0;
  return l;
}

}  // namespace

ElasticFit fit_elastic(const std::vector<HistoryRow>& history, double lo, double hi) {
  ElasticFit fit;
  double peak = 0.0;
  size_t peak_row = 0;
  for (size_t k = 0; k < history.size(); ++k)
    if (history[k].axial_stress > peak) {
      peak = history[k].axial_stress;
      peak_row = k;
    }
  std::vector<double> ea, s, el, eg;
  for (size_t k = 0; k <= peak_row && k < history.size(); ++k) {
    const double sig = history[k].axial_stress;
    if (sig < lo * peak || sig > hi * peak) continue;
    ea.push_back(history[k].axial_strain);
    s.push_back(sig);
    el.push_back(history[k].lateral_strain);
    eg.push_back(history[k].gauge_strain);
  }
  fit.points = ea.size();
  const Line e = fit.points < 3 ? Line{} : least_squares(ea, s);
  if (fit.points < 3)
    fit.failure = "fewer than 3 history rows in the fit window (" + std::to_string(fit.points) + ")";
  else if (!(e.slope > 0.0))
    fit.failure =
        "the stress does not rise with the strain in the fit window (slope " + std::to_string(e.slope) + ")";
  if (!fit.valid()) {
    fit.young = fit.poisson = fit.r2 = fit.young_gauge = fit.poisson_gauge = std::nan("");
    return fit;
  }
  fit.young = e.slope;
  fit.r2 = e.r2;
  fit.strain_spread = e.x_spread;
  if (e.slope != 0.0) fit.strain_intercept = -e.intercept / e.slope;
  fit.poisson = least_squares(ea, el).slope;  // eps_l expansion positive, eps_a compression positive
  fit.young_gauge = least_squares(eg, s).slope;
  fit.poisson_gauge = least_squares(eg, el).slope;
  return fit;
}

}  // namespace gf
