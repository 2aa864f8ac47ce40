// test_genesis.cpp: specimen genesis on small grains: the packing rule's ball count and
// porosity, equilibrium, bonding, relief of the locked-in stress, reproducibility by seed.
#include <catch2/catch.hpp>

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
