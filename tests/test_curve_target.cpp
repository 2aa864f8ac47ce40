// test_curve_target.cpp: the whole measured curve as a calibration target (curve_target.hpp):
// the match recovers known similarity factors and toe offsets; on noisy curves the whole-curve
// target finds the strength that the peak read off the curve misses (the largest of noisy rows
// is biased upwards), and the automatic choice takes it there and only there.
#include <catch2/catch.hpp>

#include <cmath>

#include "synthetic_model.hpp"
#include "tools/calibration/curve_target.hpp"
#include "tools/lab/curve_similarity.hpp"

using namespace gf;
using namespace gf::test;

namespace {

// A curve of peak P: a parabola to the peak at eps_p = 2 P / E (initial slope E, 20-50 %
// modulus about 0.8 E), then a linear fall to 20 % of the peak at 1.4 eps_p.
LabCurve parabolic_curve(double E, double P, int rows = 300) {
  LabCurve c;
  const double eps_p = 2.0 * P / E;
  for (int k = 0; k <= rows; ++k) {
    const double u = 1.4 * k / rows;
    c.strain.push_back(u * eps_p);
    c.stress.push_back(P * (u <= 1.0 ? u * (2.0 - u) : 1.0 - 2.0 * (u - 1.0)));
  }
  return c;
}

// The synthetic model of synthetic_model.hpp with a curve: E and peak from the curve as the
// simulator reads them, so moduli scale E and strengths the peak exactly as similarity says.
MacroProperties with_curve(const MicroParameters& p, uint64_t seed) {
  MacroProperties m = synthetic(p, seed);
  m.curve = parabolic_curve(m.young, m.peak);
  const CurveFeatures f = curve_features(m.curve);
  m.young = f.modulus;
  m.peak = f.peak;
  return m;
}

}  // namespace

TEST_CASE("whole-curve match: recovers the moduli and strength factors and each curve's toe offset",
          "[unit][calibration]") {
  const LabCurve sim = parabolic_curve(500e6, 15e6);
  // two measured curves of the same material, moduli x 1.3 and strengths x 0.8, sampled at
  // other strains (201 and 457 rows), one with a seating toe that moves its zero by 0.1 eps_p
  std::vector<MeasuredCurveTarget> measured;
  const double a = 1.3, s = 0.8;
  const double eps_p = 2.0 * s * 15e6 / (a * 500e6);  // the measured strain at peak
  for (const auto& [rows, offset] : {std::pair<int, double>{201, 0.0}, {457, 0.1}}) {
    LabCurve c = similar_curve(parabolic_curve(500e6, 15e6, rows), a, s);
    for (double& e : c.strain) e += offset * eps_p;
    measured.push_back(curve_target("m", c));
  }
  const CurveMatch m = match_curve(sim, measured);
  REQUIRE(m.valid);
  // exact up to the linear interpolation of a parabola between rows (1e-5 of the peak)
  CHECK(m.modulus_factor == Approx(a).epsilon(1e-3));
  CHECK(m.strength_factor == Approx(s).epsilon(1e-3));
  CHECK(m.strain_offsets[0] == Approx(0.0).margin(1e-3 * eps_p));
  CHECK(m.strain_offsets[1] == Approx(0.1 * eps_p).epsilon(1e-2));
  CHECK(m.rmse < 1e-3 * 0.8 * 15e6);
}

