// broadphase.cpp: candidate pairs from an OpenVDB sparse grid (tools::PointIndexGrid).
// Balls are binned into cubic voxels of edge h = 2 R_max + skin (cell-centred: voxel = round(x/h)),
// so every partner of a ball lies in the 3x3x3 voxels around its own. Only occupied voxels exist
// (8^3-voxel leaves in a sparse tree), so a few far-apart balls cost nothing extra.
// The search walks the occupied voxels leaf by leaf (performance.md 2.2: no radial query per
// ball): one voxel-box query per occupied voxel collects the neighbourhood's balls into a small
// SoA buffer, and every ball of the voxel is tested against it with our own distance test.
// One pass keeps each leaf's balls with their partners j > i (per leaf, so each buffer has one
// writer); a prefix sum of the counts then places each ball's run in the output, where it is
// sorted, giving the (i, j) order whatever the voxel order or thread schedule.
#include "kernels/broadphase.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <string>

#include <openvdb/openvdb.h>
#include <openvdb/tools/PointIndexGrid.h>
#include <tbb/parallel_for.h>

namespace gf {
namespace {

using openvdb::tools::PointIndexGrid;
using openvdb::tools::PointIndexTree;
using LeafNode = PointIndexTree::LeafNodeType;

// The PointArray interface OpenVDB asks for, over our position column (no copy).
struct PositionArray {
  using PosType = openvdb::Vec3R;
  std::span<const Vec3> x;
  size_t size() const { return x.size(); }
  void getPos(size_t n, PosType& xyz) const { xyz = PosType(x[n].x, x[n].y, x[n].z); }
};

// Balls of one 3x3x3 voxel neighbourhood, gathered for the distance tests, and the partners
// found for one ball.
struct Neighbourhood {
  std::vector<uint32_t> index;
  std::vector<double> x, y, z, r;
  std::vector<uint32_t> partners;
  void clear() {
    index.clear();
    x.clear();
    y.clear();
    z.clear();
    r.clear();
  }
};

void initialize_openvdb() {
  static std::once_flag once;
  std::call_once(once, [] { openvdb::initialize(); });
}

// Voxel coordinates are 32-bit: refuse positions that are not finite or beyond 2^30 voxels.
void check_grid_range(std::span<const Vec3> position, double h) {
  constexpr double kLimit = 1073741824.0;  // 2^30 voxels
  for (size_t p = 0; p < position.size(); ++p) {
    const Vec3 v = position[p];
    if (!(std::fabs(v.x / h) < kLimit && std::fabs(v.y / h) < kLimit && std::fabs(v.z / h) < kLimit))
      throw std::runtime_error("broadphase: ball at row " + std::to_string(p) + " has position (" +
                               std::to_string(v.x) + ", " + std::to_string(v.y) + ", " + std::to_string(v.z) +
                               ") m, not finite or beyond 2^30 grid cells");
  }
}

// For every ball i of the occupied voxel (leaf, offset), calls visit(i, partners, count) with
// its partners j > i (in neighbourhood order). The test loop is branch-free (the partner is
// always written, the count advances only on a hit), so it does not stall on mispredictions.
template <class Visit>
void voxel_pairs(const LeafNode& leaf, openvdb::Index offset, PointIndexGrid::ConstAccessor& acc,
                 openvdb::tools::PointIndexIterator<PointIndexTree>& it, Neighbourhood& nb,
                 std::span<const Vec3> position, std::span<const double> radius, double skin, Visit&& visit) {
  const PointIndexTree::ValueType *begin = nullptr, *end = nullptr;
  leaf.getIndices(offset, begin, end);
  const openvdb::Coord c = leaf.offsetToGlobalCoord(offset);
  it.searchAndUpdate(openvdb::CoordBBox(c.offsetBy(-1), c.offsetBy(1)), acc);
  nb.clear();
  for (; it; ++it) {
    const uint32_t j = *it;
    nb.index.push_back(j);
    nb.x.push_back(position[j].x);
    nb.y.push_back(position[j].y);
    nb.z.push_back(position[j].z);
    nb.r.push_back(radius[j]);
  }
  nb.partners.resize(nb.index.size());
  uint32_t* out = nb.partners.data();
  for (const auto* p = begin; p != end; ++p) {
    const uint32_t i = *p;
    const Vec3 xi = position[i];
    const double ri = radius[i] + skin;
    size_t count = 0;
    for (size_t k = 0; k < nb.index.size(); ++k) {
      const Vec3 d{nb.x[k] - xi.x, nb.y[k] - xi.y, nb.z[k] - xi.z};
      const double cut = ri + nb.r[k];  // R_i + skin + R_j
      out[count] = nb.index[k];
      count += static_cast<size_t>(nb.index[k] > i) & static_cast<size_t>(norm2(d) < cut * cut);  // no branch
    }
    visit(i, out, count);
  }
}

// One leaf's balls as the search met them, each with its partner count, and all their partners
// in the same order.
struct LeafPairs {
  std::vector<uint32_t> ball, count, partners;
};

// Runs voxel_pairs over every occupied voxel, in parallel over leaves; leaf l's balls and
// partners go to found[l].
void find_leaf_pairs(const PointIndexGrid& grid, const std::vector<const LeafNode*>& leaves,
                     std::span<const Vec3> position, std::span<const double> radius, double skin,
                     std::vector<LeafPairs>& found) {
  tbb::parallel_for(tbb::blocked_range<size_t>(0, leaves.size(), 1), [&](const auto& range) {
    auto acc = grid.getConstAccessor();  // one accessor and one iterator per task
    openvdb::tools::PointIndexIterator<PointIndexTree> it;
    Neighbourhood nb;
    for (size_t l = range.begin(); l != range.end(); ++l) {
      LeafPairs& f = found[l];
      for (auto v = leaves[l]->cbeginValueOn(); v; ++v)
        voxel_pairs(*leaves[l], v.pos(), acc, it, nb, position, radius, skin,
                    [&](uint32_t i, const uint32_t* partners, size_t count) {
                      f.ball.push_back(i);
                      f.count.push_back(static_cast<uint32_t>(count));
                      f.partners.insert(f.partners.end(), partners, partners + count);
                    });
    }
  });
}

}  // namespace

void find_candidate_pairs(std::span<const Vec3> position, std::span<const double> radius, double skin,
                          PairList& out) {
  out.clear();
  const size_t n = position.size();
  if (n < 2) return;
  initialize_openvdb();
  const double rmax = *std::max_element(radius.begin(), radius.end());
  // Voxel edge >= the largest cutoff R_i + R_j + skin; the 1e-9 margin keeps a pair at exactly
  // the cutoff inside the 27 voxels despite rounding in world-to-index.
  const double h = (2.0 * rmax + skin) * (1.0 + 1e-9);
  check_grid_range(position, h);
  const auto xform = openvdb::math::Transform::createLinearTransform(h);
  const auto grid = openvdb::tools::createPointIndexGrid<PointIndexGrid>(PositionArray{position}, *xform);
  std::vector<const LeafNode*> leaves;
  grid->tree().getNodes(leaves);

  std::vector<LeafPairs> found(leaves.size());
  find_leaf_pairs(*grid, leaves, position, radius, skin, found);
  std::vector<uint32_t> start(n + 1, 0);  // partners per ball (a ball lies in one voxel), prefix sum
  for (const LeafPairs& f : found)
    for (size_t k = 0; k < f.ball.size(); ++k) start[f.ball[k] + 1] = f.count[k];
  for (size_t p = 0; p < n; ++p) start[p + 1] += start[p];
  out.i.resize(start[n]);
  out.j.resize(start[n]);
  // each ball's run [start[i], start[i+1]), sorted so that the order is (i, j) whatever the
  // voxel order
  tbb::parallel_for(tbb::blocked_range<size_t>(0, found.size(), 1), [&](const auto& range) {
    for (size_t l = range.begin(); l != range.end(); ++l) {
      const LeafPairs& f = found[l];
      const uint32_t* partners = f.partners.data();
      for (size_t k = 0; k < f.ball.size(); ++k) {
        const uint32_t i = f.ball[k];
        std::fill(out.i.begin() + start[i], out.i.begin() + start[i + 1], i);
        std::copy(partners, partners + f.count[k], out.j.begin() + start[i]);
        std::sort(out.j.begin() + start[i], out.j.begin() + start[i + 1]);
        partners += f.count[k];
      }
    }
  });
}

}  // namespace gf
