// integrate.cpp: explicit central-difference (leapfrog / velocity-Verlet) integration with PFC
// local damping (bpm-physics.md eq. 5.1). Velocities live at half steps:
//   F_d,k = -alpha |F_k| sign(v_k);  v += (F + F_d)/m dt;  x += v dt   (and the same for spin).
// Spheres have a scalar inertia, so the gyroscopic term vanishes. Walls are velocity-controlled.
// step() integrates and measures in one pass: while a ball's new position is in registers, its
// squared displacement since the last neighbour build enters the Verlet check's maximum
// (kernels/displacement_max.hpp), the same value that max_displacement_since_build() would
// read back afterwards, without a second parallel loop over the positions.
#include <cmath>
#include <optional>
#include <vector>

#include "kernels/displacement_max.hpp"
#include "kernels/row_loops.hpp"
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

// Moves the balls and walls and advances the clock. With Measure, returns the largest squared
// displacement of a ball from `built` (its position at the last neighbour build; NaN if a
// position is not finite), else 0.
template <bool Measure>
double advance(World& world, const std::vector<Vec3>& built) {
  auto& P = world.particles;
  const double dt = world.clock.dt;
  const double alpha = world.integration.local_damping;
  const Vec3 g = world.integration.gravity;
  const double max2 = reduce_row_chunks(
      size_t{0}, P.size(), 2048, 0.0,
      [&](const auto& range, double m) {
        DisplacementMax task{m, m == m};
        for (size_t p = range.begin(); p != range.end(); ++p) {
          if (P.flags[p] & kParticleFixed) {
            P.position[p] += dt * P.velocity[p];
          } else {
            const Vec3 f = P.force[p] + P.applied_force[p] + P.mass[p] * g;
            P.velocity[p] += damped_increment(f, P.velocity[p], alpha, dt / P.mass[p]);
            P.spin[p] += damped_increment(P.torque[p], P.spin[p], alpha, dt / P.inertia[p]);
            P.position[p] += dt * P.velocity[p];
          }
          if constexpr (Measure) task.add(norm2(P.position[p] - built[p]));
        }
        return task.value();
      },
      DisplacementMax::join);
  auto& W = world.walls;
  for (size_t w = 0; w < W.size(); ++w) W.point[w] += dt * W.velocity[w];
  world.clock.time += dt;
  ++world.clock.step;
  return max2;
}

}  // namespace

void integrate(World& world) { advance<false>(world, {}); }

std::optional<double> integrate_measuring_displacement(World& world) {
  const auto& built = world.neighbours.position_at_build;
  if (built.size() != world.particles.size()) {  // no list to check against: it is rebuilt
    integrate(world);
    return std::nullopt;
  }
  return std::sqrt(advance<true>(world, built));
}

}  // namespace gf
