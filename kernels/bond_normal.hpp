// bond_normal.hpp: where an intact bond's normal history lives. The normal of the last step is
// the history from which the bond's shear force and bending moment are rotated (bpm-physics.md
// 2.3). A bond that shares its pair's contact row (NeighbourState::contact_bond) on a linear row
// has the same history as the row: both are the pair's normal of the last step. So the pair
// kernel keeps it once, in ContactTable::normal, and rotates both laws' vectors by one turn.
// Every other bond keeps its own in BondTable::normal: a lone bond, a bond whose row is a smooth
// joint (its row's normal is the joint's), a bond that is not intact (the normal it broke with).
// A rebuild of the neighbour list moves the shared normals out of the old rows into their bonds
// and back into the new rows (kernels/neighbour_list.cpp).
#pragma once
#include <cstdint>

#include "ecs/bonds.hpp"
#include "ecs/contacts.hpp"

namespace gf {

// Whether bond b, which shares contact row c, keeps its normal history in that row.
inline bool normal_in_row(const ContactTable& C, const BondTable& B, size_t c, uint32_t b) {
  return B.state[b] == BondState::Intact && C.law[c] == ContactLaw::Linear;
}

}  // namespace gf
