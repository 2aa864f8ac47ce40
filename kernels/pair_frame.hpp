// pair_frame.hpp: the frame of a ball-ball pair at the current positions: centres, normal, gap,
// contact point and relative motion over the step. A bonded pair's contact law and parallel
// bond both read it, so the pair's geometry is evaluated once per step, not once per law.
// Conventions (bpm-physics.md section 0): n points from body 1 (row a) to body 2 (row b).
#pragma once
#include <cstdint>

#include "ecs/particles.hpp"
#include "kernels/contact_frame.hpp"

namespace gf {

struct PairFrame {
  Vec3 x1, x2;        // centres, m
  Vec3 branch;        // x2 - x1, m
  double dist;        // d = |x2 - x1|, m
  Vec3 normal;        // n = (x2 - x1) / d
  double gap;         // g = d - (R1 + R2), m
  Vec3 point;         // x_c midway through the overlap, m
  // relative motion (pair_motion):
  Vec3 d_delta;       // relative increment of body 2 w.r.t. body 1 at x_c, m
  Vec3 d_shear;       // its part in the contact plane, m
  SpinTurn spin;      // cosine and sine of the mean spin angle 0.5 dt (w1 + w2) . n, evaluated
                      // once for every rotated vector
};

// Centres, normal, gap and contact point x_c = x1 + (R1 + g/2) n.
inline PairFrame pair_geometry(const ParticleTable& P, uint32_t a, uint32_t b) {
  PairFrame f;
  f.x1 = P.position[a];
  f.x2 = P.position[b];
  const double R1 = P.radius[a], R2 = P.radius[b];
  f.branch = f.x2 - f.x1;
  f.dist = norm(f.branch);
  f.normal = (1.0 / f.dist) * f.branch;
  f.gap = f.dist - (R1 + R2);
  f.point = f.x1 + (R1 + 0.5 * f.gap) * f.normal;
  return f;
}

// Relative increment at x_c, its shear part and the mean spin about n (pitfalls 3, 5).
inline void pair_motion(const ParticleTable& P, uint32_t a, uint32_t b, double dt, PairFrame& f) {
  const Vec3 w1 = P.spin[a], w2 = P.spin[b];
  f.d_delta = relative_displacement(P.velocity[a], w1, f.x1, P.velocity[b], w2, f.x2, f.point, dt);
  f.d_shear = f.d_delta - dot(f.d_delta, f.normal) * f.normal;
  f.spin = spin_turn(0.5 * dt * dot(w1 + w2, f.normal));
}

}  // namespace gf
