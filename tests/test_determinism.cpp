// test_determinism.cpp: the determinism contract. The same scene gives bitwise the same
// trajectory and crack catalogue at 1, 2 and 3 worker threads: forces are written per
// interaction and gathered per particle in a fixed order, so no sum depends on the schedule.
#include <catch2/catch.hpp>

#include <tbb/task_arena.h>

#include "worlds.hpp"

using namespace gf;

namespace {

uint64_t run_and_hash(int threads, size_t& cracks) {
  World w = test::crushed_block();
  tbb::task_arena arena(threads);
  arena.execute([&] { test::run_steps(w, 3000); });
  cracks = w.cracks.size();
  return test::state_hash(w);
}

}  // namespace

TEST_CASE("trajectory and cracks are bitwise identical at 1, 2 and 3 threads", "[determinism][threads]") {
  size_t c1 = 0, c2 = 0, c3 = 0;
  const uint64_t h1 = run_and_hash(1, c1);
  const uint64_t h2 = run_and_hash(2, c2);
  const uint64_t h3 = run_and_hash(3, c3);
  CHECK(c1 > 10);  // the scene must exercise breakage, or the check proves little
  CHECK(h1 == h2);
  CHECK(h1 == h3);
  CHECK(c1 == c2);
}
