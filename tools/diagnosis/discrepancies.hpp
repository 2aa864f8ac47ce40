// discrepancies.hpp: what the baseline gets wrong, feature by feature, and how it relates to
// the test conditions.
//
// Per test, every feature of curve_features.hpp that both the data and the baseline have is
// compared: data minus baseline, relative (data / baseline - 1) for peak_stress, modulus,
// strain_at_peak and lateral_strain_at_peak, absolute for the ratios (poisson, toe, curvature,
// post_peak_slope, crack_onset). Expected scatter of a difference without any cause:
//   noise: RMS over the tests of the feature's spread when the measured noise is added again
//          to the smoothed measured curve (16 seeded replicas);
//   seed:  RMS over the tests of the baseline feature's sample sd over the K packing seeds
//          (the scatter of one specimen);
//   threshold = sqrt(noise^2 + seed^2 (1 + 1/K)): a measured specimen is one packing, the
//          baseline the mean of K;
//   floor = sqrt(noise^2 + seed^2 / K): the error of the baseline mean and of the measurement,
//          what remains when the data's own specimen-to-specimen scatter shows in the residuals.
// Trends: for each condition that takes >= 2 distinct values as the identifiability rules
// count them (nominal strain rate, temperature, height/width), the least-squares slope of the
// differences against it (against log10 of the rate), with the standard error from the
// residual scatter or from the floor, whichever is larger (two tests cannot make a trend out
// of nothing). Significant when |slope| > 2 standard errors and the
// change over the data's range, |slope| x range, exceeds the threshold. Condition-free
// features (toe, curvature, crack_onset): the mean difference, significant when |mean| > 2
// standard errors (same rule) and > the threshold.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "tools/diagnosis/conditions.hpp"
#include "tools/lab/curve_features.hpp"

namespace gf::diagnosis {

// Feature name -> value (the names of diagnosis.json; absent features left out).
std::map<std::string, double> feature_values(const CurveFeatures& f);
bool relative_feature(const std::string& name);

struct FeatureComparison {  // one test
  std::map<std::string, double> data, baseline;
  std::map<std::string, double> data_sd, seed_sd;  // noise and seed sd of the header (feature units)
  std::map<std::string, double> difference;        // relative or absolute (header)
};

struct Discrepancy {
  std::string feature;
  std::string varies_with;  // platen_speed_m_s | temperature_c | height_to_width | none
  std::string regressor;    // what the slope is taken against, in words
  double size = 0.0;        // trend: slope x range; mean: the mean difference
  double slope = 0.0, standard_error = 0.0, threshold = 0.0, floor = 0.0;
  bool significant = false;
  std::string text;
  std::vector<double> x, difference;  // per test (the tests that have the feature)
  std::vector<std::string> ids;
};

// Every (feature, condition) analysed, significant or not.
std::vector<Discrepancy> analyse_discrepancies(const std::vector<FeatureComparison>& tests,
                                               const std::vector<TestConditions>& conditions, int seeds);

// The significant one for (feature, varies_with), or nullptr.
const Discrepancy* significant(const std::vector<Discrepancy>& all, const std::string& feature,
                               const std::string& varies_with);

}  // namespace gf::diagnosis
