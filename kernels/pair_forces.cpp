// pair_forces.cpp: the ball-ball system. One work item per candidate pair (contact row), its
// contact law and, if bonded, its parallel bond, writing one slot (kernels/pair_row.hpp). Rows
// go in blocks of the lane width W of the SIMD target chosen at start (kernels/pair_lanes.hpp),
// starting at multiples of W: a block of common-case rows runs in the lanes of one vector (same
// bits), any other block row by row. Tasks hold whole blocks, so the split into blocks does not
// depend on the thread count. Bonds whose pair is not a candidate contact (stretched beyond
// the skin) follow in a second loop, each in its own slot.
// A bond that breaks writes zero force from this step on; its last forces stay in its row until
// record_cracks() has catalogued them.
#include <algorithm>
#include <mutex>

#include "kernels/bond_normal.hpp"
#include "kernels/pair_lanes.hpp"
#include "kernels/pair_row.hpp"
#include "kernels/row_loops.hpp"
#include "kernels/systems.hpp"

namespace gf {
namespace {

// Lone bonds k0 .. k1 (rows of NeighbourState::lone_bonds), each in its own slot.
template <bool Rated>
void lone_bond_forces(World& world, size_t k0, size_t k1) {
  const auto& P = world.particles;
  const auto& B = world.bonds;
  auto& S = world.store;
  for (size_t k = k0; k != k1; ++k) {
    const uint32_t bond = world.neighbours.lone_bonds[k];
    const size_t slot = S.lone_bond_begin + k;
    if (B.state[bond] != BondState::Intact) {
      S.clear(slot);
      continue;
    }
    const uint32_t a = B.i[bond], b = B.j[bond];
    PairFrame f = pair_geometry(P, a, b);
    pair_motion(P, a, b, world.clock.dt, f);
    Vec3 F, M;
    add_bond<Rated>(world, bond, f, own_normal(B, bond), true, a, b, F, M);
    write_slot(S, slot, f, F, M);
  }
}

// Breaks are rare (a few per step at most), so one lock for all worlds costs nothing measurable.
std::mutex broken_bonds_lock;

}  // namespace

void note_broken_bond(World& world, size_t b) {
  const std::lock_guard<std::mutex> hold(broken_bonds_lock);
  world.bonds_broken_this_step.push_back(static_cast<uint32_t>(b));
}

void compute_pair_forces(World& world) {
  const auto& C = world.contacts;
  world.bonds_broken_this_step.clear();
  const auto& lone_bonds = world.neighbours.lone_bonds;
  const size_t width = lanes::width(), blocks = (C.size() + width - 1) / width;
  const size_t grain = 1024 / width;  // chunks of at least about 1024 rows
  for_row_chunks(0, blocks, grain,
                 [&](const auto& range) { lanes::pair_blocks(world, range.begin(), range.end()); });
  const bool rated = rate_law_on(world.materials.bond.rate);
  for_row_chunks(0, lone_bonds.size(), 256, [&](const auto& range) {
    if (rated)
      lone_bond_forces<true>(world, range.begin(), range.end());
    else
      lone_bond_forces<false>(world, range.begin(), range.end());
  });
  // The tasks listed their breaks in the order they ran; ascending order does not depend on it.
  std::sort(world.bonds_broken_this_step.begin(), world.bonds_broken_this_step.end());
}

}  // namespace gf
