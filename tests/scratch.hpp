// scratch.hpp: a scratch folder per test process under the system temp directory, so that the
// test cases ctest runs in parallel (one process each) never write the same files.
#pragma once
#include <unistd.h>

#include <filesystem>
#include <string>

namespace gf::test {

inline std::filesystem::path scratch_root() {
  return std::filesystem::temp_directory_path() / ("grainfrac_tests_" + std::to_string(::getpid()));
}

// An empty folder `group/name` under the scratch root (emptied if it held files).
inline std::filesystem::path fresh_scratch(const std::string& group, const std::string& name) {
  std::filesystem::path d = scratch_root() / group / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace gf::test
