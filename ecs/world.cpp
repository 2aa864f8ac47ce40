// world.cpp: row bookkeeping of the world: adding rows, permuting and removing particles while
// keeping every particle reference (contacts, bonds, wall contacts) valid.
#include "ecs/world.hpp"

#include <algorithm>
#include <numbers>
#include <string>

#include "ecs/columns.hpp"

namespace gf {
namespace {

// Renumbers pair endpoints through `map` (old row -> new row, or -1 = removed), drops pairs with
// a removed end, swaps ends so that i < j (negating the vectors that act on body 2), and returns
// the surviving rows in (i, j) order when `sort` is set.
template <class Negate>
std::vector<uint32_t> remap_pairs(std::vector<uint32_t>& i, std::vector<uint32_t>& j,
                                  std::span<const int64_t> map, bool sort, Negate&& negate) {
  std::vector<uint32_t> keep;
  keep.reserve(i.size());
  for (size_t r = 0; r < i.size(); ++r) {
    const int64_t a = map[i[r]], b = map[j[r]];
    if (a < 0 || b < 0) continue;
    i[r] = static_cast<uint32_t>(std::min(a, b));
    j[r] = static_cast<uint32_t>(std::max(a, b));
    if (a > b) negate(r);
    keep.push_back(static_cast<uint32_t>(r));
  }
  if (sort) {
    std::sort(keep.begin(), keep.end(), [&](uint32_t p, uint32_t q) {
      return i[p] != i[q] ? i[p] < i[q] : j[p] < j[q];  // (i, j) is unique: a total order
    });
  }
  return keep;
}

}  // namespace

uint32_t World::add_particle(const Vec3& position, double radius, uint32_t group) {
  const double mass = materials.density * 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
  append_row(particles, next_id++, position, Vec3{}, Vec3{}, Vec3{}, Vec3{}, Vec3{}, radius, mass,
             0.4 * mass * radius * radius, group, uint32_t{0});
  neighbours.valid = false;
  return static_cast<uint32_t>(particles.size() - 1);
}

uint32_t World::add_wall(const char* name, WallKind kind, const Vec3& point, const Vec3& normal,
                         double friction) {
  append_row(walls, std::string(name), kind, point, (1.0 / norm(normal)) * normal, Vec3{}, Vec3{}, friction);
  neighbours.valid = false;
  return static_cast<uint32_t>(walls.size() - 1);
}

void World::update_mass_from_density() {
  for (size_t p = 0; p < particles.size(); ++p) {
    const double r = particles.radius[p];
    particles.mass[p] = materials.density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
    particles.inertia[p] = 0.4 * particles.mass[p] * r * r;
  }
}

void World::permute(std::span<const uint32_t> order) {
  std::vector<int64_t> map(particles.size(), -1);
  for (size_t r = 0; r < order.size(); ++r) map[order[r]] = static_cast<int64_t>(r);
  gather_rows(particles, order);

  auto keep = remap_pairs(contacts.i, contacts.j, map, true, [&](size_t r) {
    contacts.shear_force[r] = -contacts.shear_force[r];
    contacts.normal[r] = -contacts.normal[r];
  });
  gather_rows(contacts, keep);

  keep = remap_pairs(bonds.i, bonds.j, map, false, [&](size_t r) {
    bonds.shear_force[r] = -bonds.shear_force[r];
    bonds.bend_moment[r] = -bonds.bend_moment[r];
    if (Vec3* n = bonds.normal.find(r)) *n = -*n;
  });
  gather_rows(bonds, keep);

  std::vector<uint32_t> wkeep(wall_contacts.size());
  for (size_t r = 0; r < wkeep.size(); ++r) {
    wall_contacts.ball[r] = static_cast<uint32_t>(map[wall_contacts.ball[r]]);
    wkeep[r] = static_cast<uint32_t>(r);
  }
  std::sort(wkeep.begin(), wkeep.end(), [&](uint32_t p, uint32_t q) {
    const auto& b = wall_contacts.ball;
    const auto& w = wall_contacts.wall;
    return b[p] != b[q] ? b[p] < b[q] : w[p] < w[q];
  });
  gather_rows(wall_contacts, wkeep);
  if (!neighbours.position_at_build.empty()) gather_column(neighbours.position_at_build, order);
  neighbours.valid = false;
}

void World::remove(std::span<const uint8_t> remove) {
  std::vector<uint32_t> order;
  std::vector<int64_t> map(particles.size(), -1);
  for (size_t p = 0; p < particles.size(); ++p) {
    if (remove[p]) continue;
    map[p] = static_cast<int64_t>(order.size());
    order.push_back(static_cast<uint32_t>(p));
  }
  gather_rows(particles, order);
  auto keep = remap_pairs(contacts.i, contacts.j, map, false, [](size_t) {});
  gather_rows(contacts, keep);
  keep = remap_pairs(bonds.i, bonds.j, map, false, [](size_t) {});
  gather_rows(bonds, keep);
  std::vector<uint32_t> wkeep;
  for (size_t r = 0; r < wall_contacts.size(); ++r) {
    const int64_t b = map[wall_contacts.ball[r]];
    if (b < 0) continue;
    wall_contacts.ball[r] = static_cast<uint32_t>(b);
    wkeep.push_back(static_cast<uint32_t>(r));
  }
  gather_rows(wall_contacts, wkeep);
  neighbours.position_at_build.clear();
  neighbours.valid = false;
}

int64_t World::row_of(uint64_t id) const {
  for (size_t p = 0; p < particles.size(); ++p)
    if (particles.id[p] == id) return static_cast<int64_t>(p);
  return -1;
}

}  // namespace gf
