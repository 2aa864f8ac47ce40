// law_table.hpp: the table of ball-ball contact laws. Each row of ContactTable names its law;
// apply_contact_law() dispatches with a switch (no virtual call) to the stateless law function
// and updates that row's history. Ball-wall contacts use the Linear row's law function directly.
//
// To add a law: 1. write it in kernels/<law>.hpp as a stateless function; 2. add its enum value
// in ecs/contacts.hpp and its name in kContactLawNames; 3. add a case below that maps the frame
// and the row's columns to the law and back. Its rows then run in the scalar row
// (kernels/pair_row.hpp). For them to run in the lanes as well, write the law once as a template
// over the number type R (kernels/real.hpp: double here, Lanes<W> in the block kernel) with its
// branches as selects (or an any(m) test before work that only some rows need) and nothing that
// has no lane form (libm calls: keep those to the row, as spin_turn() does, or call them lane by
// lane, as log in kernels/lanes.hpp, where a lane must give the row's bits), then let the block
// kernel (kernels/pair_lanes.cpp) admit its rows and move its columns in and out of the lanes.
#pragma once
#include <array>
#include <string_view>

#include "ecs/contacts.hpp"
#include "ecs/joints.hpp"
#include "kernels/linear_contact.hpp"
#include "kernels/pair_frame.hpp"
#include "kernels/smooth_joint.hpp"

namespace gf {

inline constexpr std::array<std::string_view, 2> kContactLawNames = {"linear", "smooth_joint"};

// Computes the force on body 2 for contact row c from its pair frame (pair_motion done) and
// updates the row's history columns; M: the contact material (the friction of a linear row).
[[gnu::always_inline]] inline Vec3 apply_contact_law(ContactTable& C, size_t c, const PairFrame<double>& f,
                                                     const ContactMaterial& M,
                                                     const JointPlaneTable& joints) {
  const double mu = contact_friction(C, M, joints, c);
  switch (C.law[c]) {
    case ContactLaw::SmoothJoint: {
      const uint32_t jp = joint_of(C, c);
      Vec3 nj = joints.normal[jp];
      if (dot(nj, f.normal) < 0.0) nj = -nj;
      const double u = dot(f.branch, nj);
      const SmoothJointForce r = smooth_joint_law(C.kn[c], C.ks[c], mu, std::tan(joints.dilation[jp]),
                                                  C.ref_gap[c] - u, nj, C.shear_force[c], f.d_delta);
      C.ref_gap[c] += r.ref_shift;
      C.shear_force[c] = r.fs;
      C.normal[c] = nj;
      C.normal_force[c] = r.fn;
      return r.fn * nj + r.fs;
    }
    case ContactLaw::Linear:
    default: {
      const Vec3 fs_old =
          rotate_into_plane(C.shear_force[c], plane_turn(C.normal[c], f.normal), f.normal, f.spin);
      const LinearContactForce r =
          linear_contact_law(C.kn[c], C.ks[c], mu, C.ref_gap[c] - f.gap, fs_old, f.d_shear);
      C.shear_force[c] = r.fs;
      C.normal[c] = f.normal;
      C.normal_force[c] = r.fn;
      return r.fn * f.normal + r.fs;
    }
  }
}

}  // namespace gf
