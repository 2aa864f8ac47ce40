// worlds.hpp: small worlds shared by the verification tests (two balls, ball and wall, chains).
#pragma once
#include <cstdint>

#include "ecs/world.hpp"
#include "kernels/systems.hpp"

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

inline void run_steps(World& w, uint64_t n) {
  for (uint64_t k = 0; k < n; ++k) step(w);
}

}  // namespace gf::test
