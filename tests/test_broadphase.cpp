// test_broadphase.cpp: the OpenVDB broadphase against a brute-force O(N^2) search (random,
// polydisperse up to size ratio 3, clustered and sparse layouts), its determinism across thread
// counts, contact history across a rebuild, and the half-skin rebuild trigger.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

#include <tbb/global_control.h>

#include "kernels/broadphase.hpp"
#include "tests/worlds.hpp"

namespace {

using gf::Vec3;

double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

struct Layout {
  std::vector<Vec3> x;
  std::vector<double> r;
};

// Every pair i < j with |x_i - x_j| < R_i + R_j + skin, in (i, j) order.
std::vector<std::pair<uint32_t, uint32_t>> brute_force(const Layout& l, double skin) {
  std::vector<std::pair<uint32_t, uint32_t>> out;
  for (uint32_t i = 0; i < l.x.size(); ++i)
    for (uint32_t j = i + 1; j < l.x.size(); ++j) {
      const double dx = l.x[j].x - l.x[i].x, dy = l.x[j].y - l.x[i].y, dz = l.x[j].z - l.x[i].z;
      const double cut = l.r[i] + l.r[j] + skin;
      if (dx * dx + dy * dy + dz * dz < cut * cut) out.emplace_back(i, j);
    }
  return out;
}

std::vector<std::pair<uint32_t, uint32_t>> broadphase(const Layout& l, double skin) {
  gf::PairList pairs;
  gf::find_candidate_pairs(l.x, l.r, skin, pairs);
  std::vector<std::pair<uint32_t, uint32_t>> out;
  for (size_t k = 0; k < pairs.size(); ++k) out.emplace_back(pairs.i[k], pairs.j[k]);
  return out;
}

// n balls uniform in a box of edge `box`, radii uniform in [rmin, ratio * rmin].
Layout random_box(size_t n, double box, double rmin, double ratio, uint64_t seed) {
  std::mt19937_64 rng(seed);
  Layout l;
  for (size_t p = 0; p < n; ++p) {
    l.x.push_back({box * unit(rng), box * unit(rng), box * unit(rng)});
    l.r.push_back(rmin * (1.0 + (ratio - 1.0) * unit(rng)));
  }
  return l;
}

}  // namespace

TEST_CASE("broadphase finds exactly the brute-force pairs in random polydisperse packings",
          "[broadphase][unit]") {
  // Size ratio 1 (monodisperse), 1.5 (paper) and 3 (issue's limit); dense enough that balls
  // overlap and that every ball has partners across voxel and leaf boundaries.
  for (double ratio : {1.0, 1.5, 3.0}) {
    const Layout l = random_box(3000, 6e-3, 0.2e-3, ratio, 7 + static_cast<uint64_t>(ratio * 10));
    const double skin = 0.04e-3;
    const auto expected = brute_force(l, skin);
    REQUIRE(expected.size() > 3000);  // the test must exercise many pairs
    CHECK(broadphase(l, skin) == expected);
  }
}

TEST_CASE("broadphase is exact for clustered layouts and for a few balls far apart", "[broadphase][unit]") {
  std::mt19937_64 rng(11);
  Layout l;
  // Five tight clusters (many balls per voxel) at random centres, plus isolated balls
  // 1 km apart: a dense grid over that extent would need ~10^18 voxels, so finishing at all
  // shows that the grid stores occupied voxels only.
  for (int k = 0; k < 5; ++k) {
    const Vec3 c{0.02 * unit(rng), 0.02 * unit(rng), 0.02 * unit(rng)};
    for (int p = 0; p < 300; ++p) {
      l.x.push_back(
          {c.x + 1e-3 * (unit(rng) - 0.5), c.y + 1e-3 * (unit(rng) - 0.5), c.z + 1e-3 * (unit(rng) - 0.5)});
      l.r.push_back(0.1e-3 + 0.2e-3 * unit(rng));
    }
  }
  for (int p = 0; p < 4; ++p) {
    l.x.push_back({1000.0 * (p + 1), -1000.0 * p, 500.0 * p});
    l.r.push_back(0.3e-3);
  }
  l.x.push_back({1000.0 + 0.5e-3, 0.0, 0.0});  // a partner for the first far ball
  l.r.push_back(0.3e-3);
  const double skin = 0.02e-3;
  const auto expected = brute_force(l, skin);
  CHECK(broadphase(l, skin) == expected);
  const auto far_pair = std::make_pair(uint32_t{1500}, uint32_t{1504});
  CHECK(std::find(expected.begin(), expected.end(), far_pair) != expected.end());
}

TEST_CASE("broadphase output is identical at 1 and 2 threads", "[broadphase][determinism][threads]") {
  const Layout l = random_box(5000, 12e-3, 0.2e-3, 1.5, 3);
  std::vector<std::pair<uint32_t, uint32_t>> one, two;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one = broadphase(l, 0.04e-3);
  }
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
    two = broadphase(l, 0.04e-3);
  }
  CHECK(one == two);
}

TEST_CASE("broadphase rejects positions that are not finite", "[broadphase][unit]") {
  Layout l = random_box(10, 1e-3, 0.1e-3, 1.0, 5);
  l.x[3].y = std::nan("");
  gf::PairList pairs;
  CHECK_THROWS_AS(gf::find_candidate_pairs(l.x, l.r, 0.01e-3, pairs), std::runtime_error);
}

