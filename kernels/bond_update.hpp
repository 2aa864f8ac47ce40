// bond_update.hpp: one step of an intact parallel bond (bpm-physics.md sections 2.3-2.5) from
// its pair's frame: rotate the stored shear force and bending moment into the current contact
// plane, add the increments, evaluate the peak stresses and check failure (tension first, then
// shear). Written once over the number type (kernels/real.hpp): the scalar row reads and writes
// one bond's columns (bond_input, write_history below), the block kernel a lane's each.
// Its normal history is the caller's to read and keep (kernels/bond_normal.hpp). The stiffnesses,
// friction angle and moment factor are the material's (World::materials.bond), the stiffnesses
// from the frame's L = R1 + R2 (bond_stiffness, kernels/parallel_bond.hpp).
// Rated (a template flag, chosen once per task by the callers from World::materials.bond.rate):
// the strengths of the step are the bond's times the rate law's factor at the bond's own
// loading rate (kernels/parallel_bond.hpp); without it the law text is the rate-independent one,
// instruction for instruction.
#pragma once
#include <cstddef>

#include "ecs/bonds.hpp"
#include "kernels/pair_frame.hpp"
#include "kernels/parallel_bond.hpp"

namespace gf {

// A bond's columns as its step reads them (its strengths apart: update_bond's strength_of).
template <class R>
struct BondInput {
  R radius, rest_length;  // section radius (eq. 2.1), stress-free centre distance
  V3<R> shear_force;      // history of the last step
  R twist_moment;
  V3<R> bend_moment;
};

// Its new history, its load on body 2 and whether it broke.
template <class R>
struct BondStep {
  R normal_force;
  V3<R> shear_force;
  R twist_moment;
  V3<R> bend_moment;
  V3<R> force;   // F_bar on body 2, N
  V3<R> moment;  // M_bar on body 2, N m
  BondFailure<R> failure;
};

// Whether a rate law is set (the callers' choice of the Rated instance).
inline bool rate_law_on(const BondRateLaw& law) { return law.log_slope != 0.0; }

// The relative rotation increment dt (w2 - w1) of a step about the normal n (twist) and
// perpendicular to it (bend).
template <class R>
struct BondRotation {
  R twist;
  V3<R> bend;
};

template <class V>
[[gnu::always_inline]] inline BondRotation<Real<V>> bond_rotation(const V& w1, const V& w2, const V& n,
                                                                  double dt) {
  const V dtheta = dt * (w2 - w1);
  const Real<V> twist = dot(dtheta, n);
  return {twist, dtheta - twist * n};
}

// The rate law's factor of the strengths in the step of frame f (pair_motion done) and
// rotation r, for a bond of radius R_bar (kernels/parallel_bond.hpp): L = R1 + R2 is the
// frame's d - g.
template <class R>
[[gnu::always_inline]] inline R bond_rate_factor(const PairFrame<R>& f, const BondRotation<R>& r,
                                                 const R& radius, double dt, const BondRateLaw& law) {
  return rate_law_factor(bond_strain_rate(f.d_delta, f.normal, radius, r.bend, f.dist - f.gap, dt), law);
}

// turn: from the bond's normal of the last step to f.normal; w1, w2: the balls' spins (half
// step), for the relative rotation increment dt (w2 - w1); M: the bond material (its rate law
// read if Rated); strength_of(): the bond's strengths (BondStrength<R>: bond_strength(), ecs/
// bonds.hpp, or the lanes' reader of it), called where the failure test needs them, so that they
// are not held through the stresses.
template <bool Rated, class R, class StrengthOf>
[[gnu::always_inline]] inline BondStep<R> update_bond(const BondInput<R>& b, const PairFrame<R>& f,
                                                      const PlaneTurn<R>& turn, const V3<R>& w1,
                                                      const V3<R>& w2, double dt, const BondMaterial& M,
                                                      const StrengthOf& strength_of) {
  const V3<R> n = f.normal;
  const BondRotation<R> dtheta = bond_rotation(w1, w2, n, dt);  // relative rotation increment
  const BondGeometry<R> g = bond_section(b.radius);
  const R A = g.area, I = g.inertia, J = g.polar;
  const BondStiffness<R> k = bond_stiffness(M, f.sum_of_radii);
  BondStep<R> s;
  // eq. 2.3 in total form for the normal part: F_n = kn A (L0 - d) equals the sum of the
  // increments -kn A d_delta_n but, unlike it, does not drift under rigid rotation (the
  // half-step velocity against full-step positions opens a spinning bond by w^2 dt^2 d / 2
  // per step). Shear and moments are incremental in the rotated contact plane.
  s.normal_force = k.kn * A * (b.rest_length - f.dist);
  s.shear_force = rotate_into_plane(b.shear_force, turn, n, f.spin) - k.ks * A * f.d_shear;
  s.twist_moment = b.twist_moment - k.ks * J * dtheta.twist;
  s.bend_moment = rotate_into_plane(b.bend_moment, turn, n, f.spin) - k.kn * I * dtheta.bend;
  // eq. 2.4-2.5: peak stresses and failure, at the strengths of this step's loading rate
  const BondStresses<R> st =
      bond_stresses(s.normal_force, s.shear_force, s.twist_moment, s.bend_moment, g, R(M.moment_factor));
  const BondStrength<R> strength = strength_of();
  R sigma_c = strength.tensile, cohesion = strength.cohesion;
  if constexpr (Rated) {
    const R factor = bond_rate_factor(f, dtheta, b.radius, dt, M.rate);
    sigma_c = factor * sigma_c;
    cohesion = factor * cohesion;
  }
  const R tau_c = shear_strength(cohesion, R(tan_friction(M.friction_angle)), st.sigma_axial, sigma_c);
  s.failure = bond_failure(st, sigma_c, tau_c);
  s.force = s.normal_force * n + s.shear_force;
  s.moment = s.twist_moment * n + s.bend_moment;
  return s;
}

// The scalar row's reader and writer of bond row k.
inline BondInput<double> bond_input(const BondTable& B, size_t k) {
  return {B.radius[k], B.rest_length[k], B.shear_force[k], B.twist_moment[k], B.bend_moment[k]};
}

inline void write_history(BondTable& B, size_t k, const BondStep<double>& s) {
  B.normal_force[k] = s.normal_force;
  B.shear_force[k] = s.shear_force;
  B.twist_moment[k] = s.twist_moment;
  B.bend_moment[k] = s.bend_moment;
}

}  // namespace gf
