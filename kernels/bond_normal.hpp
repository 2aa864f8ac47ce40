// bond_normal.hpp: where an intact bond's normal history lives. The normal of the last step is
// the history from which the bond's shear force and bending moment are rotated (bpm-physics.md
// 2.3). A bond that shares its pair's contact row (NeighbourState::contact_bond) on a linear row
// has the same history as the row: both are the pair's normal of the last step. So the pair
// kernel keeps it once, in ContactTable::normal, and rotates both laws' vectors by one turn.
// Every other intact bond keeps its own in BondTable::normal, a sparse column (ecs/columns.hpp)
// with entries for these bonds only: a lone bond, a bond whose row is a smooth joint (its row's
// normal is the joint's). A rebuild of the neighbour list takes every intact bond's history out
// of the old rows and entries and gives it to the new ones (kernels/neighbour_list.cpp), so the
// entries are the bonds that had no linear row at the last build. A bond that breaks leaves the
// normal it broke with where it kept its history (its entry, or its row, which the contact law
// wrote with the step's normal), for the crack catalogue of that step (bond_normal() below).
#pragma once
#include <cassert>
#include <cstdint>
#include <utility>

#include "ecs/bonds.hpp"
#include "ecs/contacts.hpp"

namespace gf {

// Whether bond b, which shares contact row c, keeps its normal history in that row.
inline bool normal_in_row(const ContactTable& C, const BondTable& B, size_t c, uint32_t b) {
  return B.state[b] == BondState::Intact && C.law[c] == ContactLaw::Linear;
}

// The normal history of bond b, one that keeps its own (no linear row at the last build).
inline const Vec3& own_normal(const BondTable& B, size_t b) {
  const Vec3* n = B.normal.find(b);
  assert(n && "a bond without a linear contact row keeps its own normal");
  return *n;
}

inline Vec3& own_normal(BondTable& B, size_t b) { return const_cast<Vec3&>(own_normal(std::as_const(B), b)); }

// Bond b's normal: the history of an intact bond, or the normal a bond broke with in the step it
// broke: its own entry if it has one, else its pair's row's.
inline Vec3 bond_normal(const ContactTable& C, const BondTable& B, uint32_t b) {
  if (const Vec3* n = B.normal.find(b)) return *n;
  const size_t c = lower_bound_pair(C, B.i[b], B.j[b]);
  assert(c < C.size() && C.i[c] == B.i[b] && C.j[c] == B.j[b] && "a bond without its own normal has a row");
  return C.normal[c];
}

}  // namespace gf
