// uniaxial_test.hpp: unconfined uniaxial compression between the platens "top" and "bottom".
// Platens approach each other at a set speed; the monitor samples axial stress (mean platen
// force / initial cross-section), axial strain (platen separation), lateral strain (mid-height
// band of outer balls) and bond breaks by mode. Stops at a strain limit, at a post-peak stress
// fraction, or at a step limit.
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
};

struct HistoryRow {
  uint64_t step = 0;
  double time = 0.0, axial_strain = 0.0, axial_stress = 0.0, lateral_strain = 0.0;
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

}  // namespace gf
