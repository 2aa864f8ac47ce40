// joint_planes.cpp: joint-plane crossing test and smooth-joint assignment of new contacts.
#include "kernels/joint_planes.hpp"

#include <algorithm>
#include <cmath>

#include "kernels/parallel_bond.hpp"

namespace gf {

bool segment_crosses_joint(const JointPlaneTable& J, size_t jp, const Vec3& x1, const Vec3& x2) {
  const Vec3 n = J.normal[jp];
  const double s1 = dot(x1 - J.point[jp], n), s2 = dot(x2 - J.point[jp], n);
  if (!(s1 * s2 < 0.0)) return false;
  const Vec3 hit = x1 + (s1 / (s1 - s2)) * (x2 - x1);  // x_int (section 3.3 step 2)
  const Vec3 r = hit - J.point[jp];
  switch (J.extent[jp]) {
    case JointExtent::Disc: return norm2(r) <= J.radius[jp] * J.radius[jp];
    case JointExtent::Rectangle: {
      const Vec3 u = J.axis_u[jp], v = cross(n, u);
      return std::fabs(dot(r, u)) <= J.half_u[jp] && std::fabs(dot(r, v)) <= J.half_v[jp];
    }
    case JointExtent::Infinite:
    default: return true;
  }
}

void assign_joint_law(World& world, size_t c) {
  const auto& J = world.joints;
  if (J.size() == 0) return;
  auto& C = world.contacts;
  const auto& P = world.particles;
  const uint32_t a = C.i[c], b = C.j[c];
  for (size_t jp = 0; jp < J.size(); ++jp) {
    if (!segment_crosses_joint(J, jp, P.position[a], P.position[b])) continue;
    const double R = world.materials.joint.radius_multiplier * std::min(P.radius[a], P.radius[b]);
    const double area = 3.14159265358979323846 * R * R;  // sj area A = pi R^2 (section 3.1)
    const Vec3 branch = P.position[b] - P.position[a];
    Vec3 nj = J.normal[jp];
    if (dot(nj, branch) < 0.0) nj = -nj;
    C.law[c] = ContactLaw::SmoothJoint;
    C.joint[c] = static_cast<uint32_t>(jp);
    C.kn[c] = J.kn[jp] * area;
    C.ks[c] = J.ks[jp] * area;
    C.friction[c] = J.friction[jp];
    C.ref_gap[c] = dot(branch, nj);  // u_ref = current separation: starts force-free
    C.shear_force[c] = Vec3{};
    C.normal[c] = nj;
    return;
  }
}

}  // namespace gf
