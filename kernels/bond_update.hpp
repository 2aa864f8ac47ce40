// bond_update.hpp: one step of an intact parallel bond (bpm-physics.md sections 2.3-2.5) from
// its pair's frame: rotate the stored shear force and bending moment into the current contact
// plane, add the increments, evaluate the peak stresses and check failure (tension first, then
// shear). Writes the bond's force and moment history and returns its load and its failure mode.
// Its normal history is the caller's to read and keep (kernels/bond_normal.hpp).
#pragma once
#include <cstdint>

#include "ecs/bonds.hpp"
#include "kernels/pair_frame.hpp"
#include "kernels/parallel_bond.hpp"

namespace gf {

struct BondLoad {
  Vec3 force;          // F_bar on body 2, N
  Vec3 moment;         // M_bar on body 2, N m
  BondState mode;      // Intact, or the mode in which it broke this step
};

// n_old: the bond's normal of the last step; w1, w2: the balls' spins (half step), for the
// relative rotation increment dt (w2 - w1).
[[gnu::always_inline]] inline BondLoad update_bond(BondTable& B, size_t b, const PairFrame& f,
                                                   const Vec3& n_old, const Vec3& w1,
                                                   const Vec3& w2, double dt) {
  const Vec3 n = f.normal;
  const Vec3 dtheta = dt * (w2 - w1);             // relative rotation increment
  const double dtheta_t = dot(dtheta, n);         // twist
  const Vec3 dtheta_b = dtheta - dtheta_t * n;    // bend
  const BondGeometry g = bond_section(B.radius[b]);
  const double A = g.area, I = g.inertia, J = g.polar;
  const double kn = B.kn[b], ks = B.ks[b];
  // eq. 2.3 in total form for the normal part: F_n = kn A (L0 - d) equals the sum of the
  // increments -kn A d_delta_n but, unlike it, does not drift under rigid rotation (the
  // half-step velocity against full-step positions opens a spinning bond by w^2 dt^2 d / 2
  // per step). Shear and moments are incremental in the rotated contact plane.
  const double fn = kn * A * (B.rest_length[b] - f.dist);
  const PlaneTurn turn = plane_turn(n_old, n);  // shared by the shear force and the moment
  const Vec3 fs = rotate_into_plane(B.shear_force[b], turn, n, f.spin) - ks * A * f.d_shear;
  const double mt = B.twist_moment[b] - ks * J * dtheta_t;
  const Vec3 mb = rotate_into_plane(B.bend_moment[b], turn, n, f.spin) - kn * I * dtheta_b;
  B.normal_force[b] = fn;
  B.shear_force[b] = fs;
  B.twist_moment[b] = mt;
  B.bend_moment[b] = mb;
  // eq. 2.4-2.5: peak stresses and failure
  const BondStresses s = bond_stresses(fn, fs, mt, mb, g, B.moment_factor[b]);
  const double tau_c = bond_shear_strength(B.cohesion[b], B.friction_angle[b], s.sigma_axial,
                                           B.tensile_strength[b]);
  return {fn * n + fs, mt * n + mb, bond_failure(s, B.tensile_strength[b], tau_c)};
}

}  // namespace gf
