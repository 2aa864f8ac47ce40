// bonding.cpp: bond installation between near neighbours. With a strength scatter in the
// material ([extensions.heterogeneity]) each bond's strengths take their own factors, a function
// of the seed and the two balls' stable ids (scenes/strength_scatter.hpp), in the bonds' own
// strength columns; without one the bonds take the material's strengths (ecs/bonds.hpp).
#include "scenes/bonding.hpp"

#include <optional>

#include "ecs/columns.hpp"
#include "kernels/parallel_bond.hpp"
#include "kernels/systems.hpp"
#include "scenes/strength_scatter.hpp"

namespace gf {

size_t install_bonds(World& world, const BondMaterial& M, double gap_tolerance) {
  update_neighbours(world);
  const auto& P = world.particles;
  const auto& C = world.contacts;
  auto& B = world.bonds;
  // Own strength columns (ecs/bonds.hpp) where the new bonds' strengths are not all the world's
  // bond material's, or the bonds have them already.
  const BondMaterial& world_material = world.materials.bond;
  const bool own = own_strengths(B) || M.scatter.distribution != StrengthScatter::None ||
                   M.tensile_strength != world_material.tensile_strength ||
                   M.cohesion != world_material.cohesion;
  if (own) give_own_strengths(B, world_material);
  const auto bonded = [&](size_t c) {  // the pair of row c is near enough to bond
    const uint32_t a = C.i[c], b = C.j[c];
    return !(norm(P.position[b] - P.position[a]) - (P.radius[a] + P.radius[b]) > gap_tolerance);
  };
  // Capacity for exactly the new bonds (and an own normal each), counted first: a million-ball
  // specimen's columns grown by doubling would hold the old and the new buffer of a column at
  // once and up to twice the rows.
  size_t to_add = 0;
  for (size_t c = 0; c < C.size(); ++c) to_add += bonded(c);
  reserve_rows(B, B.size() + to_add);
  B.normal.rows.reserve(B.normal.entries() + to_add);
  B.normal.values.reserve(B.normal.entries() + to_add);
  size_t added = 0;
  for (size_t c = 0; c < C.size(); ++c) {
    if (!bonded(c)) continue;
    const uint32_t a = C.i[c], b = C.j[c];
    const Vec3 d = P.position[b] - P.position[a];
    const double dist = norm(d);
    const double R1 = P.radius[a], R2 = P.radius[b];
    const BondGeometry g = bond_geometry(M.radius_multiplier, R1, R2);
    double tensile = M.tensile_strength, cohesion = M.cohesion;
    if (M.scatter.distribution != StrengthScatter::None) {
      const StrengthFactors w = strength_factors(M.scatter, P.id[a], P.id[b]);
      tensile *= w.tensile;
      cohesion *= w.cohesion;
    }
    // i, j, state, radius; the strengths; rest length; stress-free F_n, F_s, M_t, M_b; normal, its
    // own until the neighbour list gives it to the bond's row (ecs/bonds.hpp column order)
    const auto own_value = [own](double v) { return own ? std::optional(v) : std::nullopt; };
    append_row(B, a, b, BondState::Intact, g.radius, own_value(tensile), own_value(cohesion), dist, 0.0,
               Vec3{}, 0.0, Vec3{}, std::optional((1.0 / dist) * d));
    ++added;
  }
  // Capacity left from before (bonds installed earlier, then removed or grown) goes back.
  shrink_rows_to_fit(B);
  world.neighbours.valid = false;  // new slots: lay out the force store again and
  update_neighbours(world);        // re-estimate dt with the bond stiffnesses before any step
  return added;
}

}  // namespace gf
