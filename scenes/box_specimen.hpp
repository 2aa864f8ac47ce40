// box_specimen.hpp: the built-in small bonded specimen of the first runnable job: a simple
// cubic lattice of equal balls, each touching its six neighbours, bonded, between two platens.
// Its axial stiffness has a closed form (column of bonds and platen contacts in series), which
// the tests and the run's summary compare against.
#pragma once
#include <cstdint>

#include "ecs/world.hpp"

namespace gf {

struct BoxSpecimenSettings {
  uint32_t nx = 8, ny = 8, nz = 12;  // balls along each axis
  double radius = 0.25e-3;           // m
  Materials materials;               // paper Tab. 3 defaults
};

// Builds the lattice, installs bonds between touching balls and adds platens "bottom" (normal
// +z) and "top" (normal -z) touching the end layers. The specimen spans [0, 2R n] on each axis.
void build_box_specimen(World& world, const BoxSpecimenSettings& s);

// Closed-form apparent Young's modulus from platen force and separation of that lattice:
// each column is (nz - 1) bonded contacts (kn + kn_bar A) and two ball-platen contacts (kn_w) in
// series, so E = (nz / 2R) / ((nz - 1) / (kn + kn_bar A) + 2 / kn_w).
double box_specimen_modulus(const BoxSpecimenSettings& s);

// Closed-form modulus from the gauge strain of the middle third: the bonded contacts alone, one
// per 2R of height and (2R)^2 of section, E_g = (kn + kn_bar A) / 2R.
double box_specimen_gauge_modulus(const BoxSpecimenSettings& s);

}  // namespace gf
