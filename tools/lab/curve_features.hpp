// curve_features.hpp: what a laboratory reads off one uniaxial compression curve, by one
// implementation for measured and simulated curves alike, so that data and model are compared
// like with like (`grainfrac diagnose`, and `grainfrac calibrate` on a data set of curves).
//
// Features (stress compression positive, lateral strain expansion positive):
//  * modulus E and Poisson's ratio nu: the runs' own least squares between 20 % and 50 % of the
//    peak, pre-peak (elastic_fit.hpp); nu only when lateral strain is given;
//  * peak and strain at peak (the first largest stress);
//  * toe: the strain-axis intercept eps_0 of that 20-50 % line over the strain at peak (a soft
//    start of loading shifts the line to the right);
//  * pre-peak curvature: 1 - peak / (E (eps_peak - eps_0)), 0 for a linear curve up to a sharp
//    peak, larger for a rounder one;
//  * post-peak slope: from the peak to the first row at or below 80 % of it after the peak,
//    over E (negative; absent when the curve does not fall that far);
//  * crack onset: the stress ratio at the first sustained crack growth (the fracture-phase rule
//    of fracture_phases.hpp) when a cumulative crack count is given; the count's scale is
//    arbitrary, so it is rescaled to 1e6 at its largest value before the rule is applied (the
//    same for measured and simulated counts);
//  * lateral strain at the peak, when given.
// Measurement noise: the RMS residual of the stress about a local quadratic fit in strain over 7
// neighbouring rows, corrected for the fit's own degrees of freedom (sum r^2 / sum (1 - h_ii),
// h the hat matrix diagonal), over the pre-peak rows (post-peak stress drops are signal).
#pragma once
#include <optional>
#include <vector>

#include "tools/lab/compression_protocol.hpp"

namespace gf {

struct LabCurve {
  std::vector<double> strain;   // axial, compression positive
  std::vector<double> stress;   // Pa, compression positive
  std::vector<double> lateral;  // radial expansion positive (empty: not measured)
  std::vector<double> cracks;   // cumulative count, any scale (empty: not measured)
};

struct CurveFeatures {
  bool valid = false;                  // the elastic window holds >= 3 rows
  double modulus = 0.0;                // Pa
  double elastic_strain_spread = 0.0;  // of the 20-50 % window (elastic_fit.hpp strain_spread)
  std::optional<double> poisson;
  double peak = 0.0;  // Pa
  double strain_at_peak = 0.0;
  size_t peak_row = 0;
  double toe = 0.0;  // eps_0 / eps_peak
  double curvature = 0.0;
  std::optional<double> post_peak_slope;  // (d sigma / d eps) / E from the peak to 80 % post-peak
  std::optional<double> crack_onset;      // sigma / peak at crack initiation
  std::optional<double> lateral_at_peak;
};

// The simulated history as a lab curve (cracks = tensile + shear breaks).
LabCurve lab_curve_of(const std::vector<HistoryRow>& history);

CurveFeatures curve_features(const LabCurve& curve);

// Local quadratic smoothing (7 rows by index) of the stress: the fitted values at every row and
// the noise estimate of the header (Pa; 0 for a curve of fewer than 8 rows).
struct CurveSmoothing {
  std::vector<double> smoothed;
  double noise = 0.0;
  bool estimated = false;  // the curve has the rows for a noise estimate
};
CurveSmoothing smooth_curve(const LabCurve& curve);

}  // namespace gf
