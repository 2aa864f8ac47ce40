// bonding.hpp: installing parallel bonds (bpm-physics.md section 2.6) and relieving locked-in
// contact forces before loading (section 4.2).
#pragma once
#include "ecs/world.hpp"

namespace gf {

// Bonds every candidate ball-ball pair whose surface gap is at most gap_tolerance (m), with the
// world's bond material; bonds start stress-free. Lays out the force store and re-estimates dt
// with the new bond stiffnesses. Returns the number of bonds installed.
size_t install_bonds(World& world, double gap_tolerance);
// PFC practice: zero linear contact forces by moving each contact's reference gap to its
// current gap (g_r = g), so the bonded assembly starts stress-free.
void zero_contact_forces(World& world);

}  // namespace gf
