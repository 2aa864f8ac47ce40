// broadphase.hpp: candidate-pair search for the neighbour list (a sorted cell list, see
// broadphase.cpp). A pair (i, j), i < j, is a candidate when |x_i - x_j| < R_i + R_j + skin.
// The output is sorted by (i, j), so it does not depend on the thread count or on the search
// structure. Memory and time grow with the number of balls, not with the extent they span.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "ecs/vec3.hpp"

namespace gf {

struct PairList {
  std::vector<uint32_t> i, j;
  size_t size() const { return i.size(); }
  void clear() {
    i.clear();
    j.clear();
  }
};

// Throws std::runtime_error naming the row if a position is not finite, or if the balls span
// more than 2^30 grid cells (2 R_max + skin each) along an axis. `out` is overwritten (its
// capacity is reused).
void find_candidate_pairs(std::span<const Vec3> position, std::span<const double> radius, double skin,
                          PairList& out);

}  // namespace gf
