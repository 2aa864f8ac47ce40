// discrepancies.cpp: per-test differences, trends against the conditions, their texts.
#include "tools/diagnosis/discrepancies.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

#include "tools/diagnosis/statistics.hpp"

namespace gf::diagnosis {
namespace {

// A condition and the regressor its trends are taken against. Whether the tests vary the
// condition is judged on the condition itself, as the identifiability rules judge it
// (dataset_conditions): on its logarithm, tests at one rate whose 2v/H differ by rounding alone
// (log10 of 1 /s is +-1e-16) counted as distinct under the relative rule and gave a "trend" of
// -1.8e14 per decade over a range of 4e-16 decades.
struct Condition {
  const char* key;        // varies_with
  const char* regressor;  // in words
  std::function<double(const TestConditions&)> measure;
  bool logarithmic;   // regressor: log10 of the measure
  const char* rises;  // "rises with ..."
  double value(const TestConditions& c) const { return logarithmic ? std::log10(measure(c)) : measure(c); }
};

const std::vector<Condition>& condition_list() {
  static const std::vector<Condition> list = {
      {"platen_speed_m_s", "log10 of the nominal strain rate 2v/H (1/s)",
       [](const TestConditions& c) { return c.strain_rate; }, true, "the loading rate"},
      {"temperature_c", "temperature (C)", [](const TestConditions& c) { return c.temperature_c; }, false,
       "temperature"},
      {"height_to_width", "height / width", [](const TestConditions& c) { return c.height_to_width; }, false,
       "the height/width ratio"}};
  return list;
}

const char* kConditionFree[] = {"toe", "curvature", "crack_onset"};

std::string amount(const std::string& feature, double d) {
  char b[64];
  if (relative_feature(feature))
    std::snprintf(b, sizeof b, "%.0f %%", 100.0 * std::abs(d));
  else
    std::snprintf(b, sizeof b, "%.3g", std::abs(d));
  return b;
}

std::string condition_value(const Condition& c, double x) {
  char b[64];
  if (std::string(c.key) == "platen_speed_m_s")
    std::snprintf(b, sizeof b, "%.2g /s", std::pow(10.0, x));
  else if (std::string(c.key) == "temperature_c")
    std::snprintf(b, sizeof b, "%.3g C", x);
  else
    std::snprintf(b, sizeof b, "H/W = %.3g", x);
  return b;
}

std::string side(double d) { return d >= 0.0 ? "above" : "below"; }

}  // namespace

bool relative_feature(const std::string& name) {
  return name == "peak_stress" || name == "modulus" || name == "strain_at_peak" ||
         name == "lateral_strain_at_peak";
}

std::map<std::string, double> feature_values(const CurveFeatures& f) {
  std::map<std::string, double> v;
  if (!f.valid) return v;
  v["peak_stress"] = f.peak;
  v["modulus"] = f.modulus;
  v["strain_at_peak"] = f.strain_at_peak;
  v["toe"] = f.toe;
  v["curvature"] = f.curvature;
  if (f.poisson) v["poisson"] = *f.poisson;
  if (f.post_peak_slope) v["post_peak_slope"] = *f.post_peak_slope;
  if (f.crack_onset) v["crack_onset"] = *f.crack_onset;
  if (f.lateral_at_peak) v["lateral_strain_at_peak"] = *f.lateral_at_peak;
  return v;
}

std::vector<Discrepancy> analyse_discrepancies(const std::vector<FeatureComparison>& tests,
                                               const std::vector<TestConditions>& conditions, int seeds) {
  const double K = static_cast<double>(std::max(1, seeds));
  std::vector<std::string> features;
  for (const auto& t : tests)
    for (const auto& [name, d] : t.difference)
      if (std::find(features.begin(), features.end(), name) == features.end()) features.push_back(name);
  std::sort(features.begin(), features.end());
  std::vector<Discrepancy> out;
  for (const auto& feature : features) {
    std::vector<size_t> which;
    std::vector<double> data_sd, seed_sd, diff;
    for (size_t t = 0; t < tests.size(); ++t) {
      const auto it = tests[t].difference.find(feature);
      if (it == tests[t].difference.end()) continue;
      which.push_back(t);
      diff.push_back(it->second);
      const auto sd = [&](const std::map<std::string, double>& m) {
        auto f = m.find(feature);
        return f == m.end() ? 0.0 : f->second;
      };
      data_sd.push_back(sd(tests[t].data_sd));
      seed_sd.push_back(sd(tests[t].seed_sd));
    }
    const double noise = rms(data_sd), seed = rms(seed_sd);
    const double threshold = std::sqrt(noise * noise + seed * seed * (1.0 + 1.0 / K));
    const double floor = std::sqrt(noise * noise + seed * seed / K);
    const double n = static_cast<double>(which.size());
    Discrepancy base;
    base.feature = feature;
    base.threshold = threshold;
    base.floor = floor;
    base.difference = diff;
    for (size_t t : which) base.ids.push_back(conditions[t].id);
    // condition-free: the mean
    if (std::find(std::begin(kConditionFree), std::end(kConditionFree), feature) !=
        std::end(kConditionFree)) {
      Discrepancy d = base;
      d.varies_with = "none";
      d.regressor = "mean over the tests";
      const double mean = mean_of(diff);
      d.size = mean;
      d.standard_error = std::max(sample_sd(diff), floor) / std::sqrt(n);
      d.significant = std::abs(mean) > 2.0 * d.standard_error && std::abs(mean) > threshold;
      char b[320];
      std::snprintf(b, sizeof b,
                    "%s: the measured value is %s %s the baseline's on average over %zu tests (noise and "
                    "seed spread %s: %s)",
                    feature.c_str(), amount(feature, mean).c_str(), side(mean).c_str(), which.size(),
                    amount(feature, threshold).c_str(), d.significant ? "significant" : "not significant");
      d.text = b;
      out.push_back(d);
    }
    for (const Condition& c : condition_list()) {
      std::vector<double> x, measured;
      for (size_t t : which) {
        x.push_back(c.value(conditions[t]));
        measured.push_back(c.measure(conditions[t]));
      }
      if (distinct_values(measured) < 2) continue;
      Discrepancy d = base;
      d.varies_with = c.key;
      d.regressor = c.regressor;
      d.x = x;
      const double mx = mean_of(x), my = mean_of(diff), sxx = squared_deviations(x);
      double sxy = 0.0;
      for (size_t k = 0; k < x.size(); ++k) sxy += (x[k] - mx) * (diff[k] - my);
      d.slope = sxy / sxx;
      double residual2 = 0.0;
      for (size_t k = 0; k < x.size(); ++k) {
        const double r = diff[k] - my - d.slope * (x[k] - mx);
        residual2 += r * r;
      }
      const double scatter = n > 2 ? std::sqrt(residual2 / (n - 2.0)) : 0.0;
      d.standard_error = std::max(scatter, floor) / std::sqrt(sxx);
      const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
      d.size = d.slope * (*hi - *lo);
      d.significant = std::abs(d.slope) > 2.0 * d.standard_error && std::abs(d.size) > threshold;
      const double at_lo = my + d.slope * (*lo - mx), at_hi = my + d.slope * (*hi - mx);
      char b[480];
      std::snprintf(
          b, sizeof b,
          "%s: the measured value is %s %s the baseline at %s and %s %s it at %s: relative to the baseline "
          "it %s with %s (change %s over the data's range against %s of noise and seed spread%s)",
          feature.c_str(), amount(feature, at_hi).c_str(), side(at_hi).c_str(),
          condition_value(c, *hi).c_str(), amount(feature, at_lo).c_str(), side(at_lo).c_str(),
          condition_value(c, *lo).c_str(), d.slope >= 0.0 ? "rises" : "falls", c.rises,
          amount(feature, d.size).c_str(), amount(feature, threshold).c_str(),
          d.significant ? ": significant" : ": not significant");
      d.text = b;
      out.push_back(d);
    }
  }
  return out;
}

const Discrepancy* significant(const std::vector<Discrepancy>& all, const std::string& feature,
                               const std::string& varies_with) {
  for (const auto& d : all)
    if (d.significant && d.feature == feature && d.varies_with == varies_with) return &d;
  return nullptr;
}

}  // namespace gf::diagnosis
