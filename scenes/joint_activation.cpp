// joint_activation.cpp: choosing and installing the pre-existing flaws of one joint plane.
#include "scenes/joint_activation.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "kernels/bond_normal.hpp"
#include "kernels/joint_planes.hpp"
#include "kernels/systems.hpp"

namespace gf {
namespace {

// Contact row of the pair (a, b), a < b, in the (i, j)-sorted contact table, or -1.
int64_t find_contact_row(const ContactTable& C, uint32_t a, uint32_t b) {
  const size_t lo = lower_bound_pair(C, a, b);
  return lo < C.size() && C.i[lo] == a && C.j[lo] == b ? static_cast<int64_t>(lo) : -1;
}

// Bond rows chosen out of `candidates`: k of them, uniformly (partial Fisher-Yates), ascending.
std::vector<size_t> choose(std::vector<size_t> candidates, size_t k, uint64_t seed) {
  std::mt19937_64 rng(seed);
  const size_t n = candidates.size();
  for (size_t t = 0; t < k; ++t) {
    const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;  // uniform in [0, 1)
    const size_t r = std::min(n - 1, t + static_cast<size_t>(u * static_cast<double>(n - t)));
    std::swap(candidates[t], candidates[r]);
  }
  candidates.resize(k);
  std::sort(candidates.begin(), candidates.end());
  return candidates;
}

// Replaces bond b's contact by a smooth joint that carries the compressive part of the total
// force the pair transmits now (linear contact + bond), so activation does not shock the
// assembly; a pair in tension across the flaw is released (section 3.3 step 3).
void install_flaw(World& world, size_t jp, size_t b) {
  auto& B = world.bonds;
  const auto& P = world.particles;
  const uint32_t p1 = B.i[b], p2 = B.j[b];
  const int64_t row = find_contact_row(world.contacts, p1, p2);
  const Vec3 n = bond_normal(world.contacts, B, static_cast<uint32_t>(b));  // kernels/bond_normal.hpp
  Vec3 force = B.normal_force[b] * n + B.shear_force[b];                    // bond force on body 2
  if (row >= 0 && world.contacts.law[row] == ContactLaw::Linear)
    force += world.contacts.normal_force[row] * world.contacts.normal[row] + world.contacts.shear_force[row];
  B.state[b] = BondState::None;  // a pre-existing defect: never bonded, no crack recorded
  B.normal_force[b] = 0.0;
  B.shear_force[b] = Vec3{};
  B.twist_moment[b] = 0.0;
  B.bend_moment[b] = Vec3{};
  if (row < 0) return;  // no candidate row yet: the new-contact rule installs it later
  const Vec3 branch = P.position[p2] - P.position[p1];
  Vec3 nj = world.joints.normal[jp];
  if (dot(nj, branch) < 0.0) nj = -nj;
  const double u = dot(branch, nj);
  const double fn = dot(force, nj);
  if (fn <= 0.0 || world.joints.open[jp]) {  // released (an open flaw carries nothing)
    make_smooth_joint(world, static_cast<size_t>(row), jp, u, Vec3{});
    return;
  }
  const JointStiffness s = joint_stiffness(world, jp, p1, p2);
  Vec3 fs = force - fn * nj;
  const double limit = world.joints.friction[jp] * fn, mag = norm(fs);
  if (mag > limit) fs = (limit / mag) * fs;
  make_smooth_joint(world, static_cast<size_t>(row), jp, u + fn / s.kn, fs);
}

}  // namespace

size_t activated_count(size_t n, double ratio) {
  return static_cast<size_t>(std::llround(ratio * static_cast<double>(n)));
}

JointActivation activate_joint(World& world, size_t jp, double ratio, uint64_t seed) {
  auto& J = world.joints;
  if (jp >= J.size()) throw std::out_of_range("activate_joint: no such joint plane");
  if (!(ratio >= 0.0 && ratio <= 1.0))
    throw std::invalid_argument("activate_joint: activated ratio outside [0, 1]");
  const auto& P = world.particles;
  auto& B = world.bonds;
  std::vector<size_t> candidates;
  for (size_t b = 0; b < B.size(); ++b)
    if (B.state[b] == BondState::Intact && bond_on_joint(J, jp, P.position[B.i[b]], P.position[B.j[b]]))
      candidates.push_back(b);
  JointActivation out;
  out.crossing = candidates.size();
  const std::vector<size_t> chosen = choose(candidates, activated_count(candidates.size(), ratio), seed);
  out.activated = chosen.size();
  // The contact rows are needed only to install flaws; with none the world is left untouched,
  // so a 0 % plane gives bitwise the run without it.
  if (!chosen.empty()) update_neighbours(world);
  auto& faces = J.face_balls[jp];
  auto& kept = J.kept_bonds[jp];
  for (size_t b : chosen) {
    install_flaw(world, jp, b);
    faces.push_back(P.id[B.i[b]]);
    faces.push_back(P.id[B.j[b]]);
  }
  for (size_t b : candidates)
    if (B.state[b] == BondState::Intact) kept.push_back(joint_pair_key(P.id[B.i[b]], P.id[B.j[b]]));
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  std::sort(kept.begin(), kept.end());
  if (chosen.empty()) return out;
  // Unbonded rows already across the flaw follow the new-contact rule (kernels/joint_planes.hpp).
  auto& C = world.contacts;
  for (size_t c = 0; c < C.size(); ++c) {
    if (C.law[c] != ContactLaw::Linear) continue;
    if (!segment_crosses_joint(J, jp, P.position[C.i[c]], P.position[C.j[c]])) continue;
    const Vec3 row_normal = C.normal[c];
    assign_joint_law(world, c);
    if (C.law[c] != ContactLaw::SmoothJoint) continue;
    ++out.unbonded_rows;
    // An intact bond of a defect zone's plane that crosses it outside the zone stays on its row:
    // its normal history leaves the row, which takes the joint's (kernels/bond_normal.hpp).
    const uint32_t bond = world.neighbours.contact_bond[c];
    if (bond != kNoBond && B.state[bond] == BondState::Intact) B.normal.set(bond, row_normal);
  }
  world.neighbours.valid = false;  // stiffness changed: re-estimate dt at the next step
  return out;
}

}  // namespace gf
