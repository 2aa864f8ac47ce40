// run_cache.cpp: a diagnosis run's curve as the result of a cache entry, and back.
#include "tools/diagnosis/run_cache.hpp"

namespace gf::diagnosis {
namespace {

nlohmann::json curve_json(const SimulatedCurve& r) {
  return {{"balls", r.balls},
          {"bonds", r.bonds},
          {"wall_s", r.wall_s},
          {"stop_reason", r.stop_reason},
          {"axial_strain", r.curve.strain},
          {"axial_stress_Pa", r.curve.stress},
          {"lateral_strain", r.curve.lateral},
          {"bond_breaks", r.curve.cracks}};
}

SimulatedCurve curve_of(const nlohmann::json& j) {
  SimulatedCurve r;
  r.curve.strain = j.at("axial_strain").get<std::vector<double>>();
  r.curve.stress = j.at("axial_stress_Pa").get<std::vector<double>>();
  r.curve.lateral = j.at("lateral_strain").get<std::vector<double>>();
  r.curve.cracks = j.at("bond_breaks").get<std::vector<double>>();
  r.balls = j.at("balls").get<size_t>();
  r.bonds = j.at("bonds").get<size_t>();
  r.wall_s = j.at("wall_s").get<double>();
  r.stop_reason = j.at("stop_reason").get<std::string>();
  return r;
}

}  // namespace

std::optional<SimulatedCurve> RunCache::load(const std::string& key_text) const {
  SimulatedCurve r;
  if (!results_.load(key_text, [&](const nlohmann::json& j) { r = curve_of(j); })) return std::nullopt;
  return r;
}

void RunCache::store(const std::string& key_text, const SimulatedCurve& r) const {
  results_.store(key_text, curve_json(r));
}

std::string RunCache::text(const std::string& key_text, const SimulatedCurve& r) {
  return ResultCache::text(key_text, curve_json(r));
}

std::optional<SimulatedCurve> RunCache::parse(const std::string& key_text, const std::string& text) {
  SimulatedCurve r;
  if (!ResultCache::parse(
          key_text, text, [&](const nlohmann::json& j) { r = curve_of(j); }, "a run from its rank"))
    return std::nullopt;
  return r;
}

}  // namespace gf::diagnosis
