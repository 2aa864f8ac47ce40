// materials.hpp: micro-parameters of the laws, as set by a scene (PFC names in comments).
// These are the defaults a new contact or bond takes; the per-row columns of ContactTable and
// BondTable are what the kernels read, so rows may later differ (scatter, temperature, rate).
#pragma once
#include <cstdint>
#include <string>

namespace gf {

struct ContactMaterial {
  double modulus = 424e6;         // E* (emod), Pa: kn = pi E* r^2 / L      (eq. 1.1)
  double stiffness_ratio = 1.175; // kappa* (kratio): ks = kn / kappa*
  double friction = 0.5;          // ball-ball mu (fric)
};

struct BondMaterial {
  double modulus = 424e6;          // E_bar* (pb_emod), Pa: kn_bar = E_bar*/L (eq. 2.2)
  double stiffness_ratio = 1.175;  // kappa_bar* (pb_kratio)
  double radius_multiplier = 1.0;  // lambda_bar (pb_rmul)
  double tensile_strength = 11.2e6;  // sigma_c (pb_ten), Pa
  double cohesion = 11.2e6;          // c_bar (pb_coh), Pa
  double friction_angle = 0.0;       // phi_bar (pb_fa), rad
  double moment_factor = 1.0;        // beta_bar (pb_mcf)
};

struct WallMaterial {
  double modulus = 424e6;          // E* for ball-facet contacts (L = R_ball), Pa
  double stiffness_ratio = 1.175;
  double friction = 0.0;           // platens frictionless in the paper
};

struct SmoothJointMaterial {
  double normal_stiffness = 1e13;  // sj_kn, Pa/m
  double shear_stiffness = 1e13;   // sj_ks, Pa/m
  double friction = 0.1;           // sj_fric
  double dilation = 0.0;           // sj_da, rad
  double radius_multiplier = 1.0;  // sj_rmul
};

struct Materials {
  ContactMaterial contact;
  BondMaterial bond;
  WallMaterial wall;
  SmoothJointMaterial joint;
  double density = 2000.0;         // kg/m^3
};

}  // namespace gf
