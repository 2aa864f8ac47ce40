// systems.hpp: the systems of one timestep, in the fixed order step() runs them.
// Each system is a free function over the world's SoA tables, parallel over its work items
// (one contact, bond or particle per item) and writing only that item's own outputs, so a step
// is race-free and bitwise identical at any thread count.
#pragma once
#include <cstdint>
#include <optional>

#include "ecs/world.hpp"

namespace gf {

// 0. Central-difference integration with local damping using the forces of the last step;
//    moves walls kinematically and advances the clock.
void integrate(World& world);
//    The same, measuring in the same pass the largest ball displacement since the last
//    neighbour build (what max_displacement_since_build() would return afterwards; none when
//    the build's positions do not match the balls, which forces a rebuild anyway).
std::optional<double> integrate_measuring_displacement(World& world);
// 1. Broadphase when needed: rebuilds candidate pairs, ball-wall candidates, contact history,
//    the force-store incidence and the timestep when any ball moved more than half the skin.
//    Returns true if it rebuilt. Leaves the largest ball displacement since the last build in
//    neighbours.max_displacement (for the stability monitor); with a position that is not
//    finite it does not rebuild. moved: that displacement if the caller has measured it for the
//    current positions (integrate_measuring_displacement), else it is measured here.
bool update_neighbours(World& world, std::optional<double> moved = std::nullopt);
// 2. Ball-ball contact forces (law per contact, kernels/law_table.hpp) and parallel-bond forces
//    and breakage into the force store, one work item per candidate pair (a bonded pair's frame
//    is shared by its two laws); lists the bonds that broke this step in
//    world.bonds_broken_this_step (ascending), which is also their count.
void compute_pair_forces(World& world);
// 3. Appends the bonds broken this step to the crack catalogue (ascending bond index).
void record_cracks(World& world);
// 4. Ball-wall contact forces into the force store (same linear law as ball-ball).
void compute_wall_forces(World& world);
// 5. Gathers slot forces to particles (CSR, ascending slot order) and sums forces on walls.
void gather_forces(World& world);

// One full step in the order above (0 to 5), with the stability monitor's checks
// (kernels/stability_monitor.hpp; throws SimulationError with a diagnosis).
void step(World& world);

// Critical timestep (section 5.2) from the current contacts and bonds: dt_crit and the ball and
// degree of freedom that set it.
struct CriticalTimestep {
  double dt = 0.0;         // s (1e-6 if nothing interacts; 0 if a stiffness is not finite)
  uint32_t ball = 0;       // row of the limiting ball
  double stiffness = 0.0;  // its stiffness sum, N/m (or N m/rad if rotational)
  bool rotational = false;
};
CriticalTimestep critical_timestep(const World& world);
// The step the world runs at: dt = f dt_crit (f = integration.safety_factor).
double estimate_timestep(const World& world);
// Largest displacement of any ball since the last neighbour build (m); NaN if a position is
// not finite.
double max_displacement_since_build(const World& world);

}  // namespace gf
