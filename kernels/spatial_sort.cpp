// spatial_sort.cpp: Morton-order permutation of particle rows (see spatial_sort.hpp).
#include "kernels/spatial_sort.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace gf {
namespace {

// Spreads the low 21 bits of v so that there are two zero bits between consecutive bits.
inline uint64_t spread_bits(uint64_t v) {
  v &= 0x1fffffull;
  v = (v | v << 32) & 0x1f00000000ffffull;
  v = (v | v << 16) & 0x1f0000ff0000ffull;
  v = (v | v << 8) & 0x100f00f00f00f00full;
  v = (v | v << 4) & 0x10c30c30c30c30c3ull;
  v = (v | v << 2) & 0x1249249249249249ull;
  return v;
}

constexpr double kCells = 2097151.0;  // 2^21 - 1 cells per axis

// Cell index along one axis, clamped to [0, kCells] (a NaN coordinate goes to cell 0).
inline uint64_t cell_index(double t) { return t > 0.0 ? static_cast<uint64_t>(std::min(t, kCells)) : 0; }

}  // namespace

std::vector<uint32_t> morton_order(std::span<const Vec3> position, double cell) {
  const size_t n = position.size();
  std::vector<uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  if (n < 2) return order;
  Vec3 lo = position[0], hi = position[0];
  for (const Vec3& x : position) {
    lo = {std::min(lo.x, x.x), std::min(lo.y, x.y), std::min(lo.z, x.z)};
    hi = {std::max(hi.x, x.x), std::max(hi.y, x.y), std::max(hi.z, x.z)};
  }
  const double extent = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
  const double h = std::max(cell, extent / kCells);
  std::vector<uint64_t> key(n);
  for (size_t p = 0; p < n; ++p) {
    const Vec3 r = position[p] - lo;
    key[p] = spread_bits(cell_index(r.x / h)) | spread_bits(cell_index(r.y / h)) << 1 |
             spread_bits(cell_index(r.z / h)) << 2;
  }
  std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
    return key[a] != key[b] ? key[a] < key[b] : a < b;  // (key, row) is unique: a total order
  });
  return order;
}

void sort_particles_spatially(World& world) {
  const auto& r = world.particles.radius;
  if (r.size() < 2) return;
  const double mean_diameter = 2.0 * std::accumulate(r.begin(), r.end(), 0.0) / r.size();
  world.permute(morton_order(world.particles.position, mean_diameter));
}

}  // namespace gf