TEST_CASE("calibration on noisy curves: the whole curve finds the strength the peak read off them misses",
          "[unit][calibration]") {
  const MacroModel model = with_curve;
  const MicroParameters truth = with(paper_table3(), 600e6, 2.0, 14e6);
  const MacroProperties exact = with_curve(truth, 1);
  CalibrationSettings s;  // tolerances 0.5 %
  // Noise of 2 % of the peak per row, five draws. The peak read off each curve is the largest
  // of ~50 rows within the noise of the top: biased up by about 2 sd (+4 %). The whole curve
  // (about 130 rows at the top) estimates the strength to ~0.2 %, the modulus to ~0.5 %.
  for (uint64_t draw = 1; draw <= 5; ++draw) {
    INFO("noise draw " << draw);
    CalibrationTargets t = noisy_curve_targets(exact, 0.02, draw, s);
    INFO(t.fit_reason);
    REQUIRE(t.fit == CalibrationFit::WholeCurve);
    CHECK(t.fit_reason.find("the whole curve is the better target") != std::string::npos);
    const CalibrationResult whole = calibrate(model, paper_table3(), t, s);
    REQUIRE(whole.status == CalibrationStatus::Converged);
    CHECK(whole.params.tensile_strength == Approx(14e6).epsilon(0.01));
    CHECK(whole.params.contact_modulus == Approx(600e6).epsilon(0.02));
    CHECK(whole.best.curve_rmse == Approx(0.02 * exact.peak).epsilon(0.2));  // the noise, no misfit
    t.fit = CalibrationFit::Features;
    const CalibrationResult features = calibrate(model, paper_table3(), t, s);
    REQUIRE(features.status == CalibrationStatus::Converged);
    CHECK(features.params.tensile_strength / 14e6 - 1.0 > 0.015);  // the bias of a noisy maximum
  }
}

TEST_CASE("calibration on clean curves: E and peak stay the targets, and both fits agree",
          "[unit][calibration]") {
  const MacroModel model = with_curve;
  const MicroParameters truth = with(paper_table3(), 450e6, 1.5, 9e6);
  const MacroProperties exact = with_curve(truth, 1);
  CalibrationSettings s;
  CalibrationTargets t = curve_targets({noisy(exact.curve, 1e-4 * exact.peak, 7)}, exact.poisson);
  choose_fit(t, s.young_tolerance, s.peak_tolerance);
  INFO(t.fit_reason);
  CHECK(t.fit == CalibrationFit::Features);
  CHECK(t.fit_reason.find("known within the tolerances") != std::string::npos);
  const CalibrationResult features = calibrate(model, paper_table3(), t, s);
  t.fit = CalibrationFit::WholeCurve;
  const CalibrationResult whole = calibrate(model, paper_table3(), t, s);
  REQUIRE(features.status == CalibrationStatus::Converged);
  REQUIRE(whole.status == CalibrationStatus::Converged);
  // each within its 0.5 % tolerances of the same truth
  CHECK(whole.params.contact_modulus == Approx(features.params.contact_modulus).epsilon(0.015));
  CHECK(whole.params.tensile_strength == Approx(features.params.tensile_strength).epsilon(0.015));
  CHECK(whole.params.tensile_strength == Approx(9e6).epsilon(0.01));
}

TEST_CASE("the whole-curve fit needs a curve for every fitted test and no summary to choose it alone",
          "[unit][calibration]") {
  const MacroProperties exact = with_curve(paper_table3(), 1);
  CalibrationTargets numbers;
  numbers.young = exact.young;
  numbers.peak = exact.peak;
  numbers.fit = CalibrationFit::WholeCurve;
  numbers.no_whole_curve = "test 'b' has no curve (a summary only)";
  CHECK_THROWS_WITH(choose_fit(numbers, 0.01, 0.01), Catch::Contains("test 'b' has no curve"));
  numbers.fit = CalibrationFit::Automatic;
  choose_fit(numbers, 0.01, 0.01);
  CHECK(numbers.fit == CalibrationFit::Features);
  CalibrationTargets summarised = curve_targets({noisy(exact.curve, 0.05 * exact.peak, 3)}, exact.poisson);
  summarised.curves.front().has_summary = true;
  choose_fit(summarised, 0.01, 0.01);
  CHECK(summarised.fit == CalibrationFit::Features);
  CHECK(summarised.fit_reason.find("[test.summary]") != std::string::npos);
}
