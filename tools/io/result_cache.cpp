// result_cache.cpp: one JSON file per finished run, found by the hash of its key text.
#include "tools/io/result_cache.hpp"

#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>

#include "tools/io/atomic_file.hpp"
#include "tools/io/run_identity.hpp"

namespace gf {

ResultCache::ResultCache(std::filesystem::path folder) : folder_(std::move(folder)) {
  std::error_code ec;
  std::filesystem::create_directories(folder_, ec);
  if (ec) throw output_error(folder_, "cannot create the cache folder", ec.value());
}

std::filesystem::path ResultCache::file_of(const std::string& key_text) const {
  return folder_ / (text_hash(key_text) + ".json");
}

std::string ResultCache::text(const std::string& key_text, const nlohmann::json& result) {
  return nlohmann::json{{"key", key_text}, {"result", result}}.dump() + '\n';
}

bool ResultCache::parse(const std::string& key_text, const std::string& text, const Reader& read,
                        const std::string& where) {
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    if (j.at("key").get<std::string>() != key_text) return false;  // another run: no warning
    read(j.at("result"));
    return true;
  } catch (const nlohmann::json::exception& e) {
    std::string why = e.what();
    why = why.substr(0, why.find("; last read"));  // not the entry's text itself
    std::cerr << "grainfrac: warning: " << where << ": unreadable cache entry (" << why
              << "): the run is made again\n";
    return false;
  }
}

bool ResultCache::load(const std::string& key_text, const Reader& read) const {
  const std::filesystem::path file = file_of(key_text);
  std::ifstream in(file);
  if (!in) return false;
  std::stringstream text;
  text << in.rdbuf();
  return parse(key_text, text.str(), read, file.string());
}

void ResultCache::store(const std::string& key_text, const nlohmann::json& result) const {
  write_file_atomically(file_of(key_text), text(key_text, result));
}

nlohmann::json ResultCache::number(double x) {
  if (std::isfinite(x)) return x;
  return std::isnan(x) ? "nan" : x > 0 ? "inf" : "-inf";
}

double ResultCache::number_of(const nlohmann::json& j) {
  if (j.is_number()) return j.get<double>();
  const std::string s = j.get<std::string>();
  if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
  if (s == "inf") return std::numeric_limits<double>::infinity();
  if (s == "-inf") return -std::numeric_limits<double>::infinity();
  throw nlohmann::json::type_error::create(
      302, "expected a number, \"nan\", \"inf\" or \"-inf\", not \"" + s + "\"", &j);
}

}  // namespace gf
