// spatial_sort.hpp: spatial (Morton, Z-order) reordering of particle rows, so that balls close in
// space are close in memory and the contact, bond and gather loops read particle data from cache.
// The order depends only on positions and row indices (ties broken by row), so it is the same at
// any thread count.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "ecs/vec3.hpp"
#include "ecs/world.hpp"

namespace gf {

// Rows in ascending Morton key of the cell (edge `cell`, m) that holds each position; the grid is
// coarsened if the extent would need more than 2^21 cells per axis (far-apart balls stay cheap).
std::vector<uint32_t> morton_order(std::span<const Vec3> position, double cell);

// Permutes the world's particle rows into Morton order (cell = the mean ball diameter) through
// World::permute, which remaps contacts, bonds and wall contacts. Bond rows keep their order
// (their indices are permanent), so call this before bonds are installed for the best locality.
void sort_particles_spatially(World& world);

}  // namespace gf
