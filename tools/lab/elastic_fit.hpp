// elastic_fit.hpp: Young's modulus and Poisson's ratio from a stress-strain history, by least
// squares over the pre-peak rows whose stress lies between lo and hi times the peak
// (default 20 % to 50 %): E = d(sigma)/d(eps_a), nu = d(eps_l)/d(eps_a) (eps_l expansion-positive, eps_a
// compression-positive). The same slopes against the gauge strain of the middle third
// (compression_protocol.hpp) give the gauge modulus and ratio, which leave out the compliance of the ends and
// the platen contacts. A fit that cannot be made (fewer than 3 rows in the window, strains that do not vary,
// a modulus that is not > 0) is no fit: its values are NaN, never 0, and `failure` says why (summary.json
// writes them as null beside the reason and the point count).
#pragma once
#include <string>
#include <vector>

#include "tools/lab/compression_protocol.hpp"

namespace gf {

struct ElasticFit {
  double young = 0.0;  // Pa
  double poisson = 0.0;
  double r2 = 0.0;                // coefficient of determination of the stress fit
  double strain_intercept = 0.0;  // axial strain where the fitted stress line is zero (the toe)
  double strain_spread = 0.0;     // sqrt(sum (eps - mean eps)^2) over the window: E's standard
                                  // error is the stress noise over it
  double young_gauge = 0.0, poisson_gauge = 0.0;  // against the gauge strain
  size_t points = 0;
  std::string failure;  // why there is no fit ("" if there is one)
  bool valid() const { return failure.empty(); }
};

ElasticFit fit_elastic(const std::vector<HistoryRow>& history, double lo = 0.2, double hi = 0.5);

}  // namespace gf
