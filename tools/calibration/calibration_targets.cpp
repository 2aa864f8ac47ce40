// calibration_targets.cpp: targets from a TOML/JSON targets file or a measured data set.
#include "tools/calibration/calibration_targets.hpp"

#include <toml++/toml.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "scenes/input_file.hpp"
#include "tools/calibration/curve_target.hpp"
#include "tools/calibration/measured_data.hpp"

namespace gf {
namespace {

const std::set<std::string> kKeys = {"modulus_mpa", "poisson", "peak_mpa"};

void check_plausible(CalibrationTargets& out, const std::string& at, const std::string& key, double mpa) {
  std::string w = pa_for_mpa_warning(at, key, mpa);
  if (!w.empty()) out.warnings.push_back(std::move(w));
}

// A target value in SI units: finite in the file and after the conversion (1e305 MPa is not).
double target_value(const std::filesystem::path& file, int line, const std::string& key, double x) {
  const double si = key == "poisson" ? x : x * 1e6;
  if (!std::isfinite(si))
    fail_data(file, line, "key '" + key + "': expected a finite number (also in SI units)");
  return si;
}

// Sets the target a targets key names (modulus_mpa, peak_mpa, poisson) to x (SI units).
void set_target(CalibrationTargets& t, const std::string& key, double x) {
  if (key == "modulus_mpa")
    t.young = x;
  else if (key == "peak_mpa")
    t.peak = x;
  else
    t.poisson = x;
}

// A test's E, nu and peak: its [test.summary] if given (finite in SI units, a warning in `out`
// where a value looks like Pa under a key in MPa), else read off its curve (curve_features.hpp:
// the runs' own 20-50 % least squares, nu from lateral_strain).
MacroProperties test_targets(const MeasuredDataset& d, const MeasuredTest& t, bool& has_poisson,
                             CalibrationTargets& out) {
  if (t.summary) {
    for (std::string& w : unit_warnings(d, t)) out.warnings.push_back(std::move(w));
    has_poisson = t.summary->poisson.has_value();
    return {target_value(d.toml_file, t.line, "modulus_mpa", t.summary->modulus_mpa),
            t.summary->poisson.value_or(0.0),
            target_value(d.toml_file, t.line, "peak_mpa", t.summary->peak_mpa),
            {}};
  }
  const CurveFeatures f = curve_features(lab_curve_of(*t.curve));
  if (!f.valid)
    fail_data(t.curve->file, 0,
              "test '" + t.id +
                  "': fewer than 3 rows between 20 % and 50 % of the peak "
                  "before it: no modulus (dataset " +
                  d.toml_file.string() + ")");
  has_poisson = f.poisson.has_value();
  return {f.modulus, f.poisson.value_or(0.0), f.peak, {}};
}

CalibrationTargets from_dataset(const std::filesystem::path& path) {
  const MeasuredDataset d = read_measured_dataset(path);
  require_a_test_to_fit(d);
  bool any_calibrate = false;
  for (const auto& t : d.tests) any_calibrate = any_calibrate || t.role == "calibrate";
  CalibrationTargets out;
  std::string ids;
  int n = 0, n_poisson = 0;
  double poisson = 0.0;
  double speed_lo = 1e300, speed_hi = 0.0, temperature_lo = 1e300, temperature_hi = -1e300;
  for (const auto& t : d.tests) {
    // a "validate" test is never fitted; beside "calibrate" tests, those without a role are not either
    if (t.role == "validate" || (any_calibrate && t.role != "calibrate")) continue;
    speed_lo = std::min(speed_lo, t.platen_speed_m_s);
    speed_hi = std::max(speed_hi, t.platen_speed_m_s);
    temperature_lo = std::min(temperature_lo, t.temperature_c);
    temperature_hi = std::max(temperature_hi, t.temperature_c);
    bool has_poisson = false;
    const MacroProperties m = test_targets(d, t, has_poisson, out);
    ++n;
    out.young += m.young;
    out.peak += m.peak;
    if (has_poisson) {
      ++n_poisson;
      poisson += m.poisson;
    }
    ids += (ids.empty() ? "" : ", ") + t.id + (t.summary ? "" : " (curve)");
    out.specimens.emplace_back(t.id, t.specimen);
    if (!t.curve) {
      out.no_whole_curve = "test '" + t.id + "' has no curve (a summary only)";
      continue;
    }
    out.curves.push_back(curve_target(t.id, lab_curve_of(*t.curve)));
    out.curves.back().has_summary = t.summary.has_value();
  }
  if (!out.no_whole_curve.empty()) out.curves.clear();
  out.fit = CalibrationFit::Automatic;
  if (speed_hi > speed_lo || temperature_hi > temperature_lo) {
    std::ostringstream w;
    w << d.toml_file.string() << ": the " << n << " tests fitted differ in";
    if (speed_hi > speed_lo) w << " platen speed (" << speed_lo << " to " << speed_hi << " m/s)";
    if (temperature_hi > temperature_lo)
      w << (speed_hi > speed_lo ? " and" : "") << " temperature (" << temperature_lo << " to "
        << temperature_hi << " C)";
    w << ": calibrate fits the mean of their E, nu and peak with the scene's specimen and loading; "
         "grainfrac diagnose simulates each test at its own conditions";
    out.warnings.push_back(w.str());
  }
  out.young /= n;  // n >= 1 (require_a_test_to_fit); each test has a summary or a curve (the reader)
  out.peak /= n;
  if (n_poisson == n) out.poisson = poisson / n;  // nu is a target only if every test gives it
  out.source = "data set '" + d.name + "' (" + d.toml_file.string() + "), mean of test(s) " + ids;
  return out;
}

CalibrationTargets from_toml(const std::filesystem::path& file, const toml::table& root) {
  for (auto&& [k, v] : root)
    if (k.str() != "targets")
      fail_data(file, static_cast<int>(v.source().begin.line),
                "unknown key '" + std::string(k.str()) + "' (a targets file has only a [targets] table)");
  const toml::table* t = root["targets"].as_table();
  if (!t) fail_data(file, 0, "missing [targets] table (modulus_mpa, poisson, peak_mpa)");
  CalibrationTargets out;
  for (auto&& [k, v] : *t) {
    const int line = static_cast<int>(v.source().begin.line);
    const std::string key(k.str());
    if (!kKeys.count(key))
      fail_data(file, line, "[targets]: unknown key '" + key + "' (allowed: modulus_mpa, poisson, peak_mpa)");
    if (!v.is_number()) fail_data(file, line, "[targets]: key '" + key + "': expected a number");
    const double raw = v.value<double>().value();
    const double x = target_value(file, line, key, raw);
    set_target(out, key, x);
    if (key != "poisson") check_plausible(out, data_location(file, line) + ": [targets]", key, raw);
  }
  for (const char* req : {"modulus_mpa", "peak_mpa"})
    if (!t->contains(req))
      fail_data(file, static_cast<int>(t->source().begin.line),
                std::string("[targets]: missing required key '") + req + "'");
  out.source = file.string();
  return out;
}

// The parser's own messages are not repeated: they quote what they last read, up to a whole
// string of the file (which may be anything: a secret, a binary); its line is told instead.
CalibrationTargets from_json(const std::filesystem::path& file) {
  const std::string text = read_data_file(file, kMaxTextInputBytes, "a JSON targets file");
  const char* const expected = "expected a JSON object {\"modulus_mpa\": ..., \"peak_mpa\": ...}";
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    const size_t at = std::min<size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
    const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n');
    fail_data(file, static_cast<int>(line), std::string("JSON syntax error (") + expected + ")");
  } catch (const nlohmann::json::exception&) {  // a number beyond the double range (1e999)
    fail_data(file, 0, "JSON: a number beyond the double range (expected finite numbers)");
  }
  if (!j.is_object()) fail_data(file, 0, expected);
  CalibrationTargets out;
  for (const auto& [key, v] : j.items()) {
    if (!kKeys.count(key))
      fail_data(file, 0, "unknown key '" + key + "' (allowed: modulus_mpa, poisson, peak_mpa)");
    if (!v.is_number())
      fail_data(file, 0, "key '" + key + "': expected a number, got a JSON " + std::string(v.type_name()));
    const double raw = v.get<double>();
    const double x = target_value(file, 0, key, raw);
    set_target(out, key, x);
    if (key != "poisson") check_plausible(out, file.string(), key, raw);
  }
  for (const char* req : {"modulus_mpa", "peak_mpa"})
    if (!j.contains(req)) fail_data(file, 0, std::string("missing required key '") + req + "'");
  out.source = file.string();
  return out;
}

// "hex_prism, 11.4 x 5.7 mm, 7 holes": height x side or diameter
std::string specimen_text(const MeasuredSpecimen& s) {
  std::ostringstream o;
  o << s.shape << ", " << s.height_mm << " x " << (s.shape == "cylinder" ? s.diameter_mm : s.side_mm)
    << " mm";
  if (s.holes > 0) o << ", " << s.holes << " holes";
  return o.str();
}

}  // namespace

