// wall_forces.cpp: the ball-wall contact system. Builds the ball-facet frame (normal towards the
// facet, gap, contact point, relative increment against the wall's prescribed velocity) and
// calls the same linear law text as ball-ball contacts, row and lanes alike (its double
// instance, kernels/linear_contact.hpp), writing the force on the wall (body 2) and the ball's
// torque into the contact's slot. With a seating closure (World::materials.wall, [extensions.
// seating]) the overlap passes through the soft toe first; without one the law is unchanged.
// A candidate that does not touch its facet gets the law's zero force without evaluating it.
#include "kernels/contact_frame.hpp"
#include "kernels/linear_contact.hpp"
#include "kernels/row_loops.hpp"
#include "kernels/systems.hpp"

namespace gf {

void compute_wall_forces(World& world) {
  const auto& P = world.particles;
  const auto& W = world.walls;
  auto& C = world.wall_contacts;
  auto& S = world.store;
  const double dt = world.clock.dt;
  const size_t base = S.wall_begin;
  const double closure = world.materials.wall.seating_closure;
  const double softness = world.materials.wall.seating_softness;
  for_row_chunks(0, C.size(), 1024, [&](const auto& range) {
    for (size_t c = range.begin(); c != range.end(); ++c) {
      const uint32_t a = C.ball[c], w = C.wall[c];
      const Vec3 x1 = P.position[a];
      const double R = P.radius[a];
      const double dist = dot(x1 - W.point[w], W.normal[w]);  // centre-to-facet distance
      const Vec3 n = -W.normal[w];                            // from ball centre towards the facet
      const double gap = dist - R;                            // g = d - R
      const Vec3 xc = x1 + (R + 0.5 * gap) * n;
      const double overlap = C.ref_gap[c] - gap;
      // Not touching (overlap <= 0, seated or not): Fn = Fs = 0 (eq. 1.2 step 3), exactly what
      // the law returns for it, without the motion and the history rotation that it ignores.
      LinearContactForce<double> f{0.0, Vec3{}, false};
      if (!(overlap <= 0.0)) {
        const Vec3 dd =
            relative_displacement(P.velocity[a], P.spin[a], x1, W.velocity[w], Vec3{}, xc, xc, dt);
        const Vec3 dds = dd - dot(dd, n) * n;
        const double spin = 0.5 * dt * dot(P.spin[a], n);
        const Vec3 fs_old =
            rotate_into_plane(C.shear_force[c], plane_turn(C.normal[c], n), n, spin_turn(spin));
        f = linear_contact_law(C.kn[c], C.ks[c], C.friction[c],
                               closure > 0.0 ? seated_overlap(overlap, closure, softness) : overlap, fs_old,
                               dds);
      }
      C.shear_force[c] = f.fs;
      C.normal[c] = n;
      C.normal_force[c] = f.fn;
      const Vec3 F = f.fn * n + f.fs;  // force on the wall (body 2)
      S.set(base + c, F, cross(xc - x1, -F), Vec3{});
    }
  });
}

}  // namespace gf
