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

}  // namespace gf::test
