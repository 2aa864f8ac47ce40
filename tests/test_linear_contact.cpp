// test_linear_contact.cpp: the linear contact law against closed-form answers: undamped normal
// impact (ball-ball and ball-wall, Chung & Ooi tests 1 and 2 with a linear spring), restitution
// with local damping, and Coulomb slip (ball-wall, and ball-ball row by row and in the lanes of
// every SIMD target).
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "kernels/contact_stiffness.hpp"
#include "kernels/linear_contact.hpp"
#include "lane_targets.hpp"
#include "worlds.hpp"

using namespace gf;

namespace {

struct ImpactRecord {
  double duration = 0.0, max_force = 0.0, v_after = 0.0;
};

// Steps until the contact has opened again; records the time with a compressive force.
ImpactRecord impact(World& w, bool wall, uint64_t max_steps) {
  ImpactRecord r;
  bool touched = false;
  for (uint64_t k = 0; k < max_steps; ++k) {
    step(w);
    const double fn = wall ? (w.wall_contacts.size() ? w.wall_contacts.normal_force[0] : 0.0)
                           : (w.contacts.size() ? w.contacts.normal_force[0] : 0.0);
    if (fn > 0.0) {
      touched = true;
      r.duration += w.clock.dt;
      r.max_force = std::max(r.max_force, fn);
    } else if (touched) {
      break;
    }
  }
  r.v_after = wall ? w.particles.velocity[0].z : w.particles.velocity[1].x - w.particles.velocity[0].x;
  return r;
}

// Ball-pair Coulomb slip: two kinematic balls pressed together along x by a fixed overlap d0,
// ball 1 spinning at omega about an axis a in the contact plane. Its surface slides past ball
// 2's at the contact point x_c (|x_c - x1| = R - d0/2) at v = omega (R - d0/2) along a x n,
// while the centres, the normal and the overlap stay put and the mean spin about n is zero.
// So Fs = ks v t along a x n until ks v t reaches mu kn d0, then |Fs| = mu Fn.
// Pair k of n spins at omega (1 + k/4) about an axis turned by 40 k degrees about x: in a block
// of lanes each pair slides its own way and starts to slip at its own step.
constexpr double kSlipR = 1e-3, kSlipE = 1e8, kSlipD0 = 1e-6, kSlipOmega = 1.0, kSlipMu = 0.3;

World pressed_pairs(int n) {
  World one = test::two_balls(kSlipR, -kSlipD0, 2000.0, kSlipE);
  one.materials.contact.friction = kSlipMu;
  one.particles.flags[0] |= kParticleFixed;
  one.particles.flags[1] |= kParticleFixed;
  one.integration.fixed_dt = 1e-5;
  World w = test::copies(one, n, 10 * kSlipR);
  for (int k = 0; k < n; ++k) {
    const double turn = 40.0 * k * std::numbers::pi / 180.0;
    const Vec3 axis{0.0, std::cos(turn), std::sin(turn)};
    w.particles.spin[2 * static_cast<size_t>(k)] = (kSlipOmega * (1.0 + 0.25 * k)) * axis;
  }
  return w;
}

// in_lanes: the rows must go through the lanes at every step.
void check_coulomb_slip(World& w, int n, bool in_lanes) {
  const double kn = deformability_kn(kSlipE, kSlipR, 2 * kSlipR);
  const double ks = kn / w.materials.contact.stiffness_ratio;
  const double fn = kn * kSlipD0, dt = w.integration.fixed_dt;
  std::vector<bool> slipped(n, false);
  for (int step_k = 1; step_k <= 400; ++step_k) {
    step(w);
    REQUIRE(w.contacts.size() == static_cast<size_t>(n));
    if (in_lanes) CHECK(test::lanes_take_all_rows(w));
    for (int k = 0; k < n; ++k) {
      CAPTURE(k, step_k);
      REQUIRE(w.contacts.i[k] == static_cast<uint32_t>(2 * k));
      const Vec3 w1 = w.particles.spin[2 * static_cast<size_t>(k)];
      const Vec3 slide = (1.0 / norm(w1)) * cross(w1, Vec3{1, 0, 0});  // a x n
      const double v = norm(w1) * (kSlipR - 0.5 * kSlipD0);
      const Vec3 fs = w.contacts.shear_force[k];
      const double elastic = ks * v * dt * step_k;
      // The overlap is 2R - (2R - d0) of lengths known to an ulp (~2e-19 m) against d0 = 1e-6 m.
      CHECK(w.contacts.normal_force[k] == Approx(fn).epsilon(1e-12));
      if (elastic < kSlipMu * fn) {
        // step_k equal increments, each rounded: relative error ~ step_k 1e-16.
        CHECK(norm(fs) == Approx(elastic).epsilon(1e-9));  // sticking: spring only
      } else {
        slipped[k] = true;
        CHECK(norm(fs) == Approx(kSlipMu * fn).epsilon(1e-12));  // sliding: on the Coulomb limit
      }
      // Ball 2 is dragged along ball 1's surface motion, and ball 1 held back against it.
      CHECK(dot(fs, slide) == Approx(norm(fs)).epsilon(1e-12));
      CHECK(dot(w.particles.force[2 * static_cast<size_t>(k)], slide) == Approx(-norm(fs)).epsilon(1e-12));
    }
  }
  for (int k = 0; k < n; ++k) CHECK(slipped[k]);
}

}  // namespace

