// neighbour_list.cpp: the Verlet neighbour list. Candidate ball-ball pairs within the skin and
// ball-wall candidates are rebuilt only when a ball may have closed the skin since the last
// build: 2 max|dx_ball| > skin (ball-ball) or max|dx_ball| + max|dx_wall| > skin (ball-wall).
// Contact history is carried over by a merge of the old and new (i, j)-sorted lists, column by
// column in place (a rebuild holds one column twice, not the old and the new table). After a
// rebuild bonds are paired with their contact rows, the force-store slots and the CSR incidence
// are laid out again and dt is re-estimated.
#include <algorithm>
#include <cmath>
#include <optional>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include "ecs/columns.hpp"
#include "kernels/bond_normal.hpp"
#include "kernels/broadphase.hpp"
#include "kernels/contact_stiffness.hpp"
#include "kernels/displacement_max.hpp"
#include "kernels/joint_planes.hpp"
#include "kernels/systems.hpp"

namespace gf {
namespace {

double default_skin(const World& world) {
  const auto& r = world.particles.radius;
  if (r.empty()) return 0.0;
  return 0.2 * *std::min_element(r.begin(), r.end());
}

constexpr uint32_t kFreshRow = 0xffffffffu;  // a candidate pair that had no row before the rebuild

// For every candidate pair, its row in the old table (both sorted by (i, j)), or kFreshRow.
// Parallel over blocks of pairs: each block finds its start in the old table by binary search,
// then merges linearly.
std::vector<uint32_t> old_rows_of(const ContactTable& old, const PairList& pairs) {
  std::vector<uint32_t> source(pairs.size());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, pairs.size(), 4096), [&](const auto& range) {
    if (range.empty()) return;
    size_t o = lower_bound_pair(old, pairs.i[range.begin()], pairs.j[range.begin()]);
    for (size_t c = range.begin(); c != range.end(); ++c) {
      const uint32_t a = pairs.i[c], b = pairs.j[c];
      while (o < old.size() && (old.i[o] < a || (old.i[o] == a && old.j[o] < b))) ++o;
      const bool kept = o < old.size() && old.i[o] == a && old.j[o] == b;
      source[c] = kept ? static_cast<uint32_t>(o) : kFreshRow;
    }
  });
  return source;
}

// New value c of one column is old value source[c], or value-initialised for a fresh row (its
// row is set afterwards). The old buffer goes when the new one is complete, so a rebuild holds
// one column twice at a time, not the whole table.
template <class T>
void carry_column(std::vector<T>& column, const std::vector<uint32_t>& source) {
  std::vector<T> carried(source.size());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, source.size(), 4096), [&](const auto& range) {
    for (size_t c = range.begin(); c != range.end(); ++c)
      if (source[c] != kFreshRow) carried[c] = column[source[c]];
  });
  column.swap(carried);
}

