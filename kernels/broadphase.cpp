// broadphase.cpp: candidate pairs from a sorted uniform cell list (cell edge = 2 R_max + skin).
// Particles are sorted by cell key; each particle scans the 27 cells around its own through a
// binary search of the sorted keys, keeps j > i within the cutoff, and the per-particle lists are
// concatenated in ascending i (count, prefix sum, fill), giving the (i, j) order.
#include "kernels/broadphase.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <tbb/parallel_for.h>

namespace gf {
namespace {

inline uint64_t cell_key(int64_t x, int64_t y, int64_t z) {
  constexpr int64_t kBias = 1 << 20;  // 21 bits per axis
  return (static_cast<uint64_t>(x + kBias) << 42) | (static_cast<uint64_t>(y + kBias) << 21) |
         static_cast<uint64_t>(z + kBias);
}

}  // namespace

void find_candidate_pairs(std::span<const Vec3> position, std::span<const double> radius,
                          double skin, PairList& out) {
  out.clear();
  const size_t n = position.size();
  if (n < 2) return;
  const double rmax = *std::max_element(radius.begin(), radius.end());
  const double cell = 2.0 * rmax + skin;
  std::vector<int64_t> cx(n), cy(n), cz(n);
  std::vector<uint64_t> key(n);
  for (size_t p = 0; p < n; ++p) {
    cx[p] = static_cast<int64_t>(std::floor(position[p].x / cell));
    cy[p] = static_cast<int64_t>(std::floor(position[p].y / cell));
    cz[p] = static_cast<int64_t>(std::floor(position[p].z / cell));
    key[p] = cell_key(cx[p], cy[p], cz[p]);
  }
  std::vector<uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
    return key[a] != key[b] ? key[a] < key[b] : a < b;
  });
  std::vector<uint64_t> sorted_key(n);
  for (size_t r = 0; r < n; ++r) sorted_key[r] = key[order[r]];

  std::vector<std::vector<uint32_t>> partners(n);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 256), [&](const auto& range) {
    for (size_t a = range.begin(); a != range.end(); ++a) {
      auto& list = partners[a];
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dz = -1; dz <= 1; ++dz) {
            const uint64_t k = cell_key(cx[a] + dx, cy[a] + dy, cz[a] + dz);
            auto lo = std::lower_bound(sorted_key.begin(), sorted_key.end(), k);
            for (auto it = lo; it != sorted_key.end() && *it == k; ++it) {
              const uint32_t b = order[static_cast<size_t>(it - sorted_key.begin())];
              if (b <= a) continue;
              const double cut = radius[a] + radius[b] + skin;
              if (norm2(position[b] - position[a]) < cut * cut) list.push_back(b);
            }
          }
      std::sort(list.begin(), list.end());
    }
  });
  size_t total = 0;
  for (const auto& l : partners) total += l.size();
  out.i.reserve(total);
  out.j.reserve(total);
  for (size_t a = 0; a < n; ++a)
    for (uint32_t b : partners[a]) {
      out.i.push_back(static_cast<uint32_t>(a));
      out.j.push_back(b);
    }
}

}  // namespace gf
