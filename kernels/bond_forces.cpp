// bond_forces.cpp: the parallel-bond system (bpm-physics.md sections 2.3-2.5) and the crack
// recorder. One work item per bond: rotate the stored shear force and bending moment into the
// current contact plane, add the increments, evaluate the peak stresses, check failure (tension
// first, then shear), write the bond's force and torques into its slot. A bond that breaks
// writes zero force from this step on; its last forces stay in its row until record_cracks()
// has catalogued them, then they are zeroed.
#include <atomic>
#include <cmath>

#include <tbb/parallel_for.h>

#include "kernels/contact_frame.hpp"
#include "kernels/parallel_bond.hpp"
#include "kernels/systems.hpp"

namespace gf {

uint32_t compute_bond_forces(World& world) {
  const auto& P = world.particles;
  auto& B = world.bonds;
  auto& S = world.store;
  const double dt = world.clock.dt;
  const size_t base = S.bond_begin;
  std::atomic<uint32_t> broken{0};
  tbb::parallel_for(tbb::blocked_range<size_t>(0, B.size(), 1024), [&](const auto& range) {
    uint32_t broken_here = 0;
    for (size_t b = range.begin(); b != range.end(); ++b) {
      if (B.state[b] != BondState::Intact) {
        S.force[base + b] = Vec3{};
        S.torque1[base + b] = Vec3{};
        S.torque2[base + b] = Vec3{};
        continue;
      }
      const uint32_t p1 = B.i[b], p2 = B.j[b];
      const Vec3 x1 = P.position[p1], x2 = P.position[p2];
      const Vec3 w1 = P.spin[p1], w2 = P.spin[p2];
      const double R1 = P.radius[p1];
      const Vec3 d = x2 - x1;
      const double dist = norm(d);
      const Vec3 n = (1.0 / dist) * d;
      const double gap = dist - (R1 + P.radius[p2]);
      const Vec3 xc = x1 + (R1 + 0.5 * gap) * n;
      const Vec3 dd = relative_displacement(P.velocity[p1], w1, x1, P.velocity[p2], w2, x2, xc, dt);
      const Vec3 dds = dd - dot(dd, n) * n;           // shear increment
      const Vec3 dtheta = dt * (w2 - w1);             // relative rotation increment
      const double dtheta_t = dot(dtheta, n);         // twist
      const Vec3 dtheta_b = dtheta - dtheta_t * n;    // bend
      const double spin = 0.5 * dt * dot(w1 + w2, n);
      const double cs = spin != 0.0 ? std::cos(spin) : 1.0;  // one evaluation for both rotations
      const double sn = spin != 0.0 ? std::sin(spin) : 0.0;
      const double A = B.area[b], I = B.inertia[b], J = B.polar[b];
      const double kn = B.kn[b], ks = B.ks[b];
      // eq. 2.3 in total form for the normal part: F_n = kn A (L0 - d) equals the sum of the
      // increments -kn A d_delta_n but, unlike it, does not drift under rigid rotation (the
      // half-step velocity against full-step positions opens a spinning bond by w^2 dt^2 d / 2
      // per step). Shear and moments are incremental in the rotated contact plane.
      const double fn = kn * A * (B.rest_length[b] - dist);
      const Vec3 fs = rotate_into_plane(B.shear_force[b], B.normal[b], n, spin, cs, sn) - ks * A * dds;
      const double mt = B.twist_moment[b] - ks * J * dtheta_t;
      const Vec3 mb = rotate_into_plane(B.bend_moment[b], B.normal[b], n, spin, cs, sn) - kn * I * dtheta_b;
      B.normal_force[b] = fn;
      B.shear_force[b] = fs;
      B.twist_moment[b] = mt;
      B.bend_moment[b] = mb;
      B.normal[b] = n;
      // eq. 2.4-2.5: peak stresses and failure
      const BondStresses s = bond_stresses(fn, fs, mt, mb, B.radius[b], A, I, J, B.moment_factor[b]);
      const double tau_c = bond_shear_strength(B.cohesion[b], B.friction_angle[b], s.sigma_axial,
                                               B.tensile_strength[b]);
      const BondState mode = bond_failure(s, B.tensile_strength[b], tau_c);
      if (mode != BondState::Intact) {
        B.state[b] = mode;
        B.broke_step[b] = world.clock.step;
        ++broken_here;
        S.force[base + b] = Vec3{};
        S.torque1[base + b] = Vec3{};
        S.torque2[base + b] = Vec3{};
        continue;
      }
      const Vec3 F = fn * n + fs;                    // force on body 2
      const Vec3 M = mt * n + mb;                    // moment on body 2
      S.force[base + b] = F;
      S.torque1[base + b] = cross(xc - x1, -F) - M;  // T1 += -(xc - x1) x F - M
      S.torque2[base + b] = cross(xc - x2, F) + M;   // T2 += (xc - x2) x F + M
    }
    if (broken_here) broken.fetch_add(broken_here, std::memory_order_relaxed);
  });
  world.bonds_broken_this_step = broken.load();
  return world.bonds_broken_this_step;
}

void record_cracks(World& world) {
  if (world.bonds_broken_this_step == 0) return;
  const auto& P = world.particles;
  auto& B = world.bonds;
  for (size_t b = 0; b < B.size(); ++b) {
    if (B.broke_step[b] != world.clock.step || B.state[b] == BondState::Intact) continue;
    if (B.state[b] == BondState::None) continue;
    const uint32_t p1 = B.i[b], p2 = B.j[b];
    const double A = B.area[b], I = B.inertia[b], J = B.polar[b];
    const BondStresses s = bond_stresses(B.normal_force[b], B.shear_force[b], B.twist_moment[b],
                                         B.bend_moment[b], B.radius[b], A, I, J, B.moment_factor[b]);
    CrackRecord rec;
    rec.step = world.clock.step;
    rec.time = world.clock.time;
    rec.bond = static_cast<uint32_t>(b);
    rec.id1 = P.id[p1];
    rec.id2 = P.id[p2];
    const Vec3 n = B.normal[b];
    const double dist = norm(P.position[p2] - P.position[p1]);
    const double gap = dist - (P.radius[p1] + P.radius[p2]);
    rec.position = P.position[p1] + (P.radius[p1] + 0.5 * gap) * n;
    rec.normal = n;
    rec.size = B.radius[b];
    rec.mode = B.state[b];
    rec.sigma = s.sigma;
    rec.tau = s.tau;
    rec.strength = rec.mode == BondState::Tensile
                       ? B.tensile_strength[b]
                       : bond_shear_strength(B.cohesion[b], B.friction_angle[b], s.sigma_axial,
                                             B.tensile_strength[b]);
    rec.energy = bond_strain_energy(B.normal_force[b], B.shear_force[b], B.twist_moment[b],
                                    B.bend_moment[b], B.kn[b], B.ks[b], A, I, J);
    world.cracks.push_back(rec);
    B.normal_force[b] = 0.0;  // on break: F_bar = 0, M_bar = 0 (eq. 2.5)
    B.shear_force[b] = Vec3{};
    B.twist_moment[b] = 0.0;
    B.bend_moment[b] = Vec3{};
  }
}

}  // namespace gf
