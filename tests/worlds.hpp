// worlds.hpp: small worlds shared by the verification tests (two balls, ball and wall, chains,
// a crushed bonded block), and the hash of a world's state that the determinism tests compare.
#pragma once
#include <cstdint>
#include <random>
#include <vector>

#include "ecs/world.hpp"
#include "kernels/systems.hpp"
#include "scenes/bonding.hpp"

namespace gf::test {

// Two balls on the x axis, centres 2R + gap apart, no damping, no gravity.
inline World two_balls(double radius, double gap, double density, double modulus) {
  World w;
  w.materials.density = density;
  w.materials.contact.modulus = modulus;
  w.materials.bond.modulus = modulus;
  w.integration.local_damping = 0.0;
  w.add_particle({0, 0, 0}, radius);
  w.add_particle({2 * radius + gap, 0, 0}, radius);
  return w;
}

// One ball above a floor wall (normal +z) at centre height R + gap.
inline World ball_on_floor(double radius, double gap, double density, double modulus) {
  World w;
  w.materials.density = density;
  w.materials.wall.modulus = modulus;
  w.integration.local_damping = 0.0;
  w.add_particle({0, 0, radius + gap}, radius);
  w.add_wall("floor", WallKind::Platen, {0, 0, 0}, {0, 0, 1}, 0.0);
  return w;
}

// Two kinematic (fixed-velocity) balls touching on the x axis, joined by a parallel bond.
inline World bonded_pair(double radius, const BondMaterial& bond) {
  World w;
  w.materials.bond = bond;
  w.integration.local_damping = 0.0;
  w.add_particle({0, 0, 0}, radius);
  w.add_particle({2 * radius, 0, 0}, radius);
  w.particles.flags[0] |= kParticleFixed;
  w.particles.flags[1] |= kParticleFixed;
  return w;
}

// A jittered, polydisperse bonded block crushed fast between platens with weak bonds, so that
// contacts form, slide and bonds break in both modes within a few thousand steps.
inline World crushed_block() {
  World w;
  w.materials.bond.tensile_strength = 2e6;
  w.materials.bond.cohesion = 2e6;
  std::mt19937_64 rng(7);
  auto unit = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  const double R = 0.25e-3, d = 2 * R;
  const int n = 9;
  // The draws are sequenced one statement each: as two arguments of add_particle they would be
  // evaluated in an order the standard leaves unspecified (GCC 12 drew the radius first, clang 14
  // the jitter first: two different blocks). This is the order GCC took, so the golden hash stays.
  for (int k = 0; k < 2 * n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double radius = R * (0.9 + 0.1 * unit());
        const double jitter_x = 0.05 * R * unit();
        const double jitter_y = 0.05 * R * unit();
        w.add_particle({R + d * i + jitter_x, R + d * j + jitter_y, R + d * k}, radius);
      }
  w.add_wall("bottom", WallKind::Platen, {0, 0, 0}, {0, 0, 1}, 0.0);
  w.add_wall("top", WallKind::Platen, {0, 0, d * 2 * n}, {0, 0, -1}, 0.0);
  install_bonds(w, w.materials.bond, 0.3 * R);
  w.walls.velocity[0] = {0, 0, 0.5};
  w.walls.velocity[1] = {0, 0, -0.5};
  return w;
}

inline void run_steps(World& w, uint64_t n) {
  for (uint64_t k = 0; k < n; ++k) step(w);
}

// FNV-1a over the bytes of a column.
template <class T>
void hash_bytes(uint64_t& h, const std::vector<T>& v) {
  const auto* p = reinterpret_cast<const unsigned char*>(v.data());
  for (size_t k = 0; k < v.size() * sizeof(T); ++k) h = (h ^ p[k]) * 1099511628211ull;
}

// The bits of the trajectory and the crack catalogue: positions, velocities, spins, bond forces
// and every crack's step, ball and mode. Equal hashes: bitwise the same run.
inline uint64_t state_hash(const World& w) {
  uint64_t h = 1469598103934665603ull;
  hash_bytes(h, w.particles.position);
  hash_bytes(h, w.particles.velocity);
  hash_bytes(h, w.particles.spin);
  hash_bytes(h, w.bonds.normal_force);
  for (const auto& c : w.cracks) {
    h = (h ^ c.step) * 1099511628211ull;
    h = (h ^ c.id1) * 1099511628211ull;
    h = (h ^ static_cast<uint64_t>(c.mode)) * 1099511628211ull;
  }
  return h;
}

}  // namespace gf::test
