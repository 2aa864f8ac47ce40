// test_chung_ooi.cpp: linear-contact analogues of the Chung & Ooi (2011) oblique-impact
// benchmarks (performance.md section 5.1, tests 4 and 7) in their rigid-body limits, which hold
// for any contact law with Coulomb friction when the contact slides throughout. Test 7 runs row
// by row and in the lanes of every SIMD target (eight pairs in one world).
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "kernels/contact_stiffness.hpp"
#include "kernels/linear_contact.hpp"
#include "lane_targets.hpp"
#include "worlds.hpp"

using namespace gf;

namespace {

// Steps a world until its single contact has opened after touching.
template <class Force>
void run_impact(World& w, Force&& fn) {
  bool touched = false;
  for (int k = 0; k < 200000; ++k) {
    step(w);
    if (fn() > 0.0)
      touched = true;
    else if (touched)
      return;
  }
  FAIL("impact did not end");
}

}  // namespace

TEST_CASE("oblique impact on a plane in gross sliding", "[analytic][contact][chung-ooi]") {
  // Test 4: aluminium oxide sphere, R = 2.5 mm, |v| = 3.9 m/s, mu = 0.092, e = 1 (no damping).
  // For tan(theta) > 3.5 mu (1 + e) the contact slides throughout, so the tangential impulse is
  // mu times the normal impulse 2 m Vn: Vt' = Vt - 2 mu Vn, w' = 5 mu Vn / R (= 2.5 mu (1+e) Vn/R).
  const double R = 2.5e-3, v = 3.9, mu = 0.092, E = 380e9;
  for (double deg : {45.0, 60.0, 80.0}) {
    const double th = deg * std::numbers::pi / 180.0;
    const double vn = v * std::cos(th), vt = v * std::sin(th);
    REQUIRE(std::tan(th) > 3.5 * mu * 2.0);
    World w = test::ball_on_floor(R, 1e-9, 4000.0, E);
    w.walls.friction[0] = mu;
    w.particles.velocity[0] = {vt, 0, -vn};
    const double omega = std::sqrt(deformability_kn(E, R, R) / w.particles.mass[0]);
    w.integration.fixed_dt = std::numbers::pi / omega / 4000.0;
    run_impact(w, [&] { return w.wall_contacts.size() ? w.wall_contacts.normal_force[0] : 0.0; });
    CAPTURE(deg);
    // The normal impulse is resolved to O((omega dt)^2); the first contact step loads the shear
    // spring by less than the Coulomb limit only if ks vt dt < mu kn vn dt, false here: 0.1 %.
    CHECK(w.particles.velocity[0].z == Approx(vn).epsilon(1e-3));
    CHECK(w.particles.velocity[0].x == Approx(vt - 2 * mu * vn).epsilon(1e-3));
    CHECK(w.particles.spin[0].y == Approx(5 * mu * vn / R).epsilon(1e-3));
  }
}

// Test 7 analogue: identical spheres (R = 0.1 m, Al alloy), normal approach +-0.2 m/s and
// spins -w, -w about y so the contact points slide (w R >> v_n). While sliding, each sphere
// receives the tangential impulse mu 2 m v_n (e = 1), so |dv_t| = 2 mu v_n per sphere and its
// spin changes by 5 mu v_n / R (I = 2/5 m R^2). n pairs side by side, pair k spinning at
// w0 (1 + k/8): in a block of lanes the spins differ, the impulses do not.
constexpr double kSpinR = 0.1, kSpinVn = 0.2, kSpinW0 = 20.0, kSpinMu = 0.4, kSpinE = 70e9;

World spinning_pairs(int n) {
  World one = test::two_balls(kSpinR, 1e-7, 2700.0, kSpinE);
  one.materials.contact.friction = kSpinMu;
  one.particles.velocity[0] = {kSpinVn, 0, 0};
  one.particles.velocity[1] = {-kSpinVn, 0, 0};
  const double m_eff = 0.5 * one.particles.mass[0];
  const double omega = std::sqrt(deformability_kn(kSpinE, kSpinR, 2 * kSpinR) / m_eff);
  one.integration.fixed_dt = std::numbers::pi / omega / 4000.0;
  World w = test::copies(one, n, 10 * kSpinR);
  for (int k = 0; k < n; ++k) {
    const double w0 = kSpinW0 * (1.0 + 0.125 * k);
    w.particles.spin[2 * static_cast<size_t>(k)] = {0, -w0,
                                                    0};  // contact point of ball 0 (at +R x) moves along +z
    w.particles.spin[2 * k + 1] = {0, -w0, 0};           // contact point of ball 1 (at -R x) moves along -z
  }
  return w;
}

void check_spinning_pairs(World& w, int n) {
  run_impact(w, [&] { return w.contacts.size() ? w.contacts.normal_force[0] : 0.0; });
  // Same tolerance argument as the plane test: 0.1 %.
  for (int k = 0; k < n; ++k) {
    CAPTURE(k);
    const double w0 = kSpinW0 * (1.0 + 0.125 * k);
    const auto& P = w.particles;
    CHECK(P.velocity[2 * static_cast<size_t>(k)].x == Approx(-kSpinVn).epsilon(1e-3));
    CHECK(P.velocity[2 * static_cast<size_t>(k)].z == Approx(-2 * kSpinMu * kSpinVn).epsilon(1e-3));
    CHECK(P.velocity[2 * k + 1].z == Approx(2 * kSpinMu * kSpinVn).epsilon(1e-3));
    CHECK(P.spin[2 * static_cast<size_t>(k)].y == Approx(-w0 + 5 * kSpinMu * kSpinVn / kSpinR).epsilon(1e-3));
    CHECK(P.spin[2 * k + 1].y == Approx(-w0 + 5 * kSpinMu * kSpinVn / kSpinR).epsilon(1e-3));
  }
}

TEST_CASE("two spinning spheres in gross sliding", "[analytic][contact][chung-ooi]") {
  World w = spinning_pairs(1);  // one row: the scalar row
  check_spinning_pairs(w, 1);
}

TEST_CASE("spinning spheres in gross sliding in the lanes of every SIMD target",
          "[analytic][contact][chung-ooi][lanes]") {
  test::on_each_lane_target([] {
    World w = spinning_pairs(test::kBlockPairs);
    World started = w;
    step(started);  // the first step builds the eight rows: the lanes take them
    CHECK(test::lanes_take_all_rows(started));
    check_spinning_pairs(w, test::kBlockPairs);
  });
}
