// broadphase.cpp: candidate pairs from a sorted cell list.
// Balls are binned into cubic cells of edge h >= 2 R_max + skin, counted from the bounding box's
// minimum corner (cell = floor((x - x_min) / h) per axis), so every partner of a ball lies in the
// 3x3x3 cells around its own. Each ball gets a key (z, y, x cell, ball index) and the balls are
// sorted by key; only occupied cells appear in the sorted list, so a few far-apart balls cost no
// dense grid. With x the fastest-varying coordinate, the three cells x-1..x+1 of one (y, z) row
// are one contiguous run of the sorted list, found by binary search, and the balls are read from
// sorted SoA copies of position and radius (no gather per cell). Each pair is tested once, by
// the ball that comes first in the sorted list (a half shell: the rest of its own row and the
// 4 rows after it), with the arithmetic of the pair in index order.
// Threading: the keys and the sorted copies in parallel over balls; the sort is tbb::parallel_sort
// over unique keys (a total order, so the result is the same whatever the schedule); the search
// in parallel over fixed blocks of cells, each block keeping its own pairs (one writer per
// buffer). A serial counting sort by the lower index, in block order, then places each pair in
// its ball's run, and each run is sorted (in parallel over balls), giving the (i, j) order
// whatever the cell order or thread schedule.
#include "kernels/broadphase.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

namespace gf {
namespace {

constexpr double kMaxCells = 1073741824.0;  // 2^30 cells per axis: cell coordinates stay 32-bit

// A ball's place in the sorted list: (z cell, y cell) in `high`, (x cell, ball index) in `low`,
// so that comparing (high, low) orders by cell z, y, x and then by ball.
struct CellKey {
  uint64_t high, low;
  uint64_t cell_x() const { return low >> 32; }
  uint32_t ball() const { return static_cast<uint32_t>(low); }
  bool operator<(const CellKey& o) const { return high < o.high || (high == o.high && low < o.low); }
};

CellKey cell_key(uint64_t cx, uint64_t cy, uint64_t cz, uint32_t ball) {
  return {(cz << 32) | cy, (cx << 32) | ball};
}

// The cell grid: its minimum corner and cell edge.
struct CellGrid {
  Vec3 origin;
  double h;
};

// Refuses positions that are not finite; returns the bounding box's minimum corner and extent.
std::pair<Vec3, Vec3> bounding_box(std::span<const Vec3> position) {
  Vec3 lo = position[0], hi = position[0];
  for (size_t p = 0; p < position.size(); ++p) {
    const Vec3 v = position[p];
    if (!(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z)))
      throw std::runtime_error("broadphase: ball at row " + std::to_string(p) + " has position (" +
                               std::to_string(v.x) + ", " + std::to_string(v.y) + ", " + std::to_string(v.z) +
                               ") m, not finite");
    lo = {std::min(lo.x, v.x), std::min(lo.y, v.y), std::min(lo.z, v.z)};
    hi = {std::max(hi.x, v.x), std::max(hi.y, v.y), std::max(hi.z, v.z)};
  }
  return {lo, hi - lo};
}

// Cell edge >= the largest cutoff R_i + R_j + skin, with a margin that keeps a pair at exactly
// the cutoff inside the 27 cells despite rounding: a cell coordinate (x - x_min) / h is rounded
// twice (subtraction, division), each within 2^-53 relative, so the difference of two balls'
// coordinates is off by at most 2 * cells * 2^-52 cells; the margin is 1e-9 plus twice that.
CellGrid cell_grid(std::span<const Vec3> position, double cutoff_max) {
  const auto [origin, extent] = bounding_box(position);
  const double span = std::max({extent.x, extent.y, extent.z}) / cutoff_max;  // in cells
  if (!(span < kMaxCells))
    throw std::runtime_error("broadphase: the balls span " + std::to_string(span) +
                             " grid cells (2 R_max + skin each) along an axis, more than 2^30");
  return {origin, cutoff_max * (1.0 + 1e-9 + 4.0 * (span + 1.0) * 0x1p-52)};
}

// The balls in sorted order: their keys and SoA copies of their position and radius.
struct SortedBalls {
  std::vector<CellKey> key;
  std::vector<double> x, y, z, r;
};

void sort_by_cell(std::span<const Vec3> position, std::span<const double> radius, const CellGrid& grid,
                  SortedBalls& s) {
  const size_t n = position.size();
  s.key.resize(n);
  // cell coordinates start at 1, so that the neighbour cells x-1 and x+2 (the end of a row) exist
  const auto cell = [&](double v, double v0) { return static_cast<uint64_t>((v - v0) / grid.h) + 1; };
  tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 4096), [&](const auto& range) {
    for (size_t p = range.begin(); p != range.end(); ++p) {
      const Vec3 v = position[p];
      s.key[p] = cell_key(cell(v.x, grid.origin.x), cell(v.y, grid.origin.y), cell(v.z, grid.origin.z),
                          static_cast<uint32_t>(p));
    }
  });
  tbb::parallel_sort(s.key.begin(), s.key.end());
  s.x.resize(n);
  s.y.resize(n);
  s.z.resize(n);
  s.r.resize(n);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 4096), [&](const auto& range) {
    for (size_t k = range.begin(); k != range.end(); ++k) {
      const uint32_t b = s.key[k].ball();
      s.x[k] = position[b].x;
      s.y[k] = position[b].y;
      s.z[k] = position[b].z;
      s.r[k] = radius[b];
    }
  });
}

