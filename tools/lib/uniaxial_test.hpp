// uniaxial_test.hpp: unconfined uniaxial compression between the platens "top" and "bottom".
// Platens approach each other at a set speed; the monitor samples axial stress (mean platen
// force / initial cross-section), axial strain (platen separation), lateral strain and bond
// breaks by mode. Stops at a strain limit, at a post-peak stress fraction, or at a step limit.
// Lateral strain (bpm-physics.md 4.3 (a), pitfall 13): the mean of (r - r0)/r0 over every ball of
// the middle third of the height whose initial distance r0 from the axis is in the outer quarter
// (r0 >= 0.75 of the largest): a full ring, so flats and corners of a hexagon are both counted.
// Gauge axial strain (a strain gauge or LVDT on the specimen's middle, clear of the platen
// contacts and the looser ball layers at the ends): over the balls of the middle third of the
// height, minus the least-squares slope of the axial displacement u against the initial height
// z0, eps_g = -sum (z0 - mean z0)(u - mean u) / sum (z0 - mean z0)^2 (compression positive;
// exact for an affine field).
// Density scaling multiplies every inertial mass and moment by a factor f (>= 1), so dt grows by
// sqrt(f); quasi-statically this is the same as loading sqrt(f) times faster at the real mass.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "ecs/world.hpp"

namespace gf {

struct UniaxialSettings {
  double platen_speed = 5.7e-3;      // m/s, each platen
  double area = 0.0;                 // initial cross-section, m^2 (0: from the ball extents)
  double max_strain = 0.05;          // stop when the axial strain exceeds this
  double post_peak_fraction = 0.8;   // stop when stress < fraction * peak after the peak (0: off)
  uint64_t max_steps = 50'000'000;   // hard limit
  uint64_t sample_every = 100;       // steps between history rows
  double density_scaling = 1.0;      // inertial mass factor f (1: off)
};

struct HistoryRow {
  uint64_t step = 0;
  double time = 0.0, axial_strain = 0.0, axial_stress = 0.0, lateral_strain = 0.0;
  double gauge_strain = 0.0;  // axial strain of the middle third from the balls (see above)
  double top_force = 0.0, bottom_force = 0.0;
  uint64_t tensile_breaks = 0, shear_breaks = 0;  // cumulative
};

struct UniaxialResult {
  std::vector<HistoryRow> history;
  double peak_stress = 0.0, strain_at_peak = 0.0;
  double initial_height = 0.0, area = 0.0;
  std::string stop_reason;
};

// Progress callback: fraction done in [0,1] and the latest row.
using ProgressFn = std::function<void(double, const HistoryRow&)>;

UniaxialResult run_uniaxial(World& world, const UniaxialSettings& s, const ProgressFn& progress = {});

// Axial stress inside the specimen, independent of the platens: the mean over the slab
// z1 <= z <= z2 of sigma_zz = (1/V) sum_c F_z L_z (compression positive), each ball-ball contact
// and bond counted with the part of its branch vector L = x2 - x1 that lies in the slab, V =
// area (z2 - z1). In static equilibrium it equals the force carried across any section / area.
double slab_axial_stress(const World& world, double z1, double z2, double area);

}  // namespace gf
