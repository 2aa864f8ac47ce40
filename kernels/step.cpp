// step.cpp: one timestep = the systems of kernels/systems.hpp in their fixed order, PFC's cycle
// (bpm-physics.md section 5.5): integrate with the forces of the last step (positions to t+dt),
// then neighbours, interaction forces at the new positions (whose increments V dt are exactly
// the motion just made) and the gather. After step() the particle forces match the positions.
#include "kernels/systems.hpp"

namespace gf {

void step(World& world) {
  if (world.clock.dt <= 0.0) update_neighbours(world);  // first step: dt from the estimate
  integrate(world);
  update_neighbours(world);
  compute_pair_forces(world);
  record_cracks(world);
  compute_wall_forces(world);
  gather_forces(world);
}

}  // namespace gf
