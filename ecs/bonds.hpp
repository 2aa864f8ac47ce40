// bonds.hpp: the parallel-bond table (PFC linearpbond, bpm-physics.md section 2).
// The strengths are the material's (World::materials.bond) unless the bonds have their own:
// optional columns (ecs/columns.hpp), present where strengths are scattered
// ([extensions.heterogeneity], a diagnosis's per-bond factors) or were installed from another
// material, so that per-bond strengths are a change of data, not of code. Every reader takes
// them through bond_strength() below, with or without the columns. The stiffnesses, friction
// angle and moment factor are one per material: the laws read them there, the stiffnesses
// through bond_stiffness() (kernels/parallel_bond.hpp). A bond keeps its row after breaking
// (state Tensile/Shear) so that bond indices stay valid for the life of a run; the bonds that
// broke in a step are listed in World::bonds_broken_this_step, not in a column. The normal
// history is a sparse column: only the bonds that have no linear contact row keep their own
// (kernels/bond_normal.hpp); the others keep it in their row.
#pragma once
#include <cstdint>
#include <vector>

#include "ecs/columns.hpp"
#include "ecs/materials.hpp"
#include "ecs/vec3.hpp"

namespace gf {

// PFC pb_state codes: 0 never bonded, 1 broken in tension, 2 broken in shear, 3 bonded.
enum class BondState : uint8_t { None = 0, Tensile = 1, Shear = 2, Intact = 3 };

struct BondTable {
  std::vector<uint32_t> i, j;               // (n) dense particle indices, i < j
  std::vector<BondState> state;             // (n)
  std::vector<double> radius;               // (n) bond radius R_bar = lambda min(R1,R2), m   (eq. 2.1);
                                            //     A_bar, I_bar, J_bar follow from it (bond_section)
  OptionalColumn<double> tensile_strength;  // (n or none) sigma_c, Pa (none: the material's)
  OptionalColumn<double> cohesion;          // (n or none) c_bar, Pa (none: the material's)
  std::vector<double> rest_length;          // (n) centre distance at installation (stress-free), m
  std::vector<double> normal_force;         // (n) F_bar_n, compression positive, N
  std::vector<Vec3> shear_force;            // (n) F_bar_s on body 2, N
  std::vector<double> twist_moment;         // (n) M_bar_t along the normal, N m
  std::vector<Vec3> bend_moment;            // (n) M_bar_b (perpendicular to the normal), N m
  SparseColumn<Vec3> normal;                // (some) last normal (history, for rotation) of the
                                            //     intact bonds without a linear contact row

  size_t size() const { return i.size(); }
  // Every column, in row-value order (ecs/columns.hpp derives the row operations from it).
  static auto columns(auto& t) {
    return std::tie(t.i, t.j, t.state, t.radius, t.tensile_strength, t.cohesion, t.rest_length,
                    t.normal_force, t.shear_force, t.twist_moment, t.bend_moment, t.normal);
  }
};
static_assert(only_columns<BondTable>, "every BondTable member is listed in columns()");

inline constexpr uint32_t kNoBond = 0xffffffffu;

// Whether the bonds have their own strength columns.
inline bool own_strengths(const BondTable& B) { return present(B.tensile_strength); }

// The strengths of one bond (R = double) or of a block of lanes (kernels/pair_lanes.cpp).
template <class R>
struct BondStrength {
  R tensile, cohesion;  // sigma_c, c_bar, Pa
};

// Bond b's strengths: its own columns' if the table has them, else the material M's.
inline BondStrength<double> bond_strength(const BondTable& B, const BondMaterial& M, size_t b) {
  return own_strengths(B) ? BondStrength<double>{B.tensile_strength[b], B.cohesion[b]}
                          : BondStrength<double>{M.tensile_strength, M.cohesion};
}

// Gives every bond its own strength columns, each at the material M's strengths, if the table has
// none yet (before per-bond values are drawn or scaled).
inline void give_own_strengths(BondTable& B, const BondMaterial& M) {
  if (own_strengths(B)) return;
  B.tensile_strength.assign(B.size(), M.tensile_strength);
  B.cohesion.assign(B.size(), M.cohesion);
}

}  // namespace gf