std::string specimen_mismatch_warning(const CalibrationTargets& t, const GrainSpec& g) {
  const bool prism = g.shape == "hex_prism", cylinder = g.shape == "cylinder";
  MeasuredSpecimen scene;  // the scene's grain in the data set's terms
  scene.shape = g.shape;
  scene.height_mm = 1e3 * g.height;
  scene.side_mm = prism ? 1e3 * g.side : 0.0;
  scene.diameter_mm = cylinder ? 2e3 * g.radius : 0.0;
  scene.holes = prism && g.perforated ? 7 : 0;
  const auto close = [](double a, double b) { return std::abs(a - b) <= 0.01 * std::abs(b); };
  std::vector<const std::pair<std::string, MeasuredSpecimen>*> differ;
  for (const auto& test : t.specimens) {
    const MeasuredSpecimen& s = test.second;
    if (!((prism || cylinder) && s.shape == g.shape && close(scene.height_mm, s.height_mm) &&
          close(scene.side_mm, s.side_mm) && close(scene.diameter_mm, s.diameter_mm) &&
          s.holes == scene.holes))
      differ.push_back(&test);
  }
  if (differ.empty()) return {};
  std::string w = "test '" + differ.front()->first + "' (" + specimen_text(differ.front()->second) + ")";
  if (differ.size() > 1) w += " and " + std::to_string(differ.size() - 1) + " other fitted test(s)";
  w += std::string(differ.size() > 1 ? " differ" : " differs") + " from the scene's grain (" +
       (prism || cylinder ? specimen_text(scene) : g.shape) +
       "): calibrate simulates the scene's grain for every test, and E and the peak depend on the "
       "specimen; give a scene of the tests' specimen, or use grainfrac diagnose, which simulates each "
       "test's own";
  return w;
}

CalibrationTargets read_calibration_targets(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return from_dataset(path);
  if (!std::filesystem::exists(path, ec)) fail_data(path, 0, "targets file not found");
  if (path.extension() == ".json") return from_json(path);
  if (path.extension() != ".toml")
    fail_data(path, 0, "expected a .toml or .json targets file or a data-set folder");
  toml::table root;
  try {
    root = toml::parse(read_data_file(path, kMaxTextInputBytes, "a TOML targets file"), path.string());
  } catch (const toml::parse_error& e) {
    fail_data(path, static_cast<int>(e.source().begin.line),
              std::string("TOML syntax: ") + std::string(e.description()));
  }
  if (root.contains("dataset")) return from_dataset(path);
  return from_toml(path, root);
}

}  // namespace gf
