// linear_contact.hpp: the PFC linear contact law (bpm-physics.md section 1), a stateless
// function shared by ball-ball and ball-wall contacts.
// Normal force is absolute, Fn = kn * delta with delta = g_r - g (lin_mode 0), no tension; the
// shear force is incremental, Fs* = Fs - ks * d_delta_s, capped by the Coulomb limit mu Fn.
#pragma once
#include <cmath>

#include "ecs/vec3.hpp"

namespace gf {

// Deformability stiffness (eq. 1.1): kn = pi E* r^2 / L, r = min radius, L = sum of radii
// (ball-ball) or R_ball (ball-facet, whose curvature is zero); ks = kn / kappa*.
inline double deformability_kn(double modulus, double r, double length) {
  return 3.14159265358979323846 * modulus * r * r / length;
}

struct LinearContactForce {
  double fn = 0.0;    // normal force, compression positive, N
  Vec3 fs;            // shear force on body 2, N
  bool sliding = false;
};

// overlap = g_r - g; shear_rotated = stored shear force already rotated into the current plane;
// d_shear = tangential relative increment of body 2 w.r.t. body 1.
inline LinearContactForce linear_contact_law(double kn, double ks, double mu, double overlap,
                                             const Vec3& shear_rotated, const Vec3& d_shear) {
  LinearContactForce out;
  if (overlap <= 0.0) return out;  // inactive: Fn = Fs = 0 explicitly (eq. 1.2 step 3)
  out.fn = kn * overlap;
  out.fs = shear_rotated - ks * d_shear;  // eq. 1.2 step 4
  const double limit = mu * out.fn;
  const double fs2 = norm2(out.fs);
  if (fs2 > limit * limit) {
    out.fs = (limit / std::sqrt(fs2)) * out.fs;
    out.sliding = true;
  }
  return out;
}

}  // namespace gf
