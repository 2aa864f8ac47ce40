// test_rate_law.cpp: the rate law of the bond strengths ([extensions.rate], kernels/
// parallel_bond.hpp). A bond pulled (or bent) at a constant strain rate breaks at
// sigma_c0 (1 + C ln(rate / rate0)) over three decades of rate: one bond in the scalar row (as
// a candidate pair's row and as a lone bond), eight bonds at eight rates in the lanes of every
// SIMD target with the bits of the rows; rate_scale and the WLF shift a_T multiply the rate as
// the scene keys say; the factor's floors; with C = 0 a scene gives the bits of one without
// the law; a crushed block with the law on gives the rows' bits in every target's blocks.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "kernels/parallel_bond.hpp"
#include "lane_targets.hpp"
#include "scenes/bonding.hpp"
#include "scenes/extension_laws.hpp"
#include "scenes/scene_file.hpp"
#include "scenes/specimen_builder.hpp"
#include "worlds.hpp"

using namespace gf;

namespace {

constexpr double kR = 0.25e-3;
constexpr double kL = 2 * kR;              // L = R1 + R2
constexpr double kSigma = 5e6;             // sigma_c0, Pa
constexpr double kBondKn = 424e6 / kL;     // eq. 2.2, Pa/m
constexpr double kC = 0.05, kRate0 = 2.0;  // C, rate0 (1/s)
constexpr double kStepsToStrength = 2000;  // steps to reach sigma_c0 at the set rate

BondMaterial rated_bond(const BondRateLaw& law) {
  BondMaterial b;
  b.tensile_strength = kSigma;
  b.cohesion = 1e12;  // tension and bending only: the tensile strength decides
  b.rate = law;
  return b;
}

// The closed form: sigma_c0 x (1 + C ln(f rate / rate0)).
double rated_strength(double rate, const BondRateLaw& law) {
  return kSigma * (1.0 + law.log_slope * std::log(law.rate_factor * rate / law.reference_rate));
}

// A bond whose peak stress rises by `per_step` each step breaks at the first step whose stress
// reaches the strength: within one step of strength / per_step. The stress of step n is n
// per_step to 1e-8 (the tension test of test_parallel_bond.cpp: a stretch of two lengths known to
// an ulp); the strain rate is v / L to 1e-15 (two rounded lengths), which moves ln(rate) by
// 1e-15. So the stress it broke with lies in [strength, strength + per_step], each end widened
// by 1e-8. The strength the catalogue records is the kernel's rated one: the closed form to the
// 1e-15 of the rate, and a few ulps of the log and the products (1e-14).
void check_break(const CrackRecord& c, double strength, double per_step) {
  CHECK(c.mode == BondState::Tensile);
  CHECK(c.strength == Approx(strength).epsilon(1e-14));
  CHECK(c.sigma >= strength * (1.0 - 1e-8));
  CHECK(c.sigma <= (strength + per_step) * (1.0 + 1e-8));
}

// One bond between kinematic balls pulled apart at strain rate `rate` (v = rate L), dt such that
// sigma_c0 is reached after kStepsToStrength steps; lone: the Verlet skin so thin that the pair
// leaves the candidate list after its first step and the bond is a lone bond.
void pull_one_bond(double rate, const BondRateLaw& law, bool lone) {
  World w = test::bonded_pair(kR, rated_bond(law));
  const double v = rate * kL;
  w.integration.fixed_dt = kSigma / (kStepsToStrength * kBondKn * v);
  if (lone) w.neighbours.skin = 1e-15;
  REQUIRE(install_bonds(w, w.materials.bond, 1e-9) == 1);
  w.particles.velocity[1] = {v, 0, 0};
  const double strength = rated_strength(rate, law);
  const double per_step = kBondKn * v * w.integration.fixed_dt;
  test::run_steps(w, 10);
  CHECK(w.neighbours.lone_bonds.size() == (lone ? 1u : 0u));
  for (int n = 10; n < 3 * kStepsToStrength && w.cracks.empty(); ++n) step(w);
  REQUIRE(w.cracks.size() == 1);
  check_break(w.cracks[0], strength, per_step);
}

}  // namespace

TEST_CASE(
    "a bond pulled at constant strain rates over three decades breaks at sigma_c0 (1 + C ln(rate/rate0))",
    "[analytic][bond][rate]") {
  const BondRateLaw law{kC, kRate0, 1.0};
  for (const double decades : {-1.5, -0.5, 0.5, 1.5}) {
    const double rate = kRate0 * std::pow(10.0, decades);
    CAPTURE(rate);
    pull_one_bond(rate, law, false);
    pull_one_bond(rate, law, true);
  }
  // Against the rate-independent bond: the slowest pull is 17 % weaker, the fastest 17 % stronger
  // (C ln(10^1.5) = 0.173), far outside the one-step tolerance (5e-4).
  CHECK(rated_strength(kRate0 * std::pow(10.0, 1.5), law) / kSigma == Approx(1.1727).epsilon(1e-4));
}

