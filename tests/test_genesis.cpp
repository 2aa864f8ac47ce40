// test_genesis.cpp: specimen genesis on small grains: the packing rule's ball count and
// porosity, equilibrium, bonding, relief of the locked-in stress, reproducibility by seed.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "scenes/genesis.hpp"

namespace {

gf::GrainSpec small_hex() {
  gf::GrainSpec g;
  g.side = 2.0e-3;
  g.height = 4.0e-3;
  return g;
}

}  // namespace

TEST_CASE("genesis of a small hexagonal prism reaches the porosity and is relieved", "[genesis]") {
  const gf::GrainShape shape = gf::make_grain_shape(small_hex());
  gf::PackingSpec pack;
  pack.seed = 7;
  gf::World w;
  const gf::GenesisReport r = gf::run_genesis(w, shape, pack, gf::Materials{});
  INFO("balls " << r.balls << " porosity " << r.porosity_ball_volume << " mean-radius porosity "
                << r.porosity_mean_radius << " coordination " << r.coordination << " bonds/ball "
                << r.bonds_per_ball << " locked-in " << r.locked_in_stress << " residual "
                << r.residual_stress << " ratio " << r.unbalanced_ratio << " steps " << r.steps);
  CHECK(r.settled);
  // Nothing is carved from a prism (the vessel is the solid) and only a few floaters go, so the
  // mean-radius porosity equals the target to within one ball in r.balls (rounding of N) plus the
  // removed floaters.
  CHECK(r.balls_carved == 0);
  CHECK(std::fabs(r.porosity_mean_radius - pack.porosity) <=
        (1.0 + r.floaters_removed) / static_cast<double>(r.balls));
  CHECK(r.bonds_per_ball > 3.0);
  // Relief: the packing is far below jamming porosity, so it carries MPa before relief, and
  // nothing after it (contact forces zeroed): a thousandth of it is numerical residue.
  CHECK(r.locked_in_stress > 1e6);
  CHECK(r.residual_stress < 1e-3 * r.locked_in_stress);
}

namespace {

// Mean bonds per ball over the balls farther than `margin` from every face of the prism (the
// walls have no bonds, so a ball near one has fewer).
double interior_bonds_per_ball(const gf::World& w, const gf::GrainShape& shape, double margin) {
  std::vector<int> n(w.particles.size(), 0);
  for (size_t b = 0; b < w.bonds.size(); ++b) {
    ++n[w.bonds.i[b]];
    ++n[w.bonds.j[b]];
  }
  double sum = 0.0;
  size_t count = 0;
  for (size_t p = 0; p < n.size(); ++p) {
    if (shape.signed_distance(w.particles.position[p]) > -margin) continue;
    sum += n[p];
    ++count;
  }
  return sum / static_cast<double>(count);
}

// Largest centre displacement between two specimens of the same balls.
double largest_shift(const gf::World& a, const gf::World& b) {
  double d = 0.0;
  for (size_t p = 0; p < a.particles.size(); ++p)
    d = std::max(d, gf::norm(a.particles.position[p] - b.particles.position[p]));
  return d;
}

}  // namespace