TEST_CASE("contact history survives a neighbour-list rebuild", "[broadphase][neighbours]") {
  // A random loose cloud with random velocities and spins above a frictional floor, and a row
  // of balls pressed onto the floor (applied force, damped) while sliding along it: after some
  // steps the touching contacts carry shear force. A forced rebuild must hand every surviving
  // pair (same i, j or ball, wall) its history bit for bit.
  // Cloud balls overlap others by at most 20 % of the smaller radius (deeper random overlaps
  // launch balls at hundreds of m/s, which the stability monitor rightly stops).
  gf::World w;
  std::mt19937_64 rng(21);
  for (int p = 0; p < 400; ++p) {
    gf::Vec3 x;
    double r = 0.0;
    bool fits = false;
    while (!fits) {
      x = {5e-3 * unit(rng), 5e-3 * unit(rng), 1e-3 + 5e-3 * unit(rng)};
      r = 0.2e-3 + 0.1e-3 * unit(rng);
      fits = true;
      for (size_t q = 0; q < w.particles.size() && fits; ++q)
        fits = gf::norm(w.particles.position[q] - x) - r - w.particles.radius[q] >
               -0.2 * std::min(r, w.particles.radius[q]);
    }
    const uint32_t row = w.add_particle(x, r);
    w.particles.velocity[row] = {0.01 * (unit(rng) - 0.5), 0.01 * (unit(rng) - 0.5), 0.0};
    w.particles.spin[row] = {10.0 * (unit(rng) - 0.5), 0.0, 10.0 * (unit(rng) - 0.5)};
  }
  for (int p = 0; p < 10; ++p) {
    const uint32_t row = w.add_particle({0.7e-3 * p, 0.0, 0.25e-3}, 0.25e-3);
    w.particles.applied_force[row] = {0.0, 0.0, -1e-3};
    w.particles.velocity[row] = {0.01, 0.0, 0.0};
  }
  w.add_wall("floor", gf::WallKind::Platen, {0, 0, 0}, {0, 0, 1}, 0.5);
  gf::test::run_steps(w, 30);
  const gf::ContactTable before = w.contacts;
  const gf::WallContactTable walls_before = w.wall_contacts;

  // Balls moved since the last build, so the candidate set may differ: compare the pairs that
  // are in both lists, and require that loaded ones are among them.
  w.neighbours.valid = false;
  REQUIRE(gf::update_neighbours(w));
  size_t loaded = 0;
  size_t o = 0;
  for (size_t c = 0; c < w.contacts.size(); ++c) {
    while (o < before.size() && (before.i[o] < w.contacts.i[c] ||
                                 (before.i[o] == w.contacts.i[c] && before.j[o] < w.contacts.j[c])))
      ++o;
    if (o == before.size() || before.i[o] != w.contacts.i[c] || before.j[o] != w.contacts.j[c]) continue;
    loaded += gf::norm(before.shear_force[o]) > 0.0;
    CHECK(w.contacts.shear_force[c].x == before.shear_force[o].x);
    CHECK(w.contacts.shear_force[c].y == before.shear_force[o].y);
    CHECK(w.contacts.shear_force[c].z == before.shear_force[o].z);
    CHECK(w.contacts.ref_gap[c] == before.ref_gap[o]);
    CHECK(w.contacts.normal[c].x == before.normal[o].x);
  }
  CHECK(loaded > 10);  // the history being tested exists and survived
  size_t wall_loaded = 0;
  for (size_t c = 0; c < w.wall_contacts.size(); ++c)
    for (size_t k = 0; k < walls_before.size(); ++k) {
      if (walls_before.ball[k] != w.wall_contacts.ball[c] || walls_before.wall[k] != w.wall_contacts.wall[c])
        continue;
      wall_loaded += gf::norm(walls_before.shear_force[k]) > 0.0;
      CHECK(w.wall_contacts.shear_force[c].x == walls_before.shear_force[k].x);
      CHECK(w.wall_contacts.shear_force[c].y == walls_before.shear_force[k].y);
      CHECK(w.wall_contacts.ref_gap[c] == walls_before.ref_gap[k]);
    }
  CHECK(wall_loaded > 0);
}

TEST_CASE("the neighbour list is rebuilt when a ball moves more than half the skin, not before",
          "[broadphase][neighbours]") {
  gf::World w = gf::test::two_balls(0.25e-3, 0.01e-3, 2000.0, 424e6);
  w.add_particle({5e-3, 5e-3, 5e-3}, 0.25e-3);
  REQUIRE(gf::update_neighbours(w));  // first build
  const double skin = w.neighbours.skin;
  REQUIRE(skin > 0.0);
  const Vec3 x0 = w.particles.position[2];
  w.particles.position[2] = x0 + Vec3{0.49 * skin, 0.0, 0.0};
  CHECK_FALSE(gf::update_neighbours(w));
  w.particles.position[2] = x0 + Vec3{0.0, 0.0, -0.499 * skin};
  CHECK_FALSE(gf::update_neighbours(w));
  w.particles.position[2] = x0 + Vec3{0.0, 0.51 * skin, 0.0};
  CHECK(gf::update_neighbours(w));
  // After the rebuild the reference is the new position: the same offset no longer triggers.
  CHECK_FALSE(gf::update_neighbours(w));
  // A wall moving towards a ball counts too: ball 0.3 skin + wall 0.75 skin > skin.
  w.add_wall("floor", gf::WallKind::Platen, {0, 0, -1e-3}, {0, 0, 1}, 0.0);
  REQUIRE(gf::update_neighbours(w));  // a new wall invalidates the list
  w.particles.position[2] = w.particles.position[2] + Vec3{0.3 * skin, 0.0, 0.0};
  CHECK_FALSE(gf::update_neighbours(w));
  w.walls.point[0] = w.walls.point[0] + Vec3{0.0, 0.0, 0.75 * skin};
  CHECK(gf::update_neighbours(w));
}
