// calibration_cache.cpp: the key of a calibration run and its E, nu, peak and curve in a cache entry.
#include "tools/calibration/calibration_cache.hpp"

#include <chrono>

#include "scenes/scene_file.hpp"
#include "tools/calibration/calibration_run.hpp"
#include "tools/io/result_cache.hpp"

namespace gf {
namespace {

// Raise when the way a run is made or recorded changes, so that older cache entries are misses.
constexpr int kRunProcedure = 2;  // 2: the run's curve is kept (the whole-curve target)

// A column of doubles as JSON, non-finite ones too (ResultCache::number), and back; a column
// that is not an array throws nlohmann::json::type_error.
nlohmann::json numbers(const std::vector<double>& column) {
  nlohmann::json j = nlohmann::json::array();
  for (const double x : column) j.push_back(ResultCache::number(x));
  return j;
}

std::vector<double> numbers_of(const nlohmann::json& j) {
  if (!j.is_array()) throw nlohmann::json::type_error::create(302, "expected an array of numbers", &j);
  std::vector<double> column;
  for (const nlohmann::json& x : j) column.push_back(ResultCache::number_of(x));
  return column;
}

}  // namespace

std::string calibration_run_key(const SceneDescription& model_scene, const MicroParameters& p,
                                uint64_t seed) {
  SceneDescription specimen = model_scene;
  specimen.packing.seed = seed;
  specimen.output.folder.clear();  // where files go is no part of the run
  const std::string key = "grainfrac " GRAINFRAC_VERSION " calibration run, procedure " +
                          std::to_string(kRunProcedure) + "\n# specimen scene\n" + write_scene(specimen) +
                          "# micro-parameters (SI, exact)\n";
  return key + micro_parameters_json(p).dump() + "\n";
}

MacroModel cached_model(MacroModel model, const SceneDescription& model_scene,
                        const std::filesystem::path& folder, std::shared_ptr<CalibrationRunCounts> counts) {
  auto cache = std::make_shared<const ResultCache>(folder);
  return [model = std::move(model), model_scene, cache, counts](const MicroParameters& p, uint64_t seed) {
    const std::string key = calibration_run_key(model_scene, p, seed);
    MacroProperties m;
    const bool found = cache->load(key, [&](const nlohmann::json& j) {
      m = {ResultCache::number_of(j.at("young_modulus_Pa")),
           ResultCache::number_of(j.at("poisson_ratio")),
           ResultCache::number_of(j.at("peak_stress_Pa")),
           {numbers_of(j.at("axial_strain")), numbers_of(j.at("axial_stress_Pa")), {}, {}}};
      if (m.curve.strain.size() != m.curve.stress.size())
        throw nlohmann::json::other_error::create(501, "curve columns of different lengths", &j);
    });
    if (found) {
      ++counts->from_cache;
      return m;
    }
    const auto t0 = std::chrono::steady_clock::now();
    m = model(p, seed);
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    cache->store(key, {{"young_modulus_Pa", ResultCache::number(m.young)},
                       {"poisson_ratio", ResultCache::number(m.poisson)},
                       {"peak_stress_Pa", ResultCache::number(m.peak)},
                       {"axial_strain", numbers(m.curve.strain)},
                       {"axial_stress_Pa", numbers(m.curve.stress)},
                       {"wall_s", wall_s}});
    ++counts->simulated;
    return m;
  };
}

}  // namespace gf
