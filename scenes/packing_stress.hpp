// packing_stress.hpp: the mean stress a packing carries in its vessel and how it responds to a
// uniform change of all radii; genesis uses them to report the locked-in stress and to install
// the Potyondy & Cundall (2004) isotropic stress before bonding (bpm-physics.md 4.1 step 2).
#pragma once
#include "ecs/world.hpp"

namespace gf {

// Mean stress from the contacts, p = (1/3V) sum_c F_c . L_c (compression positive), with L the
// branch vector x2 - x1 (ball-ball) or centre to contact point (ball-wall).
double mean_contact_stress(const World& world, double volume);

// dp/ds for all radii scaled by s about s = 1 at fixed centres: each touching contact's overlap
// grows by (R1 + R2) ds (ball-wall: R ds), so dp/ds = (1/3V) sum_c kn_c (R1 + R2) L_c.
double mean_stress_per_radius_scale(const World& world, double volume);

}  // namespace gf
