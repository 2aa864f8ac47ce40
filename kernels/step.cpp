// step.cpp: one timestep = the systems of kernels/systems.hpp in their fixed order.
#include "kernels/systems.hpp"

namespace gf {

void step(World& world) {
  update_neighbours(world);
  compute_contact_forces(world);
  compute_bond_forces(world);
  record_cracks(world);
  compute_wall_forces(world);
  gather_forces(world);
  integrate(world);
}

}  // namespace gf
