// curve_target.hpp: the whole measured curve as a calibration target, and the choice between
// it and the E and peak read off the curves.
//
// Whole-curve match: by similarity (tools/lab/curve_similarity.hpp) the simulated curve with
// every modulus x a and every strength x s is s sigma_sim(a eps / s). The match finds the (a, s)
// and, per measured curve t, a strain offset eps0_t (the toe compensation of ISO 604 and ASTM
// D695: a seating start moves the zero of the strain, not the material's slope) that minimise
//     sum_t mean_i (s sigma_sim(a (eps_ti - eps0_t) / s) - sigma_ti)^2
// over the rows of the top of each measured curve: the rows before the peak from 20 % of the
// peak on (the elastic fit's lower bound, below which seating governs), the peak, and the rows
// after it down to 80 % of it. Each test weighs the same however many rows it has. Where the
// scaled simulated curve ends before a measured row it carries its last stress there.
// |ln a|, |ln s| <= ln 10 about the ratios of the features; |eps0_t| <= 0.25 x the strain from the
// curve's first row to its peak (a curve that does not rise to its peak has no match).
// The calibration then takes r = (-ln a, nu - nu_t, -ln s) as its residuals: the moduli and
// strengths that make the simulated curve the best match need no more scaling.
//
// Which target is better (CalibrationFit::Automatic): a target read off a curve is known only as
// well as the curve's noise lets it be read. The peak is the largest of the noisy rows at the top
// and so biased upwards: by sigma_n sqrt(2 ln k) for k rows within 2 sigma_n of the top of the
// smoothed curve, at least sigma_n, over P. That is the large-k form of the expected largest of
// k standard normals and above it at small k (2.8 against 2.2 at k = 47): a conservative bias.
// The modulus is uncertain by the standard error of the 20-50 % least-squares slope,
// sigma_n / sqrt(sum (eps_i - mean eps)^2) / E (sigma_n: curve_features.hpp); the shift of that
// window with a peak read high, which biases E too, is not counted. When either, for any fitted
// curve, exceeds the calibration's tolerance on it, matching that number to the tolerance
// matches noise, and the whole curve (hundreds of rows, no maximum taken) is the better target;
// otherwise E and peak are known to within the tolerances and are matched as they are (the
// lab's own numbers, the PFC practice). A test with a summary, a test without a curve, a curve
// too short for the noise estimate and a targets file keep E and peak.
#pragma once
#include <cmath>
#include <string>
#include <vector>

#include "tools/calibration/calibration.hpp"

namespace gf {

struct CurveMatch {
  bool valid = false;                  // a simulated curve and rows to compare
  double modulus_factor = 1.0;         // a
  double strength_factor = 1.0;        // s
  std::vector<double> strain_offsets;  // eps0_t per measured curve
  double rmse = 0.0;                   // Pa: sqrt(mean over tests of each test's mean squared error)
};

CurveMatch match_curve(const LabCurve& simulated, const std::vector<MeasuredCurveTarget>& measured);

// A measured curve as a target: its noise-limited uncertainties of E and peak (header).
MeasuredCurveTarget curve_target(std::string id, LabCurve curve);

// The misfit of a simulated result to the targets: residuals (ln E/E_t, nu - nu_t, ln P/P_t),
// or with the whole curve (-ln a, nu - nu_t, -ln s) and its match. nu - nu_t is 0 without a nu
// target. Not valid when E or the peak is missing (or, for the whole curve, the curve).
struct TargetMisfit {
  bool valid = false;
  double young = 0.0, poisson = 0.0, peak = 0.0;
  CurveMatch curve;                                         // the whole-curve match (fit == WholeCurve)
  double young_error() const { return std::expm1(young); }  // E/E_t - 1 (whole curve: 1/a - 1)
  double peak_error() const { return std::expm1(peak); }    // P/P_t - 1 (whole curve: 1/s - 1)
};
TargetMisfit target_misfit(const MacroProperties& simulated, const CalibrationTargets& t);

// Decides targets.fit when it is Automatic (header) and writes the reason; a WholeCurve request
// without a readable curve for every fitted test throws std::invalid_argument naming the test.
// calibrate() and run_staged_calibration() call it for targets still Automatic.
void choose_fit(CalibrationTargets& targets, double young_tolerance, double peak_tolerance);

}  // namespace gf
