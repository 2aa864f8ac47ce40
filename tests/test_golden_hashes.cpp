// test_golden_hashes.cpp: golden hashes of the state after N steps for the shared scenes (the
// bonded lattice of scenes/lattice_box.toml under its loading, the crushed block of worlds.hpp,
// the paper's intact grain at reduced size through genesis and loading), at 1 and 2 threads.
// The determinism tests compare thread counts with each other; these also fail when a change
// alters the results at every thread count alike, which a comparison between them cannot see.
//
// To update (only for a change that is meant to alter results, and say so in its commit
// message): run `build/grainfrac_tests "[golden]"`; each failing CHECK prints the hash it got as
// "0x... == 0x..." (got == expected); copy the new values into kGolden below. The values are
// the bits of the GCC 12 Release build on x86-64. One table serves every compiler: with
// -ffp-contract=off the laws use correctly rounded operations and glibc's libm, the same for
// any compiler, so clang 14 gives the same bits (its Release -O3 build and the TSan stage's -O1
// build, where these cases run in CI). A compiler that differs has found a bug (an unspecified
// order of evaluation, an uninitialised value), not a new table: the crushed block once drew its
// random radii and jitters as two arguments of one call, which GCC and clang evaluate in
// opposite orders, so clang built another block; "crushed_block_built" checks the block before
// any step, so that a difference in the fixture is told from one in the engine.
#include <catch2/catch.hpp>

#include <tbb/task_arena.h>

#include <cstdio>
#include <filesystem>

#include "scenes/scene_file.hpp"
#include "scenes/specimen_builder.hpp"
#include "tools/lab/compression_protocol.hpp"
#include "worlds.hpp"

namespace {

using namespace gf;

struct Golden {
  const char* scene;
  uint64_t hash;
};
constexpr Golden kGolden[] = {
    {"lattice_box", 0x5f731e62b7c151dbull},  // 2026-12-18: the paper scene steps at 0.95 dt_crit
    {"crushed_block_built", 0x7d1026e2327fc741ull},
    {"crushed_block", 0x9867c6e14531b955ull},
    {"paper_small", 0x1aea8715e42effa2ull},  // 2026-12-18: the paper scene steps at 0.95 dt_crit
};

uint64_t expected(const std::string& scene) {
  for (const Golden& g : kGolden)
    if (scene == g.scene) return g.hash;
  return 0;
}

// The scene's specimen built and loaded for `steps` compression steps, at `threads` threads.
uint64_t loaded_scene_hash(const SceneDescription& scene, uint64_t steps, int threads) {
  World w;
  tbb::task_arena arena(threads);
  arena.execute([&] {
    const Specimen sp = build_specimen(w, scene);
    CompressionRun run{.area = sp.area, .sample_every = 100, .max_steps = steps};
    run_compression(w, scene.loading, run);
  });
  return test::state_hash(w);
}

// The crushed block as built, before any step: its balls' positions and radii and its bonds. A
// difference here is in the fixture (tests/worlds.hpp), not in the engine.
uint64_t built_block_hash(const World& w) {
  uint64_t h = 1469598103934665603ull;
  test::hash_bytes(h, w.particles.position);
  test::hash_bytes(h, w.particles.radius);
  test::hash_bytes(h, w.bonds.i);
  test::hash_bytes(h, w.bonds.j);
  return h;
}

uint64_t crushed_block_hash(int threads) {
  World w = test::crushed_block();
  tbb::task_arena arena(threads);
  arena.execute([&] { test::run_steps(w, 3000); });
  return test::state_hash(w);
}

// The paper scene (Tab. 1 and 3 values, P&C genesis with sigma0 = 0.1 MPa, density scaling
// 100) with the grain cut to side 2 mm and height 4 mm: a few hundred balls.
SceneDescription paper_small() {
  SceneDescription s = paper_intact_scene();
  s.grain.side = 2.0e-3;
  s.grain.height = 4.0e-3;
  return s;
}

void check_golden(const std::string& scene, uint64_t got) {
  CAPTURE(scene);
  char text[32];
  std::snprintf(text, sizeof text, "0x%016llx", static_cast<unsigned long long>(got));
  INFO("got " << text);
  CHECK(got == expected(scene));
}

}  // namespace

TEST_CASE("golden state hash: the bonded lattice after 2000 loading steps",
          "[determinism][threads][golden]") {
  const SceneDescription s =
      load_scene_file(std::filesystem::path(GRAINFRAC_SOURCE_DIR) / "scenes/lattice_box.toml");
  for (int threads : {1, 2}) {
    CAPTURE(threads);
    check_golden("lattice_box", loaded_scene_hash(s, 2000, threads));
  }
}

TEST_CASE("golden state hash: the crushed block after 3000 steps", "[determinism][threads][golden]") {
  check_golden("crushed_block_built", built_block_hash(test::crushed_block()));
  for (int threads : {1, 2}) {
    CAPTURE(threads);
    check_golden("crushed_block", crushed_block_hash(threads));
  }
}

TEST_CASE("golden state hash: the paper grain at reduced size, genesis and 1000 loading steps",
          "[determinism][threads][golden]") {
  for (int threads : {1, 2}) {
    CAPTURE(threads);
    check_golden("paper_small", loaded_scene_hash(paper_small(), 1000, threads));
  }
}