// New rows for the candidate pairs; a pair already in the old table (source: its old row, from
// old_rows_of) keeps its row's history. The table is rebuilt in place, column by column (carry_column), so
// that a rebuild of a large specimen does not hold the old and the new table at once: first the few
// smooth-joint rows' joint planes (a sparse column) follow their pairs, then the pairs become the i, j
// columns and every other column is carried over, then the fresh rows are set (in parallel, one task per
// row), and new rows across a flaw take their joint planes, in one task.
void merge_ball_contacts(World& world, PairList& pairs, const std::vector<uint32_t>& source) {
  const auto& P = world.particles;
  const auto& M = world.materials.contact;
  ContactTable& C = world.contacts;
  const size_t n = pairs.size();
  SparseColumn<uint32_t> joint;
  for (size_t k = 0; k < C.joint.entries(); ++k) {  // ascending old rows: ascending new rows
    const size_t o = C.joint.rows[k];
    const size_t c = lower_bound_pair(pairs, C.i[o], C.j[o]);
    if (c < n && pairs.i[c] == C.i[o] && pairs.j[c] == C.j[o]) joint.append(c, C.joint.values[k]);
  }
  C.joint = std::move(joint);
  C.i = std::move(pairs.i);
  C.j = std::move(pairs.j);
  pairs.clear();
  for_each_column(C, [&]<class Column>(Column& column) {
    if constexpr (!is_sparse_column<Column>)
      if (present(column) && static_cast<const void*>(&column) != &C.i &&
          static_cast<const void*>(&column) != &C.j)
        carry_column(column, source);
  });
  tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 4096), [&](const auto& range) {
    for (size_t c = range.begin(); c != range.end(); ++c) {
      if (source[c] != kFreshRow) continue;
      const uint32_t a = C.i[c], b = C.j[c];
      const double R1 = P.radius[a], R2 = P.radius[b];
      const double kn = contact_kn(M, R1, R2);
      const double ks = M.stiffness_ratio > 0.0 ? kn / M.stiffness_ratio : 0.0;
      const Vec3 d = P.position[b] - P.position[a];
      // i, j, law, kn, ks, ref_gap, shear_force, normal, joint (none: linear), normal_force
      set_row(C, c, a, b, ContactLaw::Linear, kn, ks, 0.0, Vec3{}, (1.0 / norm(d)) * d,
              std::optional<uint32_t>{}, 0.0);
    }
  });
  if (world.joints.size() == 0) return;
  for (size_t c = 0; c < n; ++c)                             // new contacts across a flaw (3.3 step 4)
    if (source[c] == kFreshRow) assign_joint_law(world, c);  // few: most rows survive a rebuild
}

// Ball-wall candidates (gap < skin), brute force over the few walls. Parallel and deterministic:
// count per ball, prefix sum, fill at the offsets; rows come out sorted by (ball, wall), and a
// row already in the old table (found by binary search on its ball) keeps its history.
void merge_wall_contacts(World& world, double skin) {
  const auto& P = world.particles;
  const auto& W = world.walls;
  const auto& M = world.materials.wall;
  const WallContactTable& old = world.wall_contacts;
  const size_t n = P.size();
  auto near_wall = [&](uint32_t a, uint32_t w) {
    return dot(P.position[a] - W.point[w], W.normal[w]) - P.radius[a] < skin;
  };
  std::vector<uint32_t> start(n + 1, 0);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 4096), [&](const auto& range) {
    for (size_t a = range.begin(); a != range.end(); ++a)
      for (uint32_t w = 0; w < W.size(); ++w) start[a + 1] += near_wall(static_cast<uint32_t>(a), w);
  });
  for (size_t a = 0; a < n; ++a) start[a + 1] += start[a];
  const size_t m = start[n];
  WallContactTable C;
  resize_rows(C, m);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 4096), [&](const auto& range) {
    for (size_t ball = range.begin(); ball != range.end(); ++ball) {
      if (start[ball] == start[ball + 1]) continue;
      const uint32_t a = static_cast<uint32_t>(ball);
      size_t o = std::lower_bound(old.ball.begin(), old.ball.end(), a) - old.ball.begin();
      size_t c = start[a];
      for (uint32_t w = 0; w < W.size(); ++w) {
        if (!near_wall(a, w)) continue;
        while (o < old.size() && old.ball[o] == a && old.wall[o] < w) ++o;
        if (o < old.size() && old.ball[o] == a && old.wall[o] == w) {  // keeps its history
          copy_row(C, c, old, o);
        } else {
          const double R = P.radius[a];
          const double kn = platen_contact_kn(M, R);
          const double ks = M.stiffness_ratio > 0.0 ? kn / M.stiffness_ratio : 0.0;
          // ball, wall, kn, ks, friction, ref_gap, shear_force, normal, normal_force
          set_row(C, c, a, w, kn, ks, W.friction[w], 0.0, Vec3{}, -W.normal[w], 0.0);
        }
        ++c;
      }
    }
  });
  world.wall_contacts = std::move(C);
}