TEST_CASE("undamped ball-ball normal impact: duration, overlap, energy", "[analytic][contact]") {
  // Chung & Ooi (2011) test 1 geometry (glass, R = 10 mm, 10 m/s each) with a linear spring
  // kn = pi E* R / 2 (eq. 1.1, equal balls): T = pi sqrt(m_eff/kn), delta = v sqrt(m_eff/kn).
  const double R = 0.010, rho = 2800.0, E = 48e9, v = 10.0;
  World w = test::two_balls(R, 1e-6, rho, E);
  w.particles.velocity[0] = {v, 0, 0};
  w.particles.velocity[1] = {-v, 0, 0};
  const double m_eff = 0.5 * w.particles.mass[0];
  const double kn = deformability_kn(E, R, 2 * R);
  const double omega = std::sqrt(kn / m_eff);
  w.integration.fixed_dt = std::numbers::pi / omega / 2000.0;  // 2000 steps per contact
  const double e0 = w.particles.mass[0] * v * v;
  const ImpactRecord r = impact(w, false, 100000);
  // Leapfrog resolves the half-period to one step, dt/T = 1/2000: tolerance 2 steps = 0.1 %.
  CHECK(r.duration == Approx(std::numbers::pi / omega).epsilon(1e-3));
  // Peak overlap is sampled at steps: error O((omega dt)^2) ~ 2.5e-6; allow 1e-4.
  CHECK(r.max_force / kn == Approx(2 * v / omega).epsilon(1e-4));
  // Energy after separation: symplectic scheme, O((omega dt)^2) error; allow 1e-4.
  const double e1 =
      0.5 * w.particles.mass[0] * (norm2(w.particles.velocity[0]) + norm2(w.particles.velocity[1]));
  CHECK(e1 == Approx(e0).epsilon(1e-4));
  CHECK(r.v_after == Approx(2 * v).epsilon(1e-4));  // elastic: relative velocity reverses
}

TEST_CASE("undamped ball-wall normal impact: duration and overlap", "[analytic][contact][wall]") {
  // Chung & Ooi test 2 geometry (Al alloy, R = 0.1 m, 0.2 m/s); ball-facet kn = pi E* R
  // (L = R_ball): T = pi sqrt(m/kn), delta = v sqrt(m/kn).
  const double R = 0.10, rho = 2699.0, E = 70e9, v = 0.2;
  World w = test::ball_on_floor(R, 1e-7, rho, E);
  w.particles.velocity[0] = {0, 0, -v};
  const double m = w.particles.mass[0];
  const double kn = deformability_kn(E, R, R);
  const double omega = std::sqrt(kn / m);
  w.integration.fixed_dt = std::numbers::pi / omega / 2000.0;
  const ImpactRecord r = impact(w, true, 100000);
  CHECK(r.duration == Approx(std::numbers::pi / omega).epsilon(1e-3));  // as above
  CHECK(r.max_force / kn == Approx(v / omega).epsilon(1e-4));
  CHECK(r.v_after == Approx(v).epsilon(1e-4));
  CHECK(w.walls.force[0].z == 0.0);  // contact open after the bounce
}

