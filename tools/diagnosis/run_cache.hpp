// run_cache.hpp: a diagnosis's finished simulations on disk, so that an interrupted diagnosis
// resumes without redoing them: its curves in the result cache of tools/io/result_cache.hpp (one
// JSON file per run in OUT_DIR/cache, named by the hash of the run's key text: the resolved
// packing and run scenes and the program version, simulations.hpp). This file says what a
// diagnosis run's result is (SimulatedCurve) and how it is written in a cache entry.
#pragma once
#include <filesystem>
#include <optional>
#include <string>

#include "tools/io/result_cache.hpp"
#include "tools/lab/curve_features.hpp"

namespace gf::diagnosis {

struct SimulatedCurve {
  LabCurve curve;  // stress in Pa; cracks = bond breaks
  size_t balls = 0, bonds = 0;
  double wall_s = 0.0;  // compression wall time
  std::string stop_reason;
};

class RunCache {
 public:
  explicit RunCache(std::filesystem::path folder) : results_(std::move(folder)) {}
  std::optional<SimulatedCurve> load(const std::string& key_text) const;
  void store(const std::string& key_text, const SimulatedCurve& run) const;

  // A run as the text of its cache file, and back: nothing if the text is not of this key or
  // unreadable. Every double survives the round trip bit for bit (shortest round-trip decimal).
  static std::string text(const std::string& key_text, const SimulatedCurve& run);
  static std::optional<SimulatedCurve> parse(const std::string& key_text, const std::string& text);

 private:
  ResultCache results_;
};

}  // namespace gf::diagnosis
