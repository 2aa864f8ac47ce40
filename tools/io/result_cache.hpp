// result_cache.hpp: finished simulations on disk, so that an interrupted diagnosis or calibration
// resumes without redoing them. One JSON file per run in the cache folder, named by the 64-bit
// FNV-1a hash of the run's key text (run_identity.hpp text_hash): the key text says everything
// the run's result is a function of (resolved scenes, parameters, seed, program version; each
// user writes its own). The file holds the key text itself, which a lookup compares, so a hash
// collision or a file of another version or scene is a miss, not a wrong result. Files are
// written atomically (atomic_file.hpp), so a run killed while writing leaves no half file; an
// entry that is there but cannot be read (cut short, edited, a field missing) is reported on
// stderr and treated as a miss, so the run is made again and its entry replaced.
// The result itself is a JSON object that each user reads and writes (doubles survive the round
// trip bit for bit: shortest round-trip decimal); number() and number_of() carry the non-finite
// ones too.
#pragma once
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace gf {

class ResultCache {
 public:
  explicit ResultCache(std::filesystem::path folder);

  // Reads the result stored for this key with `read`, which throws nlohmann::json::exception
  // where the result lacks what it needs. False (and `read` not called, or its output to be
  // discarded) if there is no entry, it is of another key, or it cannot be read (warned).
  using Reader = std::function<void(const nlohmann::json& result)>;
  bool load(const std::string& key_text, const Reader& read) const;
  void store(const std::string& key_text, const nlohmann::json& result) const;

  // A result as the text of its cache file, and back (as load, `where` naming the text in the
  // warning; a text of another key is a miss without warning).
  static std::string text(const std::string& key_text, const nlohmann::json& result);
  static bool parse(const std::string& key_text, const std::string& text, const Reader& read,
                    const std::string& where);

  std::filesystem::path file_of(const std::string& key_text) const;
  const std::filesystem::path& folder() const { return folder_; }

  // A double as JSON (a number, or "nan", "inf", "-inf", which JSON numbers cannot hold), and back.
  static nlohmann::json number(double x);
  static double number_of(const nlohmann::json& j);

 private:
  std::filesystem::path folder_;
};

}  // namespace gf
