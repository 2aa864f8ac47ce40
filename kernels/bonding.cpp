// bonding.cpp: bond installation between near neighbours and contact-force relief.
#include "kernels/bonding.hpp"

#include <algorithm>

#include "kernels/parallel_bond.hpp"
#include "kernels/systems.hpp"

namespace gf {

size_t install_bonds(World& world, double gap_tolerance) {
  update_neighbours(world);
  const auto& P = world.particles;
  const auto& C = world.contacts;
  const auto& M = world.materials.bond;
  auto& B = world.bonds;
  size_t added = 0;
  for (size_t c = 0; c < C.size(); ++c) {
    const uint32_t a = C.i[c], b = C.j[c];
    const Vec3 d = P.position[b] - P.position[a];
    const double dist = norm(d);
    const double R1 = P.radius[a], R2 = P.radius[b];
    if (dist - (R1 + R2) > gap_tolerance) continue;
    const BondGeometry g = bond_geometry(M.radius_multiplier, R1, R2);
    const double kn = M.modulus / (R1 + R2);  // eq. 2.2: kn_bar = E_bar* / L
    B.i.push_back(a); B.j.push_back(b);
    B.state.push_back(BondState::Intact);
    B.radius.push_back(g.radius);
    B.kn.push_back(kn);
    B.ks.push_back(M.stiffness_ratio > 0.0 ? kn / M.stiffness_ratio : 0.0);
    B.tensile_strength.push_back(M.tensile_strength);
    B.cohesion.push_back(M.cohesion);
    B.friction_angle.push_back(M.friction_angle);
    B.moment_factor.push_back(M.moment_factor);
    B.rest_length.push_back(dist);
    B.normal_force.push_back(0.0);
    B.shear_force.push_back(Vec3{});
    B.twist_moment.push_back(0.0);
    B.bend_moment.push_back(Vec3{});
    B.normal.push_back((1.0 / dist) * d);
    B.broke_step.push_back(0);
    ++added;
  }
  // The columns grew by doubling; give back the unused capacity (up to half of each column).
  for_each_bond_column(B, [](auto& column) { column.shrink_to_fit(); });
  world.neighbours.valid = false;  // new slots: lay out the force store again and
  update_neighbours(world);        // re-estimate dt with the bond stiffnesses before any step
  return added;
}

void zero_contact_forces(World& world) {
  const auto& P = world.particles;
  auto& C = world.contacts;
  for (size_t c = 0; c < C.size(); ++c) {
    const uint32_t a = C.i[c], b = C.j[c];
    const double gap = norm(P.position[b] - P.position[a]) - (P.radius[a] + P.radius[b]);
    C.ref_gap[c] = std::min(gap, 0.0);  // overlapping contacts: delta = g_r - g = 0 now
    C.shear_force[c] = Vec3{};
    C.normal_force[c] = 0.0;
  }
}

}  // namespace gf