TEST_CASE("a low isotropic stress before bonding leaves a near-isostatic packing", "[genesis]") {
  // P&C 2004 step 2: radii shrink uniformly until the vessel stress is sigma0. A frictionless
  // packing at vanishing pressure is isostatic, coordination 6 (Z - 6 ~ sqrt(p/E) above it);
  // bonds join exactly the touching pairs, so interior balls carry about 6 bonds, against the
  // 8-9 of the same packing bonded at its target porosity.
  gf::GrainSpec g;
  g.side = 3.0e-3;
  g.height = 6.0e-3;
  const gf::GrainShape shape = gf::make_grain_shape(g);
  gf::PackingSpec pack;
  pack.seed = 3;
  gf::World dense, relaxed;
  const gf::GenesisReport d = gf::run_genesis(dense, shape, pack, gf::Materials{});
  pack.isotropic_stress = 0.1e6;
  const gf::GenesisReport r = gf::run_genesis(relaxed, shape, pack, gf::Materials{});
  const double margin = 2.0 * pack.radius_min * pack.radius_ratio;
  const double z_dense = interior_bonds_per_ball(dense, shape, margin);
  const double z = interior_bonds_per_ball(relaxed, shape, margin);
  INFO("installed " << r.installed_stress << " Pa, scale " << r.radius_scale << ", porosity "
                    << r.porosity_ball_volume << " (dense " << d.porosity_ball_volume
                    << "), interior bonds/ball " << z << " (dense " << z_dense << "), floaters removed "
                    << r.floaters_removed);
  CHECK(std::fabs(r.installed_stress / pack.isotropic_stress - 1.0) <= 0.1);
  CHECK(d.locked_in_stress > 100.0 * pack.isotropic_stress);
  CHECK(r.radius_scale < 0.97);
  CHECK(r.porosity_ball_volume > d.porosity_ball_volume + 0.05);
  CHECK(z > 5.6);
  CHECK(z < 6.6);
  CHECK(z_dense > z + 1.5);
}

TEST_CASE("a packing pinned to its own contacts does not depend on the micro-parameters", "[genesis]") {
  // Up to bonding the two geneses are the same computation. The 200 relaxation steps after it
  // run with the real materials on the residual stress of the relief (a few Pa, see above: a
  // strain of ~1e-8, so shifts of ~1e-10 m = 1e-6 Rmin that differ with the stiffnesses); unpinned, the
  // genesis timestep follows the contact stiffness ratio and the packings are different ones (shifts of the
  // order of a radius).
  const gf::GrainShape shape = gf::make_grain_shape(small_hex());
  gf::PackingSpec pack;
  pack.seed = 5;
  pack.modulus = 424e6;
  pack.stiffness_ratio = 1.175;
  gf::Materials other;
  other.contact.modulus = 900e6;
  other.contact.stiffness_ratio = 2.5;
  other.wall.modulus = 300e6;
  other.bond.modulus = 1.5e9;
  other.bond.tensile_strength = 3e6;
  gf::World a, b;
  gf::run_genesis(a, shape, pack, gf::Materials{});
  gf::run_genesis(b, shape, pack, other);
  REQUIRE(a.particles.size() == b.particles.size());
  CHECK(a.particles.radius == b.particles.radius);
  CHECK(a.bonds.size() == b.bonds.size());
  CHECK(largest_shift(a, b) < 1e-5 * pack.radius_min);
  pack.modulus = pack.stiffness_ratio = 0.0;
  gf::World c;
  gf::run_genesis(c, shape, pack, other);
  CHECK((c.particles.size() != a.particles.size() || largest_shift(c, a) > 0.1 * pack.radius_min));
}

TEST_CASE("settling ends at the threshold, at a stall of the ratio, or at the step cap", "[genesis]") {
  // An unreachable threshold: the ratio's floor (rounding, creep) lies above 1e-14. With the stall
  // rule the settling stops once the ratio has set no new low for settle_stall_steps, long before
  // the cap; without it, it runs to the cap. A reachable threshold ends at the threshold.
  const gf::GrainShape shape = gf::make_grain_shape(small_hex());
  gf::PackingSpec pack;
  pack.seed = 7;
  pack.equilibrium_ratio = 1e-14;
  pack.max_settle_steps = 30000;
  pack.settle_stall_steps = 1000;
  gf::World w;
  const gf::GenesisReport stalled = gf::run_genesis(w, shape, pack, gf::Materials{});
  CHECK(stalled.settle_end == gf::SettleEnd::Stalled);
  CHECK_FALSE(stalled.settled);
  CHECK(stalled.settle_steps < pack.max_settle_steps);
  pack.settle_stall_steps = 0;
  const gf::GenesisReport capped = gf::run_genesis(w, shape, pack, gf::Materials{});
  CHECK(capped.settle_end == gf::SettleEnd::StepCap);
  CHECK(capped.settle_steps == pack.max_settle_steps);
  pack.equilibrium_ratio = 1e-3;
  const gf::GenesisReport settled = gf::run_genesis(w, shape, pack, gf::Materials{});
  CHECK(settled.settle_end == gf::SettleEnd::Threshold);
  CHECK(settled.settled);
}

