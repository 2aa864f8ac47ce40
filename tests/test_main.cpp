// test_main.cpp: Catch2 entry point for the grainfrac test suite; removes the process's scratch
// folder (scratch.hpp) when the run ends, whatever the result.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include <system_error>

#include "scratch.hpp"

int main(int argc, char* argv[]) {
  const int failed = Catch::Session().run(argc, argv);
  std::error_code ignored;  // nothing to remove when no test wrote files
  std::filesystem::remove_all(gf::test::scratch_root(), ignored);
  return failed;
}
