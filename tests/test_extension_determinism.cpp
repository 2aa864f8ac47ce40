// test_extension_determinism.cpp: the determinism contract with every model extension on. A
// scene with [extensions.rate] (both laws), [extensions.temperature], [extensions.heterogeneity]
// and [extensions.seating] and platen friction is built (genesis, scattered bond strengths) and
// compressed until bonds break, at 1 and at 2 worker threads: the specimen, the stress-strain
// history and the crack catalogue must be bitwise the same. The specimen is large enough (about
// 1,000 balls, more than 1,024 contact rows) that the pair, wall and lone-bond systems split into
// several tasks.
#include <catch2/catch.hpp>
#include <cstring>
#include <string>
#include <vector>

#include <tbb/task_arena.h>

#include "lane_targets.hpp"
#include "scenes/scene_file.hpp"
#include "scenes/specimen_builder.hpp"
#include "tools/lab/compression_protocol.hpp"

using namespace gf;

namespace {

// Paper micro-parameters, a grain of about 1,000 balls crushed fast (0.5 m/s per platen) to 2.5 %
// strain, with every extension on at values that change the run (rate law factors 0.6-1.4 over
// the bonds' rates, a_T = 0.13, Weibull m = 4, a toe of a tenth of the smallest radius).
const std::string kExtended = R"(name = "extended"
[grain]
shape = "hex_prism"
height_mm = 4.0
side_mm = 2.0
[packing]
radius_min_mm = 0.15
radius_ratio = 1.5
porosity = 0.3
seed = 5
[platens]
friction = 0.3
[loading]
platen_speed_m_s = 0.5
max_strain = 0.025
post_peak_fraction = 0
[extensions.rate]
strength_log_slope = 0.05
stiffness_log_slope = 0.02
reference_strain_rate_per_s = 10.0
rate_scale = 0.01
[extensions.temperature]
temperature_c = 25.0
reference_temperature_c = 20.0
[extensions.heterogeneity]
weibull_modulus = 4
seed = 3
[extensions.seating]
closure_mm = 0.015
)";

struct ExtendedRun {
  World world;
  CompressionResult result;
};

ExtendedRun run_extended(int threads) {
  const SceneDescription scene = parse_scene_text(kExtended, "extended.toml");
  ExtendedRun r;
  tbb::task_arena(threads).execute([&] {
    const Specimen sp = build_specimen(r.world, scene);
    CompressionRun run;
    run.area = sp.area;
    run.sample_every = 50;
    r.result = run_compression(r.world, scene.loading, run);
  });
  return r;
}

bool same_history(const std::vector<HistoryRow>& a, const std::vector<HistoryRow>& b) {
  if (a.size() != b.size()) return false;
  for (size_t k = 0; k < a.size(); ++k) {
    const HistoryRow &x = a[k], &y = b[k];
    const double u[] = {x.axial_strain, x.axial_stress, x.lateral_strain, x.top_force, x.bottom_force};
    const double v[] = {y.axial_strain, y.axial_stress, y.lateral_strain, y.top_force, y.bottom_force};
    // bit for bit: the object representations, so that -0.0 and 0.0 differ
    if (x.step != y.step || x.tensile_breaks != y.tensile_breaks || x.shear_breaks != y.shear_breaks ||
        std::memcmp(u, v, sizeof u) != 0)  // NOLINT(bugprone-suspicious-memory-comparison)
      return false;
  }
  return true;
}

bool same_cracks(const std::vector<CrackRecord>& a, const std::vector<CrackRecord>& b) {
  if (a.size() != b.size()) return false;
  for (size_t k = 0; k < a.size(); ++k) {
    const CrackRecord &x = a[k], &y = b[k];
    const double u[] = {x.sigma, x.tau, x.strength, x.energy};
    const double v[] = {y.sigma, y.tau, y.strength, y.energy};
    if (x.step != y.step || x.id1 != y.id1 || x.id2 != y.id2 || x.mode != y.mode ||
        std::memcmp(u, v, sizeof u) != 0)  // NOLINT(bugprone-suspicious-memory-comparison): as above
      return false;
  }
  return true;
}

}  // namespace

TEST_CASE("with every extension on, specimen, history and cracks are bitwise the same at 1 and 2 threads",
          "[determinism][threads][rate][scatter][seating]") {
  const ExtendedRun one = run_extended(1), two = run_extended(2);
  const World& w = one.world;
  // The run exercises what it checks: the rate law is on, the strengths scattered, the toe set,
  // the work split into tasks, bonds broke.
  REQUIRE(w.materials.bond.rate.log_slope == 0.05);
  REQUIRE(w.materials.wall.seating_closure == Approx(1.5e-5).epsilon(1e-15));
  CHECK(w.contacts.size() > 2048);
  CHECK(w.cracks.size() > 10);
  CHECK(test::same_bits(w.bonds.tensile_strength, two.world.bonds.tensile_strength));
  CHECK(test::same_bits(w.bonds.cohesion, two.world.bonds.cohesion));
  CHECK(test::same_bits(w.contacts.kn, two.world.contacts.kn));
  CHECK(test::same_bits(w.particles.position, two.world.particles.position));
  CHECK(test::same_bits(w.particles.spin, two.world.particles.spin));
  CHECK(test::same_bits(w.bonds.state, two.world.bonds.state));
  CHECK(same_history(one.result.history, two.result.history));
  CHECK(same_cracks(w.cracks, two.world.cracks));
}
