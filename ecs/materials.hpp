// materials.hpp: micro-parameters of the laws, as set by a scene (PFC names in comments).
// These are the defaults a new contact takes; the per-row columns of ContactTable are what the
// kernels read, so rows may later differ (scatter, temperature, rate). A bond's stiffnesses,
// friction angle and moment factor are always its material's, its strengths too unless the bond
// table has its own (ecs/bonds.hpp).
#pragma once
#include <cstdint>
#include <string>

namespace gf {

// How a linear contact's normal stiffness follows from its modulus (kernels/contact_stiffness.hpp,
// bpm-physics.md 1.1 and 1.3): PFC 5+ deformability, or PFC 4 ball stiffnesses in series.
enum class StiffnessConvention : uint8_t { Pfc5Deformability = 0, Pfc4BallSeries = 1 };

struct ContactMaterial {
  double modulus = 424e6;          // E* (emod), Pa: kn = pi E* r^2 / L (eq. 1.1); PFC 4: Ec
  double stiffness_ratio = 1.175;  // kappa* (kratio): ks = kn / kappa*
  double friction = 0.5;           // ball-ball mu (fric)
  StiffnessConvention convention = StiffnessConvention::Pfc5Deformability;
};

// Rate dependence of the bond strengths ([extensions.rate], bpm-physics.md section 6): sigma_c and
// c_bar x max(0.05, 1 + C ln(max(r, 1e-6 rate0) / rate0)), r = rate_factor x the bond's own
// peripheral-fibre strain rate of the step (kernels/parallel_bond.hpp). Read by the bond kernel
// every step from World::materials.bond; log_slope = 0 runs the rate-independent law.
struct BondRateLaw {
  double log_slope = 0.0;       // C, per ln(rate)
  double reference_rate = 1.0;  // rate0, 1/s
  double rate_factor = 1.0;     // simulated rate -> reduced physical rate: rate_scale x a_T
};

// Per-bond strength scatter ([extensions.heterogeneity], bpm-physics.md section 6), drawn at bond
// installation (scenes/bonding.cpp): each bond's sigma_c and c_bar x a factor w.
enum class StrengthScatter : uint8_t {
  None = 0,
  Weibull = 1,   // w ~ Weibull(m) scaled to mean 1, one w for both strengths
  Gaussian = 2,  // w ~ N(1, s) truncated to w > 0.05, one w per strength
};

struct StrengthHeterogeneity {
  StrengthScatter distribution = StrengthScatter::None;
  double weibull_modulus = 0.0;  // m
  double sd_ratio = 0.0;         // s
  uint64_t seed = 1;             // the draws are a function of (seed, the bond's ball ids)
};

struct BondMaterial {
  double modulus = 424e6;            // E_bar* (pb_emod), Pa: kn_bar = E_bar*/L (eq. 2.2)
  double stiffness_ratio = 1.175;    // kappa_bar* (pb_kratio)
  double radius_multiplier = 1.0;    // lambda_bar (pb_rmul)
  double tensile_strength = 11.2e6;  // sigma_c (pb_ten), Pa
  double cohesion = 11.2e6;          // c_bar (pb_coh), Pa
  double friction_angle = 0.0;       // phi_bar (pb_fa), rad
  double moment_factor = 1.0;        // beta_bar (pb_mcf)
  BondRateLaw rate;                  // strengths x the rate law (off by default)
  StrengthHeterogeneity scatter;     // strengths x a per-bond draw (off by default)
};

struct WallMaterial {
  double modulus = 424e6;  // E* for ball-facet contacts (L = R_ball), Pa; PFC 4: the
                           // ball's Ec for its platen contacts
  double stiffness_ratio = 1.175;
  double friction = 0.0;  // platens frictionless in the paper
  StiffnessConvention convention = StiffnessConvention::Pfc5Deformability;
  double normal_stiffness = 0.0;  // PFC 4: the platen's own kn, N/m, in series with the
                                  // ball's 4 R Ec (0: a rigid platen)
  double seating_closure = 0.0;   // d_s, m: soft toe of the normal force (kernels/
                                  // linear_contact.hpp seated_overlap); 0: the linear law
  double seating_softness = 0.0;  // s in [0, 1): the toe ends at (1 - s) kn; 0: the C1 toe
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
  double density = 2000.0;  // kg/m^3
};

}  // namespace gf
