// pair_forces.cpp: the ball-ball system. One work item per candidate pair (contact row): its
// frame is built once, then its contact law (kernels/law_table.hpp) and, if the pair is bonded,
// its parallel bond (kernels/bond_update.hpp) read it. The pair writes one slot: the force on
// body 2, F = F_contact + F_bond, and the torques T1 = -(xc - x1) x F - M_bond and
// T2 = (xc - x2) x F + M_bond (both laws act at the same contact point). Bonds whose pair is not
// a candidate contact (stretched beyond the skin) follow in a second loop, each in its own slot.
// A bond that breaks writes zero force from this step on; its last forces stay in its row until
// record_cracks() has catalogued them.
#include <atomic>

#include <tbb/parallel_for.h>

#include "kernels/bond_update.hpp"
#include "kernels/law_table.hpp"
#include "kernels/systems.hpp"

namespace gf {
namespace {

// A linear contact that is not touching (overlap g_r - g <= 0) carries no force and forgets its
// shear history (eq. 1.2 step 3); only the normal is kept. This is exactly what the law returns
// for it, written without the relative motion and the history rotation, which it does not use.
inline void write_inactive_linear(ContactTable& C, size_t c, const Vec3& n) {
  C.shear_force[c] = Vec3{};
  C.normal[c] = n;
  C.normal_force[c] = 0.0;
}

// Intact bond row b of pair frame f (pair_motion done): adds its force and moment on body 2 to
// F and M, or, if it breaks now, sets its state and adds nothing. Returns 1 if it broke.
[[gnu::always_inline]] inline uint32_t add_bond(World& world, size_t b, const PairFrame& f,
                                                uint32_t p1, uint32_t p2, Vec3& F, Vec3& M) {
  auto& B = world.bonds;
  const BondLoad L = update_bond(B, b, f, world.particles.spin[p1], world.particles.spin[p2],
                                 world.clock.dt);
  if (L.mode != BondState::Intact) {
    B.state[b] = L.mode;
    B.broke_step[b] = world.clock.step;
    return 1;
  }
  F += L.force;
  M += L.moment;
  return 0;
}

// Slot of a pair or lone bond: force F on body 2 and moment M on body 2, acting at x_c.
inline void write_slot(ForceStore& S, size_t slot, const PairFrame& f, const Vec3& F, const Vec3& M) {
  S.set(slot, F, cross(f.point - f.x1, -F) - M,  // T1 += -(xc - x1) x F - M
        cross(f.point - f.x2, F) + M);            // T2 += (xc - x2) x F + M
}

}  // namespace

uint32_t compute_pair_forces(World& world) {
  const auto& P = world.particles;
  auto& C = world.contacts;
  const auto& B = world.bonds;
  auto& S = world.store;
  const auto& contact_bond = world.neighbours.contact_bond;
  const auto& lone_bonds = world.neighbours.lone_bonds;
  const double dt = world.clock.dt;
  std::atomic<uint32_t> broken{0};
  tbb::parallel_for(tbb::blocked_range<size_t>(0, C.size(), 1024), [&](const auto& range) {
    uint32_t broken_here = 0;
    for (size_t c = range.begin(); c != range.end(); ++c) {
      const uint32_t a = C.i[c], b = C.j[c];
      const uint32_t bond = contact_bond[c];
      const bool bonded = bond != kNoBond && B.state[bond] == BondState::Intact;
      PairFrame f = pair_geometry(P, a, b);
      const bool touching = C.law[c] != ContactLaw::Linear || !(C.ref_gap[c] - f.gap <= 0.0);
      if (!touching) write_inactive_linear(C, c, f.normal);  // eq. 1.2 step 3: Fn = Fs = 0
      if (!touching && !bonded) {
        S.clear(S.pair_begin + c);
        continue;
      }
      pair_motion(P, a, b, dt, f);
      Vec3 F, M;
      if (touching) F = apply_contact_law(C, c, f, world.joints);
      if (bonded) broken_here += add_bond(world, bond, f, a, b, F, M);
      write_slot(S, S.pair_begin + c, f, F, M);
    }
    if (broken_here) broken.fetch_add(broken_here, std::memory_order_relaxed);
  });
  tbb::parallel_for(tbb::blocked_range<size_t>(0, lone_bonds.size(), 256), [&](const auto& range) {
    uint32_t broken_here = 0;
    for (size_t k = range.begin(); k != range.end(); ++k) {
      const uint32_t bond = lone_bonds[k];
      const size_t slot = S.lone_bond_begin + k;
      if (B.state[bond] != BondState::Intact) {
        S.clear(slot);
        continue;
      }
      const uint32_t a = B.i[bond], b = B.j[bond];
      PairFrame f = pair_geometry(P, a, b);
      pair_motion(P, a, b, dt, f);
      Vec3 F, M;
      broken_here += add_bond(world, bond, f, a, b, F, M);
      write_slot(S, slot, f, F, M);
    }
    if (broken_here) broken.fetch_add(broken_here, std::memory_order_relaxed);
  });
  world.bonds_broken_this_step = broken.load();
  return world.bonds_broken_this_step;
}

}  // namespace gf
