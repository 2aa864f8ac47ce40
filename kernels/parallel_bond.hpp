// parallel_bond.hpp: the PFC linear parallel bond (bpm-physics.md section 2), stateless pieces:
// geometry, incremental update, peak stresses, strength envelope and failure mode.
#pragma once
#include <algorithm>
#include <cmath>

#include "ecs/bonds.hpp"
#include "ecs/vec3.hpp"

namespace gf {

struct BondGeometry {
  double radius, area, inertia, polar;
};

// eq. 2.1: A = pi R^2; I = pi R^4 / 4; J = 2 I of a bond of radius R (the bond table stores R
// only; the kernels derive the section from it).
inline BondGeometry bond_section(double R) {
  const double pi = 3.14159265358979323846;
  const double I = pi * R * R * R * R / 4.0;
  return {R, pi * R * R, I, 2.0 * I};
}

// eq. 2.1: R_bar = lambda min(R1, R2) and its section.
inline BondGeometry bond_geometry(double multiplier, double r1, double r2) {
  return bond_section(multiplier * std::min(r1, r2));
}

struct BondStresses {
  double sigma;      // peak tensile stress, tension positive (eq. 2.4)
  double tau;        // peak shear stress (eq. 2.4)
  double sigma_axial;  // -Fn / A, the axial part used by the shear envelope (eq. 2.5)
};

// sigma = -Fn/A + beta |Mb| R/I, tau = |Fs|/A + beta |Mt| R/J of a section g (eq. 2.1), with
// one division: q = 1/(A R), so 1/A = q R, R/I = 4 q (I = A R^2/4) and R/J = 2 q (J = 2 I).
inline BondStresses bond_stresses(double fn, const Vec3& fs, double mt, const Vec3& mb,
                                  const BondGeometry& g, double beta) {
  const double q = 1.0 / (g.area * g.radius);
  const double inv_area = q * g.radius;
  const double axial = -fn * inv_area;
  return {axial + beta * norm(mb) * (4.0 * q),
          norm(fs) * inv_area + beta * std::fabs(mt) * (2.0 * q), axial};
}

// eq. 2.5: tau_c = c - sigma_F tan(phi), with sigma_F capped at sigma_c on the tension side.
inline double bond_shear_strength(double cohesion, double friction_angle, double sigma_axial,
                                  double tensile_strength) {
  const double tan_phi = friction_angle == 0.0 ? friction_angle : std::tan(friction_angle);  // tan(+-0) = +-0
  return cohesion - std::min(sigma_axial, tensile_strength) * tan_phi;
}

// eq. 2.5 order: tension first, then shear; Intact if neither is reached.
inline BondState bond_failure(const BondStresses& s, double tensile_strength, double shear_strength) {
  if (s.sigma >= tensile_strength) return BondState::Tensile;
  if (s.tau >= shear_strength) return BondState::Shear;
  return BondState::Intact;
}

// eq. 2.5: bond strain energy.
inline double bond_strain_energy(double fn, const Vec3& fs, double mt, const Vec3& mb, double kn,
                                 double ks, double A, double I, double J) {
  return fn * fn / (2.0 * kn * A) + norm2(fs) / (2.0 * ks * A) + mt * mt / (2.0 * ks * J) +
         norm2(mb) / (2.0 * kn * I);
}

}  // namespace gf
