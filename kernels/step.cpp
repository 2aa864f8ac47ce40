// step.cpp: one timestep = the systems of kernels/systems.hpp in their fixed order, PFC's cycle
// (bpm-physics.md section 5.5): integrate with the forces of the last step (positions to t+dt),
// then neighbours, interaction forces at the new positions (whose increments V dt are exactly
// the motion just made) and the gather. After step() the particle forces match the positions.
// The stability monitor (kernels/stability_monitor.hpp) checks dt before the integration and
// the motion after the neighbour check (from its displacement reduction); a rebuild renews the
// monitor's travel bound. The integration measures the balls' displacement since the last build
// in its own pass, so the neighbour check reads no position again.
#include "kernels/stability_monitor.hpp"
#include "kernels/systems.hpp"

namespace gf {

void step(World& world) {
  if (world.clock.dt <= 0.0 && update_neighbours(world)) note_rebuild(world);  // first step: dt estimated
  check_timestep(world);
  const std::optional<double> moved = integrate_measuring_displacement(world);
  const bool rebuilt = update_neighbours(world, moved);
  check_motion(world);
  if (rebuilt) note_rebuild(world);
  compute_pair_forces(world);
  record_cracks(world);
  compute_wall_forces(world);
  gather_forces(world);
}

}  // namespace gf
