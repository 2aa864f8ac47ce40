// joint_planes.cpp: joint-plane crossing test, smooth-joint stiffness and assignment of rows.
#include "kernels/joint_planes.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace gf {
namespace {

bool contains(const std::vector<uint64_t>& sorted, uint64_t key) {
  return std::binary_search(sorted.begin(), sorted.end(), key);
}

// Whether a point of plane jp (r: its offset from the plane's point) lies inside the extent.
bool inside_extent(const JointPlaneTable& J, size_t jp, const Vec3& r) {
  switch (J.extent[jp]) {
    case JointExtent::Disc:
      return norm2(r) <= J.radius[jp] * J.radius[jp];
    case JointExtent::Rectangle: {
      const Vec3 u = J.axis_u[jp], v = cross(J.normal[jp], u);
      return std::fabs(dot(r, u)) <= J.half_u[jp] && std::fabs(dot(r, v)) <= J.half_v[jp];
    }
    case JointExtent::Infinite:
    default:
      return true;
  }
}

}  // namespace

bool segment_crosses_joint(const JointPlaneTable& J, size_t jp, const Vec3& x1, const Vec3& x2) {
  const Vec3 n = J.normal[jp];
  const double s1 = dot(x1 - J.point[jp], n), s2 = dot(x2 - J.point[jp], n);
  if (!(s1 * s2 < 0.0)) return false;
  const Vec3 hit = x1 + (s1 / (s1 - s2)) * (x2 - x1);  // x_int (section 3.3 step 2)
  return inside_extent(J, jp, hit - J.point[jp]);
}

bool bond_on_joint(const JointPlaneTable& J, size_t jp, const Vec3& x1, const Vec3& x2) {
  if (!(J.thickness[jp] > 0.0)) return segment_crosses_joint(J, jp, x1, x2);
  const Vec3 n = J.normal[jp];
  const Vec3 r = 0.5 * (x1 + x2) - J.point[jp];
  const double s = dot(r, n);
  return std::fabs(s) <= 0.5 * J.thickness[jp] && inside_extent(J, jp, r - s * n);
}

uint64_t joint_pair_key(uint64_t id1, uint64_t id2) {
  if (id1 > 0xffffffffull || id2 > 0xffffffffull)
    throw std::out_of_range("joint pair key: ball id above 2^32");
  return (std::min(id1, id2) << 32) | std::max(id1, id2);
}

JointStiffness joint_stiffness(const World& world, size_t jp, uint32_t a, uint32_t b) {
  const auto& J = world.joints;
  const auto& P = world.particles;
  const auto& M = world.materials;
  const double R1 = P.radius[a], R2 = P.radius[b];
  const double R = M.joint.radius_multiplier * std::min(R1, R2);
  JointStiffness s;
  s.area = std::numbers::pi * R * R;  // sj area A = pi R^2 (section 3.1)
  if (J.open[jp]) return s;           // an open flaw: kn = ks = 0
  double kn = J.kn[jp], ks = J.ks[jp];
  if (kn <= 0.0) kn = M.bond.modulus / (R1 + R2);  // eq. 2.2: kn_bar = E_bar*/L
  if (ks <= 0.0) ks = M.bond.stiffness_ratio > 0.0 ? kn / M.bond.stiffness_ratio : 0.0;
  s.kn = kn * s.area;
  s.ks = ks * s.area;
  return s;
}

void make_smooth_joint(World& world, size_t c, size_t jp, double ref_separation, const Vec3& shear) {
  auto& C = world.contacts;
  const auto& P = world.particles;
  const uint32_t a = C.i[c], b = C.j[c];
  const JointStiffness s = joint_stiffness(world, jp, a, b);
  Vec3 nj = world.joints.normal[jp];
  if (dot(nj, P.position[b] - P.position[a]) < 0.0) nj = -nj;  // n_j . n >= 0 (section 3.1)
  C.law[c] = ContactLaw::SmoothJoint;
  C.joint.set(c, static_cast<uint32_t>(jp));
  C.kn[c] = s.kn;
  C.ks[c] = s.ks;                 // its friction is the plane's (contact_friction)
  C.ref_gap[c] = ref_separation;  // the SJ row keeps u_ref in the reference-gap column
  C.shear_force[c] = shear;
  C.normal[c] = nj;
  C.normal_force[c] = 0.0;
}

void assign_joint_law(World& world, size_t c) {
  const auto& J = world.joints;
  if (J.size() == 0) return;
  const auto& C = world.contacts;
  const auto& P = world.particles;
  const uint32_t a = C.i[c], b = C.j[c];
  for (size_t jp = 0; jp < J.size(); ++jp) {
    if (jp >= J.face_balls.size() || J.face_balls[jp].empty()) continue;  // nothing activated
    if (!segment_crosses_joint(J, jp, P.position[a], P.position[b])) continue;
    if (!contains(J.face_balls[jp], P.id[a]) && !contains(J.face_balls[jp], P.id[b])) continue;
    if (jp < J.kept_bonds.size() && contains(J.kept_bonds[jp], joint_pair_key(P.id[a], P.id[b]))) continue;
    const Vec3 branch = P.position[b] - P.position[a];
    const double u = std::fabs(dot(branch, J.normal[jp]));
    // u_ref = (R1 + R2) (e . n_j), the separation along n_j at which the balls touch on their
    // current centre line e: overlap = -g (e . n_j), the surface gap projected on the joint
    // normal, which does not depend on when the neighbour list created the row.
    make_smooth_joint(world, c, jp, u * (P.radius[a] + P.radius[b]) / norm(branch), Vec3{});
    return;
  }
}

}  // namespace gf
