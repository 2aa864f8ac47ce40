// test_timestep.cpp: the critical-timestep estimate (bpm-physics.md 5.2) for two touching
// balls, against the closed forms dt = f min(sqrt(m / max(kn, ks)), sqrt(I / (ks R^2))), and
// the frictionless case, whose shear spring carries no force and so leaves dt = f sqrt(m / kn);
// then the frictionless dt is shown stable: a squeezed frictionless pair oscillating at it keeps
// its amplitude; and an undamped bonded lattice stays bounded at the estimate.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "kernels/systems.hpp"
#include "scenes/box_specimen.hpp"

using namespace gf;

namespace {

World touching_pair(double friction) {
  const double R = 0.25e-3;
  World w;
  w.materials.contact.friction = friction;
  w.add_particle({0, 0, 0}, R);
  w.add_particle({2.0 * R - 1e-7, 0, 0}, R);
  update_neighbours(w);
  return w;
}

}  // namespace

TEST_CASE("the timestep estimate matches the closed forms with and without friction",
          "[analytic][timestep]") {
  for (double mu : {0.5, 0.0}) {
    const World w = touching_pair(mu);
    REQUIRE(w.contacts.size() == 1);
    const double m = w.particles.mass[0], I = w.particles.inertia[0], R = w.particles.radius[0];
    const double kn = w.contacts.kn[0], ks = w.contacts.ks[0];
    const double f = w.integration.safety_factor;
    const double expected = mu > 0.0
                                ? f * std::min(std::sqrt(m / std::max(kn, ks)), std::sqrt(I / (ks * R * R)))
                                : f * std::sqrt(m / kn);
    INFO("mu " << mu);
    CHECK(estimate_timestep(w) == Approx(expected).epsilon(1e-12));
  }
  // with friction the rotational limit governs (I = 0.4 m R^2, ks = kn / 1.175 < kn)
  CHECK(estimate_timestep(touching_pair(0.0)) > 1.4 * estimate_timestep(touching_pair(0.5)));
}

TEST_CASE("a frictionless pair integrated at the estimate stays bounded", "[analytic][timestep]") {
  // Two balls held at overlap delta0 by opposite applied forces F = kn delta0 (equilibrium, the
  // contact force computed before the first step) and set moving apart at +-v, no damping: the
  // overlap oscillates about delta0 with omega = sqrt(2 kn / m), amplitude 2 v / omega, and
  // omega dt = 0.8 sqrt(2) = 1.13 < 2 (the leapfrog limit). The leapfrog conserves a shadow
  // energy, so over 20,000 steps (~3,600 periods) the amplitude must not grow, and the balls
  // never separate.
  World w = touching_pair(0.0);
  w.integration.local_damping = 0.0;
  const double kn = w.contacts.kn[0], m = w.particles.mass[0];
  const double sum_r = 2.0 * w.particles.radius[0];
  const double delta0 = sum_r - norm(w.particles.position[1] - w.particles.position[0]);
  const double omega = std::sqrt(2.0 * kn / m), v = 0.1 * delta0 * omega;  // amplitude 0.2 delta0
  w.particles.applied_force[0] = {kn * delta0, 0, 0};
  w.particles.applied_force[1] = {-kn * delta0, 0, 0};
  w.particles.velocity[0] = {-v, 0, 0};
  w.particles.velocity[1] = {v, 0, 0};
  compute_pair_forces(w);
  gather_forces(w);
  w.integration.fixed_dt = estimate_timestep(w);
  double first = 0.0, late = 0.0, lowest = 1.0;
  for (int k = 0; k < 20000; ++k) {
    step(w);
    const double swing = std::fabs(sum_r - norm(w.particles.position[1] - w.particles.position[0]) - delta0);
    double& peak = k < 2000 ? first : late;
    peak = std::max(peak, swing);
    lowest = std::min(lowest, sum_r - norm(w.particles.position[1] - w.particles.position[0]));
  }
  INFO("amplitude " << first << " then " << late << ", exact " << 2.0 * v / omega);
  CHECK(first == Approx(2.0 * v / omega).epsilon(0.5));  // leapfrog distortion O((omega dt)^2 / 4)
  CHECK(late <= 1.01 * first);
  CHECK(lowest > 0.0);
}

namespace {

// Largest ball speed of an undamped bonded 4x4x4 lattice between its (still) platens, started
// with random velocities of 1e-4 m/s, after `steps` steps at `factor` times the estimate.
double bonded_lattice_speed(double factor, int steps) {
  BoxSpecimenSettings s;
  s.nx = s.ny = s.nz = 4;
  World w;
  build_box_specimen(w, s);
  w.integration.local_damping = 0.0;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1e-4, 1e-4);
  for (Vec3& v : w.particles.velocity) v = {u(rng), u(rng), u(rng)};
  for (Vec3& o : w.particles.spin) o = {u(rng) / s.radius, u(rng) / s.radius, u(rng) / s.radius};
  update_neighbours(w);
  w.integration.fixed_dt = factor * estimate_timestep(w);
  double fastest = 0.0;
  for (int k = 0; k < steps; ++k) {
    step(w);
    for (const Vec3& v : w.particles.velocity) fastest = std::max(fastest, norm(v));
  }
  return fastest;
}

}  // namespace

TEST_CASE("a bonded packing integrated at the estimate stays bounded", "[analytic][timestep]") {
  // Bonds add kn_bar A and ks_bar A to the contact springs and a rotational stiffness; the
  // estimate must count them (a two-ball test without bonds cannot see that). Undamped, the
  // leapfrog at a stable dt keeps a shadow energy: no ball moves faster than the initial kinetic
  // energy allows (at most sqrt(3) 1e-4 m/s per ball plus spin worth 0.4 of it: all 64 balls'
  // energy in one ball gives 8 sqrt(1.4) = 9.5 times that speed; the bound is 16). An unstable
  // step grows the top modes by a factor per step, beyond any bound in 3000 steps. (Measured:
  // twice the estimate is still stable for this lattice, so the estimate's margin here is at
  // least 2; the two-ball tests above are the ones that pin it.)
  const double start = std::sqrt(3.0) * 1e-4;
  const double stable = bonded_lattice_speed(1.0, 3000);
  INFO("fastest ball " << stable << " m/s");
  CHECK(stable < 16.0 * start);
  // The paper scene's factor 0.95 (README "Fewer steps") is 0.95 / 0.8 times the default's step.
  CHECK(bonded_lattice_speed(0.95 / 0.8, 3000) < 16.0 * start);
}
