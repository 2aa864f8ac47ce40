// compression_protocol.hpp: the laboratory's test, unconfined uniaxial compression between the
// platens "top" and "bottom". The scene's [loading] section (LoadingSpec, scenes/scene.hpp: platen
// speed, stop criteria, density scaling, timestep safety factor) is the protocol; the specimen's
// cross-section, the history sampling and a step cap come beside it (CompressionRun). Platens
// approach each other at the platen speed; the monitor samples axial stress (mean platen force /
// initial cross-section), axial strain (platen separation), lateral strain and bond breaks by
// mode into a history row every `sample_every` steps.
// Stop rules: the strain limit and the step cap are tested after every step (not only at
// history rows, so they hold whatever the sampling), and the step that stops the test gets a
// history row of its own. The post-peak stress fraction is a rule on the sampled curve: the
// peak is the largest stress of a history row, the rule arms once a row lies 5 % below it and
// fires at the first row below the fraction (the start-up transient of the first steps, faster
// than a row, is not taken for the peak).
// A platen stress or strain that is not finite (tested at every step), or (at each history row)
// a contact overlapping by more than half the smaller radius, stops the test with SimulationError
// (kernels/stability_monitor.hpp); a platen speed that would move a platen farther in one step
// than the monitor lets a ball travel, or so slow (for its timestep) that the default step cap
// closes less than 1/1000 of max_strain, is refused before the first step (std::invalid_argument).
// (LoadingSpec::local_damping is the world's integration setting: build_specimen applies it.)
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
// The test can be stepped from outside (start_compression, advance_compression): its whole state
// between steps is CompressionState, which a checkpoint saves beside the world.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "ecs/world.hpp"
#include "scenes/scene.hpp"

namespace gf {

struct Specimen;  // scenes/specimen_builder.hpp

// What a run needs besides the scene's loading section: values of the specimen and the monitor.
struct CompressionRun {
  double area = 0.0;  // initial cross-section, m^2 (0: from the ball extents)
  uint64_t sample_every = OutputSpec{}.history_every;  // steps between history rows
  uint64_t max_steps = 50'000'000;                     // hard limit on the compression steps
};

struct HistoryRow {
  uint64_t step = 0;
  double time = 0.0, axial_strain = 0.0, axial_stress = 0.0, lateral_strain = 0.0;
  double gauge_strain = 0.0;  // axial strain of the middle third from the balls (see above)
  double top_force = 0.0, bottom_force = 0.0;
  uint64_t tensile_breaks = 0, shear_breaks = 0;  // cumulative
};

struct CompressionResult {
  std::vector<HistoryRow> history;
  double peak_stress = 0.0, strain_at_peak = 0.0;  // the largest platen stress of a history row
  double initial_height = 0.0, area = 0.0;
  std::string stop_reason;  // "strain limit", "post-peak stress fraction", "step limit"
};

// The lateral strain band and the axial gauge (see the header): their balls and initial values.
struct LateralBand {
  std::vector<uint32_t> balls;
  std::vector<double> r0;
  double cx = 0.0, cy = 0.0;
};
struct AxialGauge {
  std::vector<uint32_t> balls;
  std::vector<double> z0;
  double z0_mean = 0.0, z0_spread = 0.0;  // mean z0 and sum (z0 - mean)^2
};

// Everything the test carries from one step to the next besides the world.
struct CompressionState {
  CompressionResult result;      // history so far, peak so far; stop_reason "" while running
  uint32_t top = 0, bottom = 0;  // platen rows
  uint64_t start_step = 0;       // the world's step counter when the test began
  LateralBand band;
  AxialGauge gauge;
  uint64_t tensile = 0, shear = 0;  // breaks so far, by mode
  uint64_t cracks_seen = 0;         // crack records already counted
  bool past_peak = false;           // the post-peak rule is armed
  bool stopped() const { return !result.stop_reason.empty(); }
};

// Progress callback, called at every history row: fraction done in [0,1] and the row.
using CompressionProgressFn = std::function<void(double, const HistoryRow&)>;

// LoadingSpec::max_strain: stop when the axial strain reaches it; post_peak_fraction: stop when
// the stress falls below fraction x peak after the peak (0: off); density_scaling: f (1: off).
// Runs start_compression, then advance_compression until the test stops.
CompressionResult run_compression(World& world, const LoadingSpec& loading, const CompressionRun& run = {},
                                  const CompressionProgressFn& progress = {});

// Sets the test up on the world (density scaling, timestep safety factor, platen velocities,
// band and gauge); throws std::invalid_argument for a platen speed beyond the travel limit.
CompressionState start_compression(World& world, const LoadingSpec& loading, const CompressionRun& run = {});
// One step of the test and its monitor; false once it has stopped (state.result.stop_reason).
bool advance_compression(World& world, const LoadingSpec& loading, const CompressionRun& run,
                         CompressionState& state, const CompressionProgressFn& progress = {});

// The CompressionRun a scene's protocol uses on its built specimen.
CompressionRun scene_compression_run(const SceneDescription& scene, const Specimen& specimen);

// The scene's protocol on its built specimen (run_case and the calibration model): the scene's
// loading, the specimen's solid cross-section, the scene's output.history_every.
CompressionResult run_scene_compression(World& world, const SceneDescription& scene, const Specimen& specimen,
                                        const CompressionProgressFn& progress = {});

// Axial stress inside the specimen, independent of the platens: the mean over the slab
// z1 <= z <= z2 of sigma_zz = (1/V) sum_c F_z L_z (compression positive), each ball-ball contact
// and bond counted with the part of its branch vector L = x2 - x1 that lies in the slab, V =
// area (z2 - z1). In static equilibrium it equals the force carried across any section / area.
double slab_axial_stress(const World& world, double z1, double z2, double area);

}  // namespace gf
