// crack_records.cpp: the crack catalogue. After the pair system, every bond that broke this step
// (ascending bond index, so the catalogue does not depend on the thread count) is recorded with
// its position, normal, size, mode, peak stresses, strength and strain energy at failure, then
// its force and moments are zeroed (eq. 2.5). With a rate law the strength is the bond's at the
// rate of the step it broke in, from the frame the pair kernel used (the same balls' positions,
// velocities and spins: the same bits).
#include "kernels/bond_normal.hpp"
#include "kernels/bond_update.hpp"
#include "kernels/systems.hpp"

namespace gf {

void record_cracks(World& world) {
  const auto& P = world.particles;
  auto& B = world.bonds;
  const BondMaterial& M = world.materials.bond;
  for (const uint32_t b : world.bonds_broken_this_step) {
    const uint32_t p1 = B.i[b], p2 = B.j[b];
    const BondGeometry g = bond_section(B.radius[b]);
    const double A = g.area, I = g.inertia, J = g.polar;
    const BondStresses s = bond_stresses(B.normal_force[b], B.shear_force[b], B.twist_moment[b],
                                         B.bend_moment[b], g, M.moment_factor);
    CrackRecord rec;
    rec.step = world.clock.step;
    rec.time = world.clock.time;
    rec.bond = static_cast<uint32_t>(b);
    rec.id1 = P.id[p1];
    rec.id2 = P.id[p2];
    const Vec3 n = bond_normal(world.contacts, B, b);
    const double dist = norm(P.position[p2] - P.position[p1]);
    const double gap = dist - (P.radius[p1] + P.radius[p2]);
    rec.position = P.position[p1] + (P.radius[p1] + 0.5 * gap) * n;
    rec.normal = n;
    rec.size = B.radius[b];
    rec.mode = B.state[b];
    rec.sigma = s.sigma;
    rec.tau = s.tau;
    const BondStrength<double> strength = bond_strength(B, M, b);
    double tensile = strength.tensile, cohesion = strength.cohesion;
    if (rate_law_on(M.rate)) {
      PairFrame<double> f = pair_geometry(P, p1, p2);
      pair_motion(P, p1, p2, world.clock.dt, f);
      const double factor =
          bond_rate_factor(f, bond_rotation(P.spin[p1], P.spin[p2], f.normal, world.clock.dt), B.radius[b],
                           world.clock.dt, M.rate);
      tensile = factor * tensile;
      cohesion = factor * cohesion;
    }
    rec.strength = rec.mode == BondState::Tensile
                       ? tensile
                       : bond_shear_strength(cohesion, M.friction_angle, s.sigma_axial, tensile);
    const BondStiffness k = bond_stiffness(M, P.radius[p1] + P.radius[p2]);
    rec.energy = bond_strain_energy(B.normal_force[b], B.shear_force[b], B.twist_moment[b], B.bend_moment[b],
                                    k.kn, k.ks, A, I, J);
    world.cracks.push_back(rec);
    B.normal_force[b] = 0.0;  // on break: F_bar = 0, M_bar = 0 (eq. 2.5)
    B.shear_force[b] = Vec3{};
    B.twist_moment[b] = 0.0;
    B.bend_moment[b] = Vec3{};
  }
}

}  // namespace gf
