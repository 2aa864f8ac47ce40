// smooth_joint.hpp: the smooth-joint law for contacts on a defect plane (bpm-physics.md 3.2),
// unbonded form. Kinematics are resolved in joint coordinates: the joint normal n_j is fixed in
// space (oriented per contact so that n_j . n >= 0), so sliding follows the plane whatever the
// balls' orientation. The normal force is absolute along n_j, Fn = kn A (u_ref - u), with
// u = (x2 - x1) . n_j (Yade JCFpm form); the shear force is incremental in the joint plane with a
// Coulomb cap; slip shifts u_ref by slip * tan(psi) (dilation). No moment is transmitted.
#pragma once
#include <cmath>

#include "ecs/vec3.hpp"

namespace gf {

struct SmoothJointForce {
  double fn = 0.0;     // normal force along n_j, compression positive, N
  Vec3 fs;             // shear force in the joint plane on body 2, N
  double ref_shift = 0.0;  // dilation: increase of the reference separation u_ref, m
  bool sliding = false;
};

// kn, ks: contact-level stiffness (N/m) = sj_kn A, sj_ks A. overlap = u_ref - u.
// d_delta: relative increment of body 2 w.r.t. body 1; n_j oriented along the contact normal.
inline SmoothJointForce smooth_joint_law(double kn, double ks, double mu, double tan_dilation,
                                         double overlap, const Vec3& n_j, const Vec3& shear_old,
                                         const Vec3& d_delta) {
  SmoothJointForce out;
  if (overlap <= 0.0) return out;  // joint open: Fn = Fs = 0
  const Vec3 dus = d_delta - dot(d_delta, n_j) * n_j;  // shear increment in the joint plane
  out.fn = kn * overlap;
  out.fs = shear_old - ks * dus;
  const double limit = mu * out.fn;
  const double fs_trial = norm(out.fs);
  if (fs_trial > limit) {
    out.fs = (fs_trial > 0.0 ? limit / fs_trial : 0.0) * out.fs;
    out.sliding = true;
    out.ref_shift = (fs_trial - limit) / ks * tan_dilation;  // slip displacement * tan(psi)
  }
  return out;
}

}  // namespace gf
