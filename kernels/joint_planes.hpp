// joint_planes.hpp: geometry of defect joint planes and the rule that gives new ball-ball
// contacts crossing a joint plane the smooth-joint law (bpm-physics.md section 3.3 step 4).
#pragma once
#include <cstddef>

#include "ecs/world.hpp"

namespace gf {

// True if the segment x1 -> x2 crosses joint plane jp inside its extent (section 3.3 step 2).
bool segment_crosses_joint(const JointPlaneTable& joints, size_t jp, const Vec3& x1, const Vec3& x2);

// Called by the neighbour list for each newly created contact row c: if the pair crosses a
// joint plane (lowest index wins), switch the row to the smooth-joint law of that plane,
// starting force-free. Rows that cross no plane are left unchanged.
void assign_joint_law(World& world, size_t c);

}  // namespace gf
