// lane_targets.hpp: running tests through the pair kernel's lanes (kernels/pair_lanes.hpp) on
// each SIMD target compiled into this binary that this CPU supports (Highway's test hook limits
// the dispatch to one target at a time), worlds of several copies of a small one, so that its
// pairs fill whole blocks: 8 pairs fill one block of 8 lanes, two of 4, four of 2, and the
// step-by-step comparison of every target's blocks with the scalar rows.
#pragma once
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

#include <hwy/targets.h>
#include <catch2/catch.hpp>

#include "ecs/world.hpp"
#include "kernels/pair_lanes.hpp"
#include "kernels/pair_row.hpp"
#include "kernels/systems.hpp"

namespace gf::test {

inline constexpr int kBlockPairs = 8;

// The targets that can run here, one Highway target bit each, and those of them with lanes
// (more than one; the fallback target's blocks are single rows).
inline std::vector<int64_t> run_targets() {
  std::vector<int64_t> targets;
  for (int64_t left = lanes::compiled_targets() & hwy::SupportedTargets(); left != 0; left &= left - 1)
    targets.push_back(left & -left);
  return targets;
}

inline std::vector<int64_t> lane_targets() {
  std::vector<int64_t> targets;
  for (const int64_t t : run_targets()) {
    hwy::SetSupportedTargetsForTest(t);
    if (lanes::width() > 1) targets.push_back(t);
  }
  hwy::SetSupportedTargetsForTest(0);
  return targets;
}

// While it lives, the pair kernel runs on target t only.
struct OnTarget {
  explicit OnTarget(int64_t t) { hwy::SetSupportedTargetsForTest(t); }
  ~OnTarget() { hwy::SetSupportedTargetsForTest(0); }
  OnTarget(const OnTarget&) = delete;
  OnTarget& operator=(const OnTarget&) = delete;
};

// Runs body() on each target with lanes in turn, the target's name captured for failures.
template <class Body>
void on_each_lane_target(Body&& body) {
  const std::vector<int64_t> targets = lane_targets();
  REQUIRE(!targets.empty());
  for (const int64_t t : targets) {
    CAPTURE(hwy::TargetName(t));
    const OnTarget on(t);
    body();
  }
}

// n copies of one's balls (position, radius, velocity, spin, flags), copy k shifted by
// k spacing along y; materials and settings as in one. No walls or bonds: install bonds after.
inline World copies(const World& one, int n, double spacing) {
  World w;
  w.materials = one.materials;
  w.integration = one.integration;
  const auto& P = one.particles;
  for (int k = 0; k < n; ++k) {
    for (size_t p = 0; p < P.size(); ++p) {
      const uint32_t r = w.add_particle(P.position[p] + Vec3{0, k * spacing, 0}, P.radius[p]);
      w.particles.velocity[r] = P.velocity[p];
      w.particles.spin[r] = P.spin[p];
      w.particles.flags[r] = P.flags[p];
    }
  }
  return w;
}

// Whether the lanes take every contact row of w in whole blocks, as it stands (tried on a copy).
inline bool lanes_take_all_rows(const World& w) {
  World copy = w;
  const size_t width = lanes::width(), rows = copy.contacts.size();
  if (rows == 0 || rows % width != 0) return false;
  for (size_t c0 = 0; c0 < rows; c0 += width)
    if (!lanes::pair_block(copy, c0)) return false;
  return true;
}

// (memcmp's pointers must not be null even for 0 bytes, and an empty vector's data() may be.)
template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

// Whether two worlds agree bit for bit in every column the pair kernel writes, and list the same
// broken bonds in the same order.
inline bool same_pair_outputs(const World& a, const World& b) {
  const auto &C = a.contacts, &D = b.contacts;
  const auto &B = a.bonds, &E = b.bonds;
  return same_bits(C.shear_force, D.shear_force) && same_bits(C.normal, D.normal) &&
         same_bits(C.normal_force, D.normal_force) && same_bits(B.normal_force, E.normal_force) &&
         same_bits(B.shear_force, E.shear_force) && same_bits(B.twist_moment, E.twist_moment) &&
         same_bits(B.bend_moment, E.bend_moment) && same_bits(B.normal.rows, E.normal.rows) &&
         same_bits(B.normal.values, E.normal.values) && same_bits(B.state, E.state) &&
         a.bonds_broken_this_step == b.bonds_broken_this_step && same_bits(a.store.force, b.store.force) &&
         same_bits(a.store.torque1, b.store.torque1) && same_bits(a.store.torque2, b.store.torque2);
}

// The blocks of each target against the scalar rows over `steps` steps of w: at every step the
// pair forces are computed from the same state by the rows and by the target's blocks.
struct BlocksAgainstRows {
  std::vector<size_t> lane_blocks, steps_differing;  // per target
  size_t broken = 0, sliding = 0;                    // bond breaks, sliding contact rows
};

inline BlocksAgainstRows blocks_against_rows(World w, int steps, const std::vector<int64_t>& targets) {
  BlocksAgainstRows r;
  r.lane_blocks.assign(targets.size(), 0);
  r.steps_differing.assign(targets.size(), 0);
  step(w);                   // first neighbour build
  World scalar, lane_world;  // assigned each step (their columns keep their storage)
  for (int k = 0; k < steps; ++k) {
    scalar = w;
    scalar.bonds_broken_this_step.clear();  // the rows list this step's breaks (note_broken_bond)
    const size_t rows = w.contacts.size();
    for (size_t c = 0; c < rows; ++c) pair_row(scalar, c);
    for (size_t t = 0; t < targets.size(); ++t) {
      const OnTarget on(targets[t]);
      const size_t width = lanes::width();
      lane_world = w;
      lane_world.bonds_broken_this_step.clear();
      for (size_t c0 = 0; c0 < rows; c0 += width) {
        if (c0 + width <= rows && lanes::pair_block(lane_world, c0)) {
          ++r.lane_blocks[t];
          continue;
        }
        for (size_t c = c0; c < std::min(rows, c0 + width); ++c) pair_row(lane_world, c);
      }
      r.steps_differing[t] += !same_pair_outputs(scalar, lane_world);
    }
    r.broken += scalar.bonds_broken_this_step.size();
    const auto& C = scalar.contacts;
    for (size_t c = 0; c < rows; ++c)
      r.sliding += C.normal_force[c] > 0.0 &&
                   norm(C.shear_force[c]) >=
                       contact_friction(C, scalar.materials.contact, scalar.joints, c) * C.normal_force[c];
    step(w);
  }
  return r;
}

}  // namespace gf::test
