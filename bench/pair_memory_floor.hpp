// pair_memory_floor.hpp: the memory floor of the pair system for a world's layout. A pass moves
// the bytes compute_pair_forces() moves in the common case (linear contacts, bonded rows with
// their bond), column by column, in the same order and with the same index pattern, but with
// almost no arithmetic: per row it reads the two balls' x, v, w and R, the contact's constants
// and the bond's constants, updates the contact and bond history columns in place and writes
// the row's force-store slot. The history and slot columns are the pass's own copies, so the
// world is not changed. The time of a pass is what the pair kernel would take if its arithmetic
// were free.
#pragma once
#include <vector>

#include "ecs/world.hpp"

namespace gf::bench {

class PairMemoryFloor {
 public:
  explicit PairMemoryFloor(const World& w)
      : c_shear_(w.contacts.shear_force),
        c_normal_(w.contacts.normal),
        c_force_(w.contacts.normal_force),
        b_force_(w.bonds.normal_force),
        b_shear_(w.bonds.shear_force),
        b_twist_(w.bonds.twist_moment),
        b_bend_(w.bonds.bend_moment),
        s_force_(w.store.force),
        s_torque1_(w.store.torque1),
        s_torque2_(w.store.torque2) {}

  // One pass; returns a sum of what it read, so that no read can be dropped.
  double pass(const World& w) {
    const auto& P = w.particles;
    const auto& C = w.contacts;
    const auto& B = w.bonds;
    const auto& bond_of = w.neighbours.contact_bond;
    const Vec3 e{1e-30, 1e-30, 1e-30};
    double sum = 0.0;
    for (size_t c = 0; c < C.size(); ++c) {
      const uint32_t a = C.i[c], b = C.j[c], k = bond_of[c];
      sum += P.position[a].x + P.position[b].x + P.velocity[a].x + P.velocity[b].x + P.spin[a].x +
             P.spin[b].x + P.radius[a] + P.radius[b];
      sum += static_cast<double>(C.law[c]) + C.kn[c] + C.ks[c] + C.ref_gap[c];
      c_shear_[c] += e;
      c_normal_[c] += e;
      c_force_[c] = sum;
      s_force_[c] = s_torque1_[c] = s_torque2_[c] = e;
      if (k == kNoBond) continue;
      const BondStrength<double> strength = bond_strength(B, w.materials.bond, k);
      sum += static_cast<double>(B.state[k]) + B.radius[k] + B.rest_length[k] + strength.tensile +
             strength.cohesion;
      b_force_[k] = sum;
      b_shear_[k] += e;
      b_twist_[k] += 1e-30;
      b_bend_[k] += e;  // (its normal is the row's: kernels/bond_normal.hpp)
    }
    return sum;
  }

 private:
  std::vector<Vec3> c_shear_, c_normal_;
  std::vector<double> c_force_, b_force_;
  std::vector<Vec3> b_shear_;
  std::vector<double> b_twist_;
  std::vector<Vec3> b_bend_, s_force_, s_torque1_, s_torque2_;
};

}  // namespace gf::bench
