// pair_row.hpp: the scalar ball-ball pair kernel for one candidate pair (contact row): its frame
// is built once, then its contact law (kernels/law_table.hpp) and, if the pair is bonded, its
// parallel bond (kernels/bond_update.hpp) read it. The pair writes one slot: the force on body 2,
// F = F_contact + F_bond, and the torques T1 = -(xc - x1) x F - M_bond and
// T2 = (xc - x2) x F + M_bond (both laws act at the same contact point). The laws are the
// double instance of the text the block kernel (kernels/pair_lanes.cpp) runs in its lanes; the
// pair system (kernels/pair_forces.cpp) uses this row for the rows no block takes: smooth
// joints, bonds with a friction angle, spin angles above the polynomial bound, block tails.
// Rated: the bonds' strengths follow the rate law (kernels/bond_update.hpp); the callers pick
// the instance once per task, pair_row(world, c) once per row.
#pragma once
#include <cstdint>

#include "ecs/world.hpp"
#include "kernels/bond_normal.hpp"
#include "kernels/bond_update.hpp"
#include "kernels/law_table.hpp"

namespace gf {

// Adds bond b to world.bonds_broken_this_step; safe to call from the pair system's tasks at once
// (compute_pair_forces sorts the list after them).
void note_broken_bond(World& world, size_t b);

// A linear contact that is not touching (overlap g_r - g <= 0) carries no force and forgets its
// shear history (eq. 1.2 step 3); only the normal is kept. This is exactly what the law returns
// for it, written without the relative motion and the history rotation, which it does not use.
inline void write_inactive_linear(ContactTable& C, size_t c, const Vec3& n) {
  C.shear_force[c] = Vec3{};
  C.normal[c] = n;
  C.normal_force[c] = 0.0;
}

// Intact bond row b of pair frame f (pair_motion done), whose normal of the last step is n_old:
// adds its force and moment on body 2 to F and M, or, if it breaks now, sets its state, lists it
// (note_broken_bond) and adds nothing. Its own normal entry gets the new normal if keeps_own is
// set (kernels/bond_normal.hpp); else its row's normal is this step's, which is also the normal
// it broke with if it breaks (the crack catalogue reads it).
template <bool Rated>
[[gnu::always_inline]] inline void add_bond(World& world, size_t b, const PairFrame<double>& f,
                                            const Vec3& n_old, bool keeps_own, uint32_t p1, uint32_t p2,
                                            Vec3& F, Vec3& M) {
  auto& B = world.bonds;
  const BondMaterial& material = world.materials.bond;
  const BondStep<double> s = update_bond<Rated>(
      bond_input(B, b), f, plane_turn(n_old, f.normal), world.particles.spin[p1], world.particles.spin[p2],
      world.clock.dt, material, [&] { return bond_strength(B, material, b); });
  write_history(B, b, s);
  const BondState mode = failure_mode(s.failure);
  const bool broke = mode != BondState::Intact;
  if (keeps_own) own_normal(B, b) = f.normal;
  if (broke) {
    B.state[b] = mode;
    note_broken_bond(world, b);
    return;
  }
  F += s.force;
  M += s.moment;
}

// Slot of a pair or lone bond: force F on body 2 and moment M on body 2, acting at x_c.
inline void write_slot(ForceStore& S, size_t slot, const PairFrame<double>& f, const Vec3& F, const Vec3& M) {
  S.set(slot, F, torque_on_1(f, F, M), torque_on_2(f, F, M));
}

// Contact row c (a bond that breaks is listed: note_broken_bond).
template <bool Rated>
[[gnu::always_inline]] inline void pair_row(World& world, size_t c) {
  const auto& P = world.particles;
  auto& C = world.contacts;
  const auto& B = world.bonds;
  auto& S = world.store;
  const uint32_t a = C.i[c], b = C.j[c];
  const uint32_t bond = world.neighbours.contact_bond[c];
  const bool bonded = bond != kNoBond && B.state[bond] == BondState::Intact;
  const bool normal_shared = bonded && normal_in_row(C, B, c, bond);
  const Vec3 row_normal_old = C.normal[c];  // read before the contact law writes this step's
  PairFrame<double> f = pair_geometry(P, a, b);
  const bool touching = C.law[c] != ContactLaw::Linear || !(C.ref_gap[c] - f.gap <= 0.0);
  if (!touching) write_inactive_linear(C, c, f.normal);  // eq. 1.2 step 3: Fn = Fs = 0
  if (!touching && !bonded) {
    S.clear(S.pair_begin + c);
    return;
  }
  pair_motion(P, a, b, world.clock.dt, f);
  Vec3 F, M;
  if (touching) F = apply_contact_law(C, c, f, world.materials.contact, world.joints);
  if (bonded)
    add_bond<Rated>(world, bond, f, normal_shared ? row_normal_old : own_normal(B, bond), !normal_shared, a,
                    b, F, M);
  write_slot(S, S.pair_begin + c, f, F, M);
}

inline void pair_row(World& world, size_t c) {
  if (rate_law_on(world.materials.bond.rate))
    pair_row<true>(world, c);
  else
    pair_row<false>(world, c);
}

}  // namespace gf
