// contact_frame.hpp: geometry shared by every interaction law: contact point, relative motion
// and the rotation of stored tangential history into the current contact plane.
// Conventions (bpm-physics.md section 0): n points from body 1 to body 2; V is the velocity of
// body 2 relative to body 1 at the contact point; forces are those acting on body 2.
#pragma once
#include <cmath>

#include "ecs/vec3.hpp"

namespace gf {

// Rotates a vector carried with the contact plane from normal n_old to normal n_new by the
// minimal rotation (exact Rodrigues form, no division by |n_old x n_new|), then about n_new by
// the mean spin angle, and removes any component along n_new (pitfall 3).
// The spin rotation is given by its angle's cosine and sine, so that a kernel rotating several
// vectors by the same angle evaluates them once; spin_angle only tells whether it is zero.
inline Vec3 rotate_into_plane(const Vec3& v, const Vec3& n_old, const Vec3& n_new,
                              double spin_angle, double cs, double sn) {
  const Vec3 k = cross(n_old, n_new);
  const double c = dot(n_old, n_new);
  Vec3 r = v;
  if (c > -0.5) r = c * v + cross(k, v) + (dot(k, v) / (1.0 + c)) * k;
  if (spin_angle != 0.0) r = cs * r + sn * cross(n_new, r) + ((1.0 - cs) * dot(n_new, r)) * n_new;
  return r - dot(r, n_new) * n_new;
}

inline Vec3 rotate_into_plane(const Vec3& v, const Vec3& n_old, const Vec3& n_new,
                              double spin_angle) {
  if (spin_angle == 0.0) return rotate_into_plane(v, n_old, n_new, 0.0, 1.0, 0.0);
  return rotate_into_plane(v, n_old, n_new, spin_angle, std::cos(spin_angle), std::sin(spin_angle));
}

// Relative translational increment of body 2 w.r.t. body 1 at x_c over dt:
// d_delta = ([v2 + w2 x (xc - x2)] - [v1 + w1 x (xc - x1)]) dt.
inline Vec3 relative_displacement(const Vec3& v1, const Vec3& w1, const Vec3& x1, const Vec3& v2,
                                  const Vec3& w2, const Vec3& x2, const Vec3& xc, double dt) {
  const Vec3 V = (v2 + cross(w2, xc - x2)) - (v1 + cross(w1, xc - x1));
  return dt * V;
}

}  // namespace gf