// The contact row each bond shares: each bond finds the row of its pair by binary search on the
// (i, j)-sorted rows, and the first bond of a pair (ascending bond index) shares it. A bond whose
// pair is no candidate (stretched beyond the skin), or a second bond on one pair, shares none
// (kNoBond). A function of the two tables only, so it holds for the old tables at a rebuild
// even after a permutation or removal made NeighbourState::contact_bond stale.
std::vector<uint32_t> shared_rows(const ContactTable& C, const BondTable& B) {
  std::vector<uint32_t> row(B.size());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, B.size(), 4096), [&](const auto& range) {
    for (size_t b = range.begin(); b != range.end(); ++b) {
      const size_t c = lower_bound_pair(C, B.i[b], B.j[b]);
      const bool found = c < C.size() && C.i[c] == B.i[b] && C.j[c] == B.j[b];
      row[b] = found ? static_cast<uint32_t>(c) : kNoBond;
    }
  });
  std::vector<uint8_t> taken(C.size(), 0);
  for (size_t b = 0; b < B.size(); ++b) {
    if (row[b] == kNoBond) continue;
    if (taken[row[b]])
      row[b] = kNoBond;
    else
      taken[row[b]] = 1;
  }
  return row;
}

// Before the old contact rows go: the normal history of every intact bond whose history the
// merge does not carry (kernels/bond_normal.hpp): its own entry, or its row's normal where its
// pair is no candidate any more. The others keep theirs in a linear row whose pair is a candidate
// again, and merge_ball_contacts carries it with the row. source: each candidate pair's old row
// (old_rows_of). A sparse column, so that a rebuild does not hold a normal for every bond.
SparseColumn<Vec3> normals_not_carried(const World& world, const std::vector<uint32_t>& source) {
  const auto& C = world.contacts;
  const auto& B = world.bonds;
  const std::vector<uint32_t> row = shared_rows(C, B);
  std::vector<uint8_t> carried(C.size(), 0);
  for (const uint32_t o : source)
    if (o != kFreshRow) carried[o] = 1;
  SparseColumn<Vec3> history;
  for (size_t b = 0; b < B.size(); ++b) {
    if (B.state[b] != BondState::Intact) continue;
    const bool in_row = row[b] != kNoBond && normal_in_row(C, B, row[b], static_cast<uint32_t>(b));
    if (!in_row)
      history.append(b, own_normal(B, b));
    else if (!carried[row[b]])
      history.append(b, C.normal[row[b]]);
  }
  return history;
}

// The bonds that share the new rows (NeighbourState::contact_bond); the others are lone bonds,
// each with its own slot. Then every intact bond's normal history goes to its new place: a
// shared linear row, or the bond's own entry (the new entries replace the old ones). A history
// that is not in `moved` (normals_not_carried) is in the new row of the bond's pair already.
void pair_bonds_with_contacts(World& world, const SparseColumn<Vec3>& moved) {
  auto& C = world.contacts;
  auto& B = world.bonds;
  auto& N = world.neighbours;
  const std::vector<uint32_t> row = shared_rows(C, B);
  N.contact_bond.assign(C.size(), kNoBond);
  N.lone_bonds.clear();
  SparseColumn<Vec3> own;
  size_t next = 0;  // moved's entries, ascending bonds like b
  for (size_t b = 0; b < B.size(); ++b) {
    if (row[b] == kNoBond)
      N.lone_bonds.push_back(static_cast<uint32_t>(b));
    else
      N.contact_bond[row[b]] = static_cast<uint32_t>(b);
    if (B.state[b] != BondState::Intact) continue;
    const bool in_row = row[b] != kNoBond && normal_in_row(C, B, row[b], static_cast<uint32_t>(b));
    const bool was_moved = next < moved.entries() && moved.rows[next] == b;
    if (was_moved) {
      const Vec3& history = moved.values[next++];
      if (in_row)
        C.normal[row[b]] = history;
      else
        own.append(b, history);
    } else if (!in_row) {  // carried with its pair's row, which it does not keep it in now
      own.append(b, C.normal[lower_bound_pair(C, B.i[b], B.j[b])]);
    }
  }
  B.normal = std::move(own);
}