TEST_CASE("rate_scale and the WLF shift multiply the bond's rate as the scene keys say",
          "[analytic][bond][rate][scene]") {
  // T - Tref = -10 K: log10 a_T = 17.44 x 10 / 41.6 = 4.19, so a_T = 15,600; rate_scale 0.01.
  const SceneDescription scene = parse_scene_text(R"(
[grain]
shape = "lattice"
[packing]
radius_min_mm = 0.25
[extensions.rate]
strength_log_slope = 0.05
reference_strain_rate_per_s = 2.0
rate_scale = 0.01
[extensions.temperature]
temperature_c = 10.0
reference_temperature_c = 20.0
)",
                                                  "rate.toml");
  const double a_T = std::pow(10.0, 17.44 * 10.0 / (51.6 - 10.0));
  const BondRateLaw law = extended_materials(scene, 1e-3).bond.rate;
  CHECK(law.log_slope == 0.05);
  CHECK(law.reference_rate == 2.0);
  CHECK(law.rate_factor == Approx(0.01 * a_T).epsilon(1e-15));
  CHECK(temperature_shift_factor(scene.extensions) == Approx(a_T).epsilon(1e-15));
  // The pulled bond breaks at the reduced rate's strength (rate x 0.01 x a_T = 156 x rate).
  pull_one_bond(0.5, law, false);
  CHECK(rated_strength(0.5, law) / kSigma == Approx(1.0 + 0.05 * std::log(0.5 * 0.01 * a_T / 2.0)));
  // Time-temperature superposition: the same law as rate_scale = 0.01 a_T at T = Tref.
  SceneDescription at_tref = scene;
  at_tref.extensions.temperature.on = false;
  at_tref.extensions.rate.rate_scale = 0.01 * temperature_shift_factor(scene.extensions);
  CHECK(extended_materials(at_tref, 1e-3).bond.rate.rate_factor == law.rate_factor);
}

TEST_CASE("the rate law's floors: rate 1e-6 rate0 for a bond at rest, factor 0.05", "[unit][bond][rate]") {
  const BondRateLaw law{0.05, 2.0, 1.0};
  // At rest the rate is taken as 1e-6 rate0: 1 + 0.05 ln(1e-6) = 0.309.
  CHECK(rate_law_factor(0.0, law) == Approx(1.0 + 0.05 * std::log(1e-6)));
  CHECK(rate_law_factor(1e-9, law) == rate_law_factor(0.0, law));
  // A steep law is held at 0.05 (1 + 0.2 ln(1e-6) = -1.76), and so is a falling one at a high
  // rate (1 - 0.2 ln(1e6) = -1.76); a falling law strengthens a bond at rest (1 + 0.2 x 13.8).
  CHECK(rate_law_factor(0.0, BondRateLaw{0.2, 2.0, 1.0}) == 0.05);
  CHECK(rate_law_factor(2e6, BondRateLaw{-0.2, 2.0, 1.0}) == 0.05);
  CHECK(rate_law_factor(0.0, BondRateLaw{-0.2, 2.0, 1.0}) == Approx(1.0 - 0.2 * std::log(1e-6)));
  CHECK(rate_law_factor(2.0, law) == 1.0);  // ln 1 = 0 exactly
}

