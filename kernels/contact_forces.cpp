// contact_forces.cpp: ball-ball and ball-wall contact systems. Both build the contact frame
// (normal, gap, contact point, relative increment) and call the same law function
// (kernels/law_table.hpp), writing the force on body 2 and both torques into the contact's slot.
#include <tbb/parallel_for.h>

#include "kernels/contact_frame.hpp"
#include "kernels/law_table.hpp"
#include "kernels/systems.hpp"

namespace gf {
namespace {

// A linear contact that is not touching (overlap g_r - g <= 0) carries no force and forgets its
// shear history (eq. 1.2 step 3); only the normal is kept. This is exactly what the law returns
// for it, written without the relative motion and the history rotation, which it does not use.
inline void write_inactive_linear(ContactTable& C, ForceStore& S, size_t c, size_t base, const Vec3& n) {
  C.shear_force[c] = Vec3{};
  C.normal[c] = n;
  C.normal_force[c] = 0.0;
  S.force[base + c] = Vec3{};
  S.torque1[base + c] = Vec3{};
  S.torque2[base + c] = Vec3{};
}

}  // namespace

void compute_contact_forces(World& world) {
  const auto& P = world.particles;
  auto& C = world.contacts;
  auto& S = world.store;
  const double dt = world.clock.dt;
  const size_t base = S.contact_begin;
  tbb::parallel_for(tbb::blocked_range<size_t>(0, C.size(), 1024), [&](const auto& range) {
    for (size_t c = range.begin(); c != range.end(); ++c) {
      const uint32_t a = C.i[c], b = C.j[c];
      const Vec3 x1 = P.position[a], x2 = P.position[b];
      const double R1 = P.radius[a], R2 = P.radius[b];
      const Vec3 d = x2 - x1;
      const double dist = norm(d);
      const Vec3 n = (1.0 / dist) * d;                 // from 1 to 2
      const double gap = dist - (R1 + R2);             // g = d - (R1 + R2)
      if (C.law[c] == ContactLaw::Linear && C.ref_gap[c] - gap <= 0.0) {
        write_inactive_linear(C, S, c, base, n);       // eq. 1.2 step 3: Fn = Fs = 0
        continue;
      }
      const Vec3 xc = x1 + (R1 + 0.5 * gap) * n;       // x_c midway through the overlap
      const Vec3 dd = relative_displacement(P.velocity[a], P.spin[a], x1, P.velocity[b],
                                            P.spin[b], x2, xc, dt);
      const Vec3 dds = dd - dot(dd, n) * n;            // shear increment
      const double spin = 0.5 * dt * dot(P.spin[a] + P.spin[b], n);
      const ContactFrame frame{n, gap, xc, dd, dds, spin, d};
      const Vec3 F = apply_contact_law(C, c, frame, world.joints);
      S.force[base + c] = F;
      S.torque1[base + c] = cross(xc - x1, -F);        // T1 += -(xc - x1) x F
      S.torque2[base + c] = cross(xc - x2, F);         // T2 += (xc - x2) x F
    }
  });
}

void compute_wall_forces(World& world) {
  const auto& P = world.particles;
  const auto& W = world.walls;
  auto& C = world.wall_contacts;
  auto& S = world.store;
  const double dt = world.clock.dt;
  const size_t base = S.wall_begin;
  tbb::parallel_for(tbb::blocked_range<size_t>(0, C.size(), 1024), [&](const auto& range) {
    for (size_t c = range.begin(); c != range.end(); ++c) {
      const uint32_t a = C.ball[c], w = C.wall[c];
      const Vec3 x1 = P.position[a];
      const double R = P.radius[a];
      const double dist = dot(x1 - W.point[w], W.normal[w]);  // centre-to-facet distance
      const Vec3 n = -W.normal[w];                     // from ball centre towards the facet
      const double gap = dist - R;                     // g = d - R
      const Vec3 xc = x1 + (R + 0.5 * gap) * n;
      const Vec3 dd = relative_displacement(P.velocity[a], P.spin[a], x1, W.velocity[w], Vec3{},
                                            xc, xc, dt);
      const Vec3 dds = dd - dot(dd, n) * n;
      const double spin = 0.5 * dt * dot(P.spin[a], n);
      const Vec3 fs_old = rotate_into_plane(C.shear_force[c], C.normal[c], n, spin);
      const LinearContactForce f =
          linear_contact_law(C.kn[c], C.ks[c], C.friction[c], C.ref_gap[c] - gap, fs_old, dds);
      C.shear_force[c] = f.fs;
      C.normal[c] = n;
      C.normal_force[c] = f.fn;
      const Vec3 F = f.fn * n + f.fs;                  // force on the wall (body 2)
      S.force[base + c] = F;
      S.torque1[base + c] = cross(xc - x1, -F);
      S.torque2[base + c] = Vec3{};
    }
  });
}

}  // namespace gf