TEST_CASE("the genesis stages as run account for every genesis step", "[genesis]") {
  // GenesisReport::phases (summary.json's genesis_steps_by_phase): expansion first, then the
  // settling, the sigma0 radius steps and the full settling at sigma0, the relaxations; their
  // steps add up to the genesis clock's, and the figures the report takes from the last
  // settling are that stage's.
  const gf::GrainShape shape = gf::make_grain_shape(small_hex());
  gf::PackingSpec pack;
  pack.seed = 7;
  pack.isotropic_stress = 0.1e6;
  gf::World w;
  const gf::GenesisReport r = gf::run_genesis(w, shape, pack, gf::Materials{});
  REQUIRE(r.phases.size() >= 5);
  uint64_t steps = 0, settle_steps = 0, stress_steps = 0;
  for (const gf::GenesisPhase& p : r.phases) {
    steps += p.steps;
    if (p.end != gf::SettleEnd::Fixed) settle_steps += p.steps;
    stress_steps += p.stage == gf::GenesisStage::StressStep;
  }
  CHECK(steps == r.steps);
  CHECK(settle_steps == r.settle_steps);
  CHECK(stress_steps >= 1);
  CHECK(r.phases.front().stage == gf::GenesisStage::Expansion);
  CHECK(r.phases[1].stage == gf::GenesisStage::Settle);
  CHECK(r.phases[1].mean_stress == r.locked_in_stress);
  CHECK(r.phases.back().stage == gf::GenesisStage::BondRelax);
  const auto last_settle = std::find_if(r.phases.rbegin(), r.phases.rend(), [](const gf::GenesisPhase& p) {
    return p.end != gf::SettleEnd::Fixed;
  });
  CHECK(last_settle->stage == gf::GenesisStage::StressSettle);
  CHECK(last_settle->end == r.settle_end);
  CHECK(last_settle->unbalanced_ratio == r.unbalanced_ratio);
  CHECK(last_settle->mean_stress == r.installed_stress);
}

TEST_CASE("a specimen cut from a taller packing sits between platens seated on its cut faces", "[genesis]") {
  // end_margin: the vessel is taller by the margin at each end, balls whose centres lie beyond
  // an end face are removed and the platens move onto the faces, every ball reaching through a
  // face touching its platen stress-free. The specimen is then as long as the solid, no centre
  // lies outside it, and the relief leaves no stress at the platens.
  gf::GrainSpec g = small_hex();
  const gf::GrainShape shape = gf::make_grain_shape(g);
  gf::PackingSpec pack;
  pack.seed = 5;
  pack.isotropic_stress = 0.1e6;
  pack.end_margin = 4.0 * pack.radius_min * pack.radius_ratio;  // two largest ball diameters
  gf::World w;
  const gf::GenesisReport r = gf::run_genesis(w, shape, pack, gf::Materials{});
  REQUIRE(w.walls.size() == 2);
  CHECK(w.walls.point[0].z == shape.lo.z);  // the platens on the cut faces exactly
  CHECK(w.walls.point[1].z == shape.hi.z);
  CHECK(r.balls_carved > 0);
  size_t through = 0;  // balls reaching through a face: their platen contact holds an overlap
  for (const gf::Vec3& x : w.particles.position) {
    CHECK(x.z >= shape.lo.z);
    CHECK(x.z <= shape.hi.z);
  }
  for (size_t c = 0; c < w.wall_contacts.size(); ++c) through += w.wall_contacts.ref_gap[c] < 0.0;
  CHECK(through > 20);
  // the seated platens carry no more than the relaxed packing's residue (1 % of sigma0; the
  // uncut specimen's relief leaves less than 1e-3 of its locked-in stress, test above)
  CHECK(r.residual_stress < 1e-2 * pack.isotropic_stress);
}