// Start of each occupied cell's run in the sorted list, and n at the end.
std::vector<size_t> cell_starts(const std::vector<CellKey>& key) {
  std::vector<size_t> start{0};
  for (size_t k = 1; k < key.size(); ++k)
    if (key[k].high != key[k - 1].high || key[k].cell_x() != key[k - 1].cell_x()) start.push_back(k);
  start.push_back(key.size());
  return start;
}

// The pairs one block of cells found, each as (lower index << 32) | higher index.
using BlockPairs = std::vector<uint64_t>;

// For every ball of the cell [begin, end) of the sorted list, appends to `found` its pairs with
// the balls after it in the sorted list (a half shell: each pair is met once, from the ball
// that comes first). Those lie in the cell's own row (x-1..x+1) after the ball and in the 4 rows
// after it (y+1 at z, then y-1..y+1 at z+1), each a run of the sorted list found by binary
// search; the 4 rows before the own row come before the cell in the sorted list. The distance
// test is the one of the pair in index order (R_lower + skin + R_higher, the difference of the
// positions in either sign has the same square), so it does not depend on which ball met the
// pair. The test loop is branch-free (the pair is always written to `scratch`, the count
// advances only on a hit), so it does not stall on mispredictions.
void cell_pairs(size_t begin, size_t end, const SortedBalls& s, double skin, std::vector<uint64_t>& scratch,
                BlockPairs& found) {
  const CellKey c = s.key[begin];
  const uint64_t cx = c.cell_x(), cy = c.high & 0xffffffffu, cz = c.high >> 32;
  const auto search = [&](size_t from, const CellKey& key) {
    return static_cast<size_t>(std::lower_bound(s.key.begin() + from, s.key.end(), key) - s.key.begin());
  };
  constexpr int kOwnRow = 4, kRows = 9 - kOwnRow;  // rows 4..8 of the 3x3 (y, z) offsets
  size_t row_begin[kRows], row_end[kRows], neighbourhood = 0;
  for (int row = 0; row < kRows; ++row) {
    const int offset = kOwnRow + row;
    const uint64_t y = cy + offset % 3 - 1, z = cz + offset / 3 - 1;
    row_begin[row] = row == 0 ? begin : search(row_end[row - 1], cell_key(cx - 1, y, z, 0));
    row_end[row] = search(row == 0 ? end : row_begin[row], cell_key(cx + 2, y, z, 0));
    neighbourhood += row_end[row] - row_begin[row];
  }
  if (scratch.size() < neighbourhood) scratch.resize(neighbourhood);
  uint64_t* out = scratch.data();
  for (size_t k = begin; k != end; ++k) {
    const uint32_t i = s.key[k].ball();
    const Vec3 xi{s.x[k], s.y[k], s.z[k]};
    const double ri = s.r[k];
    size_t count = 0;
    for (int row = 0; row < kRows; ++row)
      for (size_t m = row == 0 ? k + 1 : row_begin[row]; m != row_end[row]; ++m) {
        const uint32_t j = s.key[m].ball();
        const Vec3 d{s.x[m] - xi.x, s.y[m] - xi.y, s.z[m] - xi.z};
        const bool i_lower = i < j;
        const double cut = ((i_lower ? ri : s.r[m]) + skin) + (i_lower ? s.r[m] : ri);  // R_lo + skin + R_hi
        out[count] = (uint64_t{std::min(i, j)} << 32) | std::max(i, j);
        count += static_cast<size_t>(norm2(d) < cut * cut);  // no branch
      }
    found.insert(found.end(), out, out + count);
  }
}

}  // namespace

void find_candidate_pairs(std::span<const Vec3> position, std::span<const double> radius, double skin,
                          PairList& out) {
  out.clear();
  const size_t n = position.size();
  if (n < 2) return;
  const double rmax = *std::max_element(radius.begin(), radius.end());
  const CellGrid grid = cell_grid(position, 2.0 * rmax + skin);
  SortedBalls sorted;
  sort_by_cell(position, radius, grid, sorted);
  const std::vector<size_t> cell = cell_starts(sorted.key);
  const size_t cells = cell.size() - 1;

  constexpr size_t kCellsPerBlock = 64;  // fixed blocks: each has its own buffer
  std::vector<BlockPairs> found((cells + kCellsPerBlock - 1) / kCellsPerBlock);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, found.size(), 1), [&](const auto& range) {
    std::vector<uint64_t> scratch;  // one per task
    for (size_t b = range.begin(); b != range.end(); ++b)
      for (size_t c = b * kCellsPerBlock; c < std::min(cells, (b + 1) * kCellsPerBlock); ++c)
        cell_pairs(cell[c], cell[c + 1], sorted, skin, scratch, found[b]);
  });
  // a counting sort by the lower index (serial, in block order): pairs per ball, prefix sum,
  // then each pair's higher index into its lower ball's run
  std::vector<uint32_t> start(n + 1, 0);
  for (const BlockPairs& f : found)
    for (const uint64_t pair : f) ++start[(pair >> 32) + 1];
  for (size_t p = 0; p < n; ++p) start[p + 1] += start[p];
  out.i.resize(start[n]);
  out.j.resize(start[n]);
  std::vector<uint32_t> next(start.begin(), start.end() - 1);
  for (const BlockPairs& f : found)
    for (const uint64_t pair : f) out.j[next[pair >> 32]++] = static_cast<uint32_t>(pair);
  // each ball's run [start[i], start[i+1]), sorted so that the order is (i, j) whatever the
  // cell order
  tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 1024), [&](const auto& range) {
    for (size_t i = range.begin(); i != range.end(); ++i) {
      std::fill(out.i.begin() + start[i], out.i.begin() + start[i + 1], static_cast<uint32_t>(i));
      std::sort(out.j.begin() + start[i], out.j.begin() + start[i + 1]);
    }
  });
}

}  // namespace gf
