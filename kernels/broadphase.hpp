// broadphase.hpp: candidate-pair search for the neighbour list.
// A pair (i, j), i < j, is a candidate when |x_i - x_j| < R_i + R_j + skin. The output is sorted
// by (i, j), so it does not depend on the thread count or on the search structure.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "ecs/vec3.hpp"

namespace gf {

struct PairList {
  std::vector<uint32_t> i, j;
  size_t size() const { return i.size(); }
  void clear() { i.clear(); j.clear(); }
};

void find_candidate_pairs(std::span<const Vec3> position, std::span<const double> radius,
                          double skin, PairList& out);

}  // namespace gf