TEST_CASE(
    "bonds at eight rates over three decades break at the closed form in the lanes of every SIMD target, "
    "with the rows' bits",
    "[analytic][bond][rate][lanes]") {
  // Eight bonded pairs (one block of 8 lanes, two of 4, four of 2): even pairs pulled apart
  // (rate = v / L), odd pairs bent by opposite spins +-w about z (rate = R_bar 2 w / L = w), at
  // rates rate0 x 10^(-1.5 + 3k/7). Either way a bond's peak stress gains kn_bar L rate dt =
  // E_bar* rate dt per step (kn_bar = E_bar* / L is the material's, eq. 2.2), so the bonds break
  // in turn: the fastest after about 100 steps (a one-step tolerance of 1 %, against the 4.9 %
  // between the strengths of neighbouring rates), the slowest after about 70,000. Runs on every
  // target, the rows-only fallback included: the breaks must be the closed form's and bitwise
  // the same on every target.
  const BondRateLaw law{kC, kRate0, 1.0};
  const double dt = 1e-7;
  std::vector<double> rate(test::kBlockPairs);
  for (int k = 0; k < test::kBlockPairs; ++k) rate[k] = kRate0 * std::pow(10.0, -1.5 + 3.0 * k / 7.0);
  BondMaterial bond = rated_bond(law);
  bond.modulus = kSigma / (100 * rate.back() * dt);
  const int steps_to_slowest = static_cast<int>(kSigma / (bond.modulus * rate[0] * dt));
  std::vector<std::vector<CrackRecord>> cracks;
  const std::vector<int64_t> targets = test::run_targets();
  for (const int64_t t : targets) {
    CAPTURE(hwy::TargetName(t));
    const test::OnTarget on(t);
    World one = test::bonded_pair(kR, bond);
    one.integration.fixed_dt = dt;
    World w = test::copies(one, test::kBlockPairs, 10 * kR);
    REQUIRE(install_bonds(w, w.materials.bond, 1e-9) == static_cast<size_t>(test::kBlockPairs));
    auto& P = w.particles;
    for (int k = 0; k < test::kBlockPairs; ++k) {
      const uint32_t a = 2 * k, b = 2 * k + 1;
      if (k % 2 == 0) {  // tension: sigma = kn v dt n
        P.velocity[b] = {rate[k] * kL, 0, 0};
      } else {  // bending: sigma = kn R theta, theta = 2 w dt n, w = rate
        P.spin[a] = {0, 0, -rate[k]};
        P.spin[b] = {0, 0, rate[k]};
      }
    }
    for (int n = 1; n <= 2 * steps_to_slowest && w.cracks.size() < test::kBlockPairs; ++n) {
      step(w);
      if (n == 1 && lanes::width() > 1) CHECK(test::lanes_take_all_rows(w));
    }
    REQUIRE(w.cracks.size() == static_cast<size_t>(test::kBlockPairs));
    for (const CrackRecord& c : w.cracks) {
      const size_t k = c.bond;
      CAPTURE(k);
      // Bending: sigma = |Mb| R / I to the same 1e-8 (the rotation is summed exactly as dt w n).
      check_break(c, rated_strength(rate[k], law), bond.modulus * rate[k] * dt);
    }
    cracks.push_back(w.cracks);
  }
  for (size_t t = 1; t < cracks.size(); ++t) {
    CAPTURE(hwy::TargetName(targets[t]));
    for (size_t k = 0; k < cracks[0].size(); ++k) {
      CHECK(cracks[t][k].bond == cracks[0][k].bond);
      CHECK(cracks[t][k].step == cracks[0][k].step);
      // bit for bit (-0.0 apart from 0.0)
      // NOLINTNEXTLINE(bugprone-suspicious-memory-comparison)
      CHECK(std::memcmp(&cracks[t][k].sigma, &cracks[0][k].sigma, sizeof(double)) == 0);
    }
  }
}

TEST_CASE("with the rate law on, every target's blocks write the rows' bits through a crushed block",
          "[determinism][bond][rate][lanes]") {
  // The rated law text in the lanes against the rows, as test_pair_lanes.cpp checks the
  // rate-independent one: the crushed block's bonds break in both modes at their rated strengths.
  const std::vector<int64_t> targets = test::lane_targets();
  REQUIRE(!targets.empty());
  World w = test::crushed_block();
  w.materials.bond.rate = {0.05, 1.0, 1.0};
  const test::BlocksAgainstRows r = test::blocks_against_rows(w, 1500, targets);
  for (size_t t = 0; t < targets.size(); ++t) {
    CAPTURE(hwy::TargetName(targets[t]));
    CHECK(r.steps_differing[t] == 0);
    CHECK(r.lane_blocks[t] > 500);
  }
  CHECK(r.broken > 10);
}

TEST_CASE("with C = 0 the bond law gives the bits of the rate-independent one", "[determinism][bond][rate]") {
  // strength_log_slope = 0 switches the kernels to the rate-independent instance, whatever the
  // other keys: a scene with the table builds the world of the scene without it, and a crushed
  // block whose law has C = 0 (rate0 and rate factor set) steps to the same bits, breaks
  // included.
  const std::string base = R"(
[grain]
shape = "lattice"
lattice_nx = 3
lattice_ny = 3
lattice_nz = 6
[packing]
radius_min_mm = 0.25
)";
  const SceneDescription plain = parse_scene_text(base, "plain.toml");
  const SceneDescription zero = parse_scene_text(base + R"(
[extensions.rate]
strength_log_slope = 0.0
reference_strain_rate_per_s = 5.0
rate_scale = 3.0
)",
                                                 "zero.toml");
  CHECK(zero.extensions.rate.on);
  World a, b;
  build_specimen(a, plain);
  build_specimen(b, zero);
  CHECK(!rate_law_on(b.materials.bond.rate));
  CHECK(test::same_bits(a.bonds.tensile_strength, b.bonds.tensile_strength));
  CHECK(test::same_bits(a.contacts.kn, b.contacts.kn));
  World c = test::crushed_block(), d = test::crushed_block();
  d.materials.bond.rate = {0.0, 5.0, 3.0};
  test::run_steps(c, 1000);
  test::run_steps(d, 1000);
  CHECK(c.cracks.size() > 10);
  CHECK(test::same_bits(c.particles.position, d.particles.position));
  CHECK(test::same_bits(c.bonds.state, d.bonds.state));
  REQUIRE(c.cracks.size() == d.cracks.size());
  for (size_t k = 0; k < c.cracks.size(); ++k) CHECK(c.cracks[k].strength == d.cracks[k].strength);
}
