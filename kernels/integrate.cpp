// integrate.cpp: explicit central-difference (leapfrog / velocity-Verlet) integration with PFC
// local damping (bpm-physics.md eq. 5.1). Velocities live at half steps:
//   F_d,k = -alpha |F_k| sign(v_k);  v += (F + F_d)/m dt;  x += v dt   (and the same for spin).
// Spheres have a scalar inertia, so the gyroscopic term vanishes. Walls are velocity-controlled.
#include <tbb/parallel_for.h>

#include "kernels/systems.hpp"

namespace gf {
namespace {

// +1, -1 or 0 (also for NaN), from two comparisons: no branch on the sign of a velocity, which
// is random from particle to particle.
inline double sign(double v) { return static_cast<double>((v > 0.0) - (v < 0.0)); }

// One DOF per component: damped acceleration times dt (eq. 5.1).
inline Vec3 damped_increment(const Vec3& f, const Vec3& v, double alpha, double dt_over_m) {
  return {(f.x - alpha * std::fabs(f.x) * sign(v.x)) * dt_over_m,
          (f.y - alpha * std::fabs(f.y) * sign(v.y)) * dt_over_m,
          (f.z - alpha * std::fabs(f.z) * sign(v.z)) * dt_over_m};
}

}  // namespace

void integrate(World& world) {
  auto& P = world.particles;
  const double dt = world.clock.dt;
  const double alpha = world.integration.local_damping;
  const Vec3 g = world.integration.gravity;
  tbb::parallel_for(tbb::blocked_range<size_t>(0, P.size(), 2048), [&](const auto& range) {
    for (size_t p = range.begin(); p != range.end(); ++p) {
      if (P.flags[p] & kParticleFixed) {
        P.position[p] += dt * P.velocity[p];
        continue;
      }
      const Vec3 f = P.force[p] + P.applied_force[p] + P.mass[p] * g;
      P.velocity[p] += damped_increment(f, P.velocity[p], alpha, dt / P.mass[p]);
      P.spin[p] += damped_increment(P.torque[p], P.spin[p], alpha, dt / P.inertia[p]);
      P.position[p] += dt * P.velocity[p];
    }
  });
  auto& W = world.walls;
  for (size_t w = 0; w < W.size(); ++w) W.point[w] += dt * W.velocity[w];
  world.clock.time += dt;
  ++world.clock.step;
}

}  // namespace gf