TEST_CASE("local damping gives restitution sqrt((1-a)/(1+a))", "[analytic][contact][damping]") {
  // With PFC local damping the spring force is scaled by (1+a) while the ball approaches
  // (F.v < 0) and by (1-a) while it rebounds, so energy balance gives
  // e = sqrt((1-a)/(1+a)) exactly for a linear spring. Leapfrog error at 2000 steps per contact
  // (the sign switch is resolved to one step) is below 0.2 %; tolerance 0.5 %.
  for (double alpha : {0.1, 0.3, 0.7}) {
    const double R = 2.5e-3, E = 380e9, v = 3.9;  // Chung & Ooi test 3 (aluminium oxide)
    World w = test::ball_on_floor(R, 1e-8, 4000.0, E);
    w.integration.local_damping = alpha;
    w.particles.velocity[0] = {0, 0, -v};
    const double omega = std::sqrt(deformability_kn(E, R, R) / w.particles.mass[0]);
    w.integration.fixed_dt = std::numbers::pi / omega / 2000.0;
    const ImpactRecord r = impact(w, true, 100000);
    CAPTURE(alpha);
    CHECK(r.v_after / v == Approx(std::sqrt((1 - alpha) / (1 + alpha))).epsilon(5e-3));
  }
}

TEST_CASE("Coulomb slip starts exactly when |Fs| reaches mu Fn", "[analytic][contact][friction]") {
  // A kinematic ball pressed into a floor by a fixed overlap d0 and moved tangentially at v:
  // Fs = ks v t until ks v t = mu kn d0, then |Fs| = mu Fn. Same law for a ball pair.
  const double R = 1e-3, E = 1e8, d0 = 1e-6, v = 1e-3, mu = 0.3;
  World w = test::ball_on_floor(R, -d0, 2000.0, E);
  w.walls.friction[0] = mu;
  w.particles.flags[0] |= kParticleFixed;
  w.particles.velocity[0] = {v, 0, 0};
  w.integration.fixed_dt = 1e-5;
  const double kn = deformability_kn(E, R, R), ks = kn / w.materials.wall.stiffness_ratio;
  const double fn = kn * d0, dt = w.integration.fixed_dt;
  bool slipped = false;
  for (int k = 1; k <= 400; ++k) {
    step(w);
    const Vec3 fs = w.wall_contacts.shear_force[0];
    const double elastic = ks * v * dt * k;
    CHECK(w.wall_contacts.normal_force[0] == Approx(fn).epsilon(1e-12));
    if (elastic < mu * fn) {
      CHECK(norm(fs) == Approx(elastic).epsilon(1e-9));  // sticking: spring only
      CHECK(fs.x > 0.0);                                 // wall is dragged along +x by the ball
    } else {
      slipped = true;
      CHECK(norm(fs) == Approx(mu * fn).epsilon(1e-12));  // sliding: on the Coulomb limit
    }
    // The ball receives the opposite force: friction opposes its motion.
    CHECK(w.particles.force[0].x == Approx(-fs.x).epsilon(1e-12));
  }
  CHECK(slipped);
}

TEST_CASE("ball-pair Coulomb slip starts exactly when |Fs| reaches mu Fn", "[analytic][contact][friction]") {
  World w = pressed_pairs(1);  // one row: the scalar row
  check_coulomb_slip(w, 1, false);
}

TEST_CASE("ball-pair Coulomb slip in the lanes of every SIMD target",
          "[analytic][contact][friction][lanes]") {
  test::on_each_lane_target([] {
    World w = pressed_pairs(test::kBlockPairs);
    check_coulomb_slip(w, test::kBlockPairs, true);
  });
}

TEST_CASE("ball-ball and ball-wall use the same stiffness formula", "[unit][contact]") {
  // eq. 1.1: ball-ball kn = pi E* min(R)^2/(R1+R2); ball-facet kn = pi E* R (twice equal balls).
  const double E = 424e6, R = 0.25e-3;
  CHECK(deformability_kn(E, R, 2 * R) == Approx(1.665e5).epsilon(1e-3));  // table 1.4
  CHECK(deformability_kn(E, R, R) == Approx(3.330e5).epsilon(1e-3));
  CHECK(deformability_kn(E, 0.2e-3, 0.5e-3) == Approx(1.066e5).epsilon(1e-3));
}