// Slots [pairs | lone bonds | wall contacts]; CSR rows list each particle's slots in ascending order.
void layout_force_store(World& world) {
  auto& S = world.store;
  const auto& C = world.contacts;
  const auto& B = world.bonds;
  const auto& W = world.wall_contacts;
  const auto& lone = world.neighbours.lone_bonds;
  S.pair_begin = 0;
  S.lone_bond_begin = C.size();
  S.wall_begin = C.size() + lone.size();
  const size_t slots = S.wall_begin + W.size();
  assign_rows(S, slots);
  const size_t n = world.particles.size();
  S.offset.assign(n + 1, 0);
  for (size_t c = 0; c < C.size(); ++c) {
    ++S.offset[C.i[c] + 1];
    ++S.offset[C.j[c] + 1];
  }
  for (uint32_t b : lone) {
    ++S.offset[B.i[b] + 1];
    ++S.offset[B.j[b] + 1];
  }
  for (size_t c = 0; c < W.size(); ++c) ++S.offset[W.ball[c] + 1];
  for (size_t p = 0; p < n; ++p) S.offset[p + 1] += S.offset[p];
  S.entry.assign(S.offset[n], 0);
  std::vector<uint32_t> fill(S.offset.begin(), S.offset.end() - 1);
  auto add = [&](uint32_t p, size_t slot, uint32_t side) {
    S.entry[fill[p]++] = static_cast<uint32_t>(slot << 1) | side;
  };
  for (size_t c = 0; c < C.size(); ++c) {
    add(C.i[c], S.pair_begin + c, 0);
    add(C.j[c], S.pair_begin + c, 1);
  }
  for (size_t k = 0; k < lone.size(); ++k) {
    add(B.i[lone[k]], S.lone_bond_begin + k, 0);
    add(B.j[lone[k]], S.lone_bond_begin + k, 1);
  }
  for (size_t c = 0; c < W.size(); ++c) add(W.ball[c], S.wall_begin + c, 0);
}

double max_wall_displacement(const World& world) {
  const auto& W = world.walls;
  const auto& ref = world.neighbours.wall_point_at_build;
  double m = 0.0;
  for (size_t w = 0; w < W.size() && w < ref.size(); ++w) m = std::max(m, norm(W.point[w] - ref[w]));
  return m;
}

}  // namespace

double max_displacement_since_build(const World& world) {
  const auto& x = world.particles.position;
  const auto& x0 = world.neighbours.position_at_build;
  const double max2 = tbb::parallel_reduce(
      tbb::blocked_range<size_t>(0, x.size(), 4096), 0.0,
      [&](const auto& r, double m) {
        DisplacementMax task{m, m == m};
        for (size_t p = r.begin(); p != r.end(); ++p) task.add(norm2(x[p] - x0[p]));
        return task.value();
      },
      DisplacementMax::join);
  return std::sqrt(max2);
}

bool update_neighbours(World& world, std::optional<double> moved) {
  auto& N = world.neighbours;
  if (N.skin <= 0.0) N.skin = default_skin(world);
  N.max_displacement = 0.0;
  if (N.valid && N.position_at_build.size() == world.particles.size() &&
      N.wall_point_at_build.size() == world.walls.size()) {
    const double dball = moved ? *moved : max_displacement_since_build(world);
    N.max_displacement = dball;
    if (!std::isfinite(dball)) return false;  // no grid of non-finite positions: the monitor stops
    const double dwall = max_wall_displacement(world);
    if (2.0 * dball <= N.skin && dball + dwall <= N.skin) return false;
  }
  PairList pairs;
  find_candidate_pairs(world.particles.position, world.particles.radius, N.skin, pairs);
  const std::vector<uint32_t> source = old_rows_of(world.contacts, pairs);
  const SparseColumn<Vec3> moved_normals = normals_not_carried(world, source);
  merge_ball_contacts(world, pairs, source);
  merge_wall_contacts(world, N.skin);
  pair_bonds_with_contacts(world, moved_normals);
  layout_force_store(world);
  N.position_at_build = world.particles.position;
  N.wall_point_at_build = world.walls.point;
  N.valid = true;
  ++N.builds;
  world.clock.dt = world.integration.fixed_dt > 0.0 ? world.integration.fixed_dt : estimate_timestep(world);
  return true;
}

}  // namespace gf
