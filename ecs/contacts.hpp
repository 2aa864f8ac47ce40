// contacts.hpp: ball-ball and ball-wall contact tables (candidate pairs of the neighbour list).
// A row exists for every candidate pair within the skin; it is active (carries force) when its
// gap is at most the reference gap. History (shear force, last normal, reference gap) is carried
// across neighbour-list rebuilds by merging on the sorted (i, j) key. A ball-ball row's friction
// is no column: contact_friction() below reads it from the row's material or joint plane. The
// joint plane is a sparse column (ecs/columns.hpp) with entries for the smooth-joint rows only,
// read through joint_of().
#pragma once
#include <cassert>
#include <cstdint>
#include <vector>

#include "ecs/columns.hpp"
#include "ecs/joints.hpp"
#include "ecs/materials.hpp"
#include "ecs/vec3.hpp"

namespace gf {

// Contact laws selectable per contact (kernels/law_table.hpp lists their kernels).
enum class ContactLaw : uint8_t { Linear = 0, SmoothJoint = 1 };

struct ContactTable {
  std::vector<uint32_t> i, j;        // (n) dense particle indices, i < j, rows sorted by (i, j)
  std::vector<ContactLaw> law;       // (n) which law computes this contact
  std::vector<double> kn, ks;        // (n) normal / shear stiffness, N/m (deformability, eq. 1.1)
  std::vector<double> ref_gap;       // (n) PFC rgap g_r, m: overlap delta = g_r - g
  std::vector<Vec3> shear_force;     // (n) accumulated shear force on body 2, N (history)
  std::vector<Vec3> normal;          // (n) contact normal of the last step (history, for rotation)
  SparseColumn<uint32_t> joint;      // (smooth-joint rows) joint-plane index
  std::vector<double> normal_force;  // (n) normal force, compression positive, N (output)

  size_t size() const { return i.size(); }
  // Every column, in row-value order (ecs/columns.hpp derives the row operations from it).
  static auto columns(auto& t) {
    return std::tie(t.i, t.j, t.law, t.kn, t.ks, t.ref_gap, t.shear_force, t.normal, t.joint, t.normal_force);
  }
};
static_assert(only_columns<ContactTable>, "every ContactTable member is listed in columns()");

// First row whose key (i, j) is not below (a, b); the rows are sorted by (i, j). Pairs: a
// ContactTable, or any list of pairs with columns i, j and size() (a PairList).
template <class Pairs>
size_t lower_bound_pair(const Pairs& C, uint32_t a, uint32_t b) {
  size_t lo = 0, hi = C.size();
  while (lo < hi) {
    const size_t mid = lo + (hi - lo) / 2;
    if (C.i[mid] < a || (C.i[mid] == a && C.j[mid] < b))
      lo = mid + 1;
    else
      hi = mid;
  }
  return lo;
}

// The joint plane of smooth-joint row c.
inline uint32_t joint_of(const ContactTable& C, size_t c) {
  const uint32_t* jp = C.joint.find(c);
  assert(jp && "a smooth-joint row has its joint plane");
  return *jp;
}

// The Coulomb coefficient mu of ball-ball row c: the contact material M's for a linear row, its
// joint plane's (J) for a smooth joint.
inline double contact_friction(const ContactTable& C, const ContactMaterial& M, const JointPlaneTable& J,
                               size_t c) {
  return C.law[c] == ContactLaw::SmoothJoint ? J.friction[joint_of(C, c)] : M.friction;
}

struct WallContactTable {
  std::vector<uint32_t> ball, wall;  // (n) dense particle index, wall index; sorted by (ball, wall)
  std::vector<double> kn, ks;        // (n) N/m; ball-facet deformability uses L = R_ball
  std::vector<double> friction;      // (n)
  std::vector<double> ref_gap;       // (n) m
  std::vector<Vec3> shear_force;     // (n) shear force on the wall (body 2), N
  std::vector<Vec3> normal;          // (n) last normal (ball centre towards facet)
  std::vector<double> normal_force;  // (n) N, compression positive (output)

  size_t size() const { return ball.size(); }
  // Every column, in row-value order (ecs/columns.hpp derives the row operations from it).
  static auto columns(auto& t) {
    return std::tie(t.ball, t.wall, t.kn, t.ks, t.friction, t.ref_gap, t.shear_force, t.normal,
                    t.normal_force);
  }
};
static_assert(only_columns<WallContactTable>, "every WallContactTable member is listed in columns()");

}  // namespace gf
