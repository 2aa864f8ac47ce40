// compression_protocol.cpp: the compression protocol and its monitor.
#include "tools/lab/compression_protocol.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "kernels/stability_monitor.hpp"
#include "kernels/systems.hpp"
#include "scenes/specimen_builder.hpp"

namespace gf {
namespace {

uint32_t wall_named(const World& w, const char* name) {
  for (uint32_t k = 0; k < w.walls.size(); ++k)
    if (w.walls.name[k] == name) return k;
  throw std::runtime_error(std::string("the compression test needs a platen named '") + name + "'");
}

// Whether height z lies in the middle third of [zlo, zhi].
bool in_middle_third(double z, double zlo, double zhi) {
  const double h = zhi - zlo;
  return z >= zlo + h / 3.0 && z <= zhi - h / 3.0;
}

void init_band(LateralBand& b, const World& w, double zlo, double zhi) {
  const auto& P = w.particles;
  for (size_t p = 0; p < P.size(); ++p) {
    b.cx += P.position[p].x;
    b.cy += P.position[p].y;
  }
  b.cx /= std::max<size_t>(1, P.size());
  b.cy /= std::max<size_t>(1, P.size());
  double rmax = 0.0;
  for (size_t p = 0; p < P.size(); ++p)
    rmax = std::max(rmax, std::hypot(P.position[p].x - b.cx, P.position[p].y - b.cy));
  for (size_t p = 0; p < P.size(); ++p) {
    const double z = P.position[p].z;
    const double r = std::hypot(P.position[p].x - b.cx, P.position[p].y - b.cy);
    if (!in_middle_third(z, zlo, zhi) || r < 0.75 * rmax) continue;
    b.balls.push_back(static_cast<uint32_t>(p));
    b.r0.push_back(r);
  }
}

double band_strain(const LateralBand& b, const World& w) {
  if (b.balls.empty()) return 0.0;
  double s = 0.0;
  for (size_t k = 0; k < b.balls.size(); ++k) {
    const Vec3 x = w.particles.position[b.balls[k]];
    s += (std::hypot(x.x - b.cx, x.y - b.cy) - b.r0[k]) / b.r0[k];
  }
  return s / static_cast<double>(b.balls.size());
}

void init_gauge(AxialGauge& g, const World& w, double zlo, double zhi) {
  for (size_t p = 0; p < w.particles.size(); ++p) {
    const double z = w.particles.position[p].z;
    if (!in_middle_third(z, zlo, zhi)) continue;
    g.balls.push_back(static_cast<uint32_t>(p));
    g.z0.push_back(z);
    g.z0_mean += z;
  }
  g.z0_mean /= std::max<size_t>(1, g.z0.size());
  for (double z : g.z0) g.z0_spread += (z - g.z0_mean) * (z - g.z0_mean);
}

double gauge_strain(const AxialGauge& g, const World& w) {
  if (g.z0_spread <= 0.0) return 0.0;
  double u_mean = 0.0;
  for (size_t k = 0; k < g.balls.size(); ++k) u_mean += w.particles.position[g.balls[k]].z - g.z0[k];
  u_mean /= static_cast<double>(g.balls.size());
  double s = 0.0;
  for (size_t k = 0; k < g.balls.size(); ++k)
    s += (g.z0[k] - g.z0_mean) * (w.particles.position[g.balls[k]].z - g.z0[k] - u_mean);
  return -s / g.z0_spread;
}

Vec3 axis_of(const World& w, const CompressionState& s) { return w.walls.normal[s.bottom]; }

double platen_gap(const World& w, const CompressionState& s) {
  return dot(w.walls.point[s.top] - w.walls.point[s.bottom], axis_of(w, s));
}

// The platen forces (compression positive) and the axial stress they make.
struct PlatenLoad {
  double top = 0.0, bottom = 0.0, stress = 0.0;
};
PlatenLoad platen_load(const World& w, const CompressionState& s) {
  const auto& W = w.walls;
  PlatenLoad l;
  l.top = -dot(W.force[s.top], W.normal[s.top]);
  l.bottom = -dot(W.force[s.bottom], W.normal[s.bottom]);
  l.stress = 0.5 * (l.top + l.bottom) / s.result.area;
  return l;
}

HistoryRow history_row(const World& w, const CompressionState& s, double strain, const PlatenLoad& load) {
  HistoryRow row;
  row.step = w.clock.step;
  row.time = w.clock.time;
  row.axial_strain = strain;
  row.top_force = load.top;
  row.bottom_force = load.bottom;
  row.axial_stress = load.stress;
  row.lateral_strain = band_strain(s.band, w);
  row.gauge_strain = gauge_strain(s.gauge, w);
  row.tensile_breaks = s.tensile;
  row.shear_breaks = s.shear;
  return row;
}

// Refuses a platen speed that moves a platen farther per step than the stability monitor lets
// anything travel (a tenth of the smallest radius).
void check_platen_speed(const World& w, const LoadingSpec& loading) {
  const double travel = loading.platen_speed * w.clock.dt, limit = travel_limit(w);
  if (limit <= 0.0 || travel <= limit) return;
  char text[400];
  std::snprintf(text, sizeof text,
                "loading.platen_speed_m_s: %g m/s moves each platen %g m per step (dt %g s), more than %g of "
                "the smallest ball radius (%g m): at most %g m/s",
                loading.platen_speed, travel, w.clock.dt, kMaxTravelPerRadius, limit / kMaxTravelPerRadius,
                limit / w.clock.dt);
  throw std::invalid_argument(text);
}

// Refuses a loading that cannot reach its strain limit within a run's step cap by far: the
// platens would close less than 1/1000 of max_strain in CompressionRun's 50 M steps (a speed of
// 1e-300 m/s, a modulus of 1e300 MPa and its tiny timestep: hours of steps that measure
// nothing). The paper's grain reaches max_strain in about 1/1000 of the cap.
void check_reachable_strain(const World& w, const LoadingSpec& loading, double initial_height) {
  const double steps = static_cast<double>(CompressionRun{}.max_steps);
  const double reachable = 2.0 * loading.platen_speed * w.clock.dt * steps / initial_height;
  if (reachable >= 1e-3 * loading.max_strain) return;
  char text[400];
  std::snprintf(
      text, sizeof text,
      "loading.platen_speed_m_s: %g m/s closes the platens by a strain of %g in the step cap of %.0f "
      "steps (dt %g s, height %g m), less than 1/1000 of loading.max_strain = %g: the run could "
      "not reach its stop rules (expected a faster platen, or a softer material)",
      loading.platen_speed, reachable, steps, w.clock.dt, initial_height, loading.max_strain);
  throw std::invalid_argument(text);
}

}  // namespace

CompressionState start_compression(World& world, const LoadingSpec& loading, const CompressionRun& run) {
  CompressionState s;
  s.top = wall_named(world, "top");
  s.bottom = wall_named(world, "bottom");
  auto& W = world.walls;
  const Vec3 axis = W.normal[s.bottom];  // bottom platen normal points up the specimen axis
  CompressionResult& out = s.result;
  out.initial_height = dot(W.point[s.top] - W.point[s.bottom], axis);
  out.area = run.area;
  if (out.area <= 0.0) {  // bounding box of the balls perpendicular to the axis
    double xl = 1e300, xh = -1e300, yl = 1e300, yh = -1e300;
    for (size_t p = 0; p < world.particles.size(); ++p) {
      const Vec3 x = world.particles.position[p];
      const double r = world.particles.radius[p];
      xl = std::min(xl, x.x - r);
      xh = std::max(xh, x.x + r);
      yl = std::min(yl, x.y - r);
      yh = std::max(yh, x.y + r);
    }
    out.area = (xh - xl) * (yh - yl);
  }
  const bool new_factor = loading.timestep_safety_factor != world.integration.safety_factor;
  world.integration.safety_factor = loading.timestep_safety_factor;
  if (loading.density_scaling != 1.0) {  // bpm-physics.md 5.3
    for (auto& m : world.particles.mass) m *= loading.density_scaling;
    for (auto& i : world.particles.inertia) i *= loading.density_scaling;
  }
  if (loading.density_scaling != 1.0 || new_factor) world.clock.dt = estimate_timestep(world);
  check_platen_speed(world, loading);
  check_reachable_strain(world, loading, out.initial_height);
  W.velocity[s.top] = -loading.platen_speed * W.normal[s.bottom];
  W.velocity[s.bottom] = loading.platen_speed * W.normal[s.bottom];
  init_band(s.band, world, dot(W.point[s.bottom], axis), dot(W.point[s.top], axis));
  init_gauge(s.gauge, world, dot(W.point[s.bottom], axis), dot(W.point[s.top], axis));
  s.cracks_seen = world.cracks.size();
  s.start_step = world.clock.step;
  return s;
}

bool advance_compression(World& world, const LoadingSpec& loading, const CompressionRun& run,
                         CompressionState& s, const CompressionProgressFn& progress) {
  if (s.stopped()) return false;
  CompressionResult& out = s.result;
  step(world);
  const double strain = (out.initial_height - platen_gap(world, s)) / out.initial_height;
  for (; s.cracks_seen < world.cracks.size(); ++s.cracks_seen) {
    auto& c = world.cracks[s.cracks_seen];
    c.axial_strain = strain;
    (c.mode == BondState::Tensile ? s.tensile : s.shear)++;
  }
  const PlatenLoad load = platen_load(world, s);
  if (!std::isfinite(load.stress) || !std::isfinite(strain)) {
    char text[300];
    std::snprintf(text, sizeof text,
                  "step %llu: the platen stress is %g Pa at axial strain %g (top force %g N, bottom %g N): "
                  "the simulation is unstable. ",
                  static_cast<unsigned long long>(world.clock.step), load.stress, strain, load.top,
                  load.bottom);
    throw SimulationError(text + stability_diagnosis(world));
  }
  const uint64_t done = world.clock.step - s.start_step;
  const bool strain_stop = strain >= loading.max_strain, step_stop = done >= run.max_steps;
  if (done % run.sample_every != 0 && !strain_stop && !step_stop) return true;
  check_overlaps(world);
  const HistoryRow row = history_row(world, s, strain, load);
  out.history.push_back(row);
  if (row.axial_stress > out.peak_stress) {
    out.peak_stress = row.axial_stress;
    out.strain_at_peak = row.axial_strain;
  }
  s.past_peak = s.past_peak || (out.peak_stress > 0.0 && row.axial_stress < 0.95 * out.peak_stress);
  const bool post_peak_stop = loading.post_peak_fraction > 0.0 && s.past_peak &&
                              row.axial_stress < loading.post_peak_fraction * out.peak_stress;
  if (strain_stop)
    out.stop_reason = "strain limit";
  else if (post_peak_stop)
    out.stop_reason = "post-peak stress fraction";
  else if (step_stop)
    out.stop_reason = "step limit";
  if (progress) {
    double frac = row.axial_strain / loading.max_strain;
    if (s.past_peak && loading.post_peak_fraction > 0.0)
      frac = std::max(frac, (out.peak_stress - row.axial_stress) /
                                ((1.0 - loading.post_peak_fraction) * out.peak_stress));
    progress(std::clamp(frac, 0.0, 1.0), row);
  }
  return !s.stopped();
}

CompressionResult run_compression(World& world, const LoadingSpec& loading, const CompressionRun& run,
                                  const CompressionProgressFn& progress) {
  CompressionState s = start_compression(world, loading, run);
  while (advance_compression(world, loading, run, s, progress)) {
  }
  return std::move(s.result);
}

CompressionRun scene_compression_run(const SceneDescription& scene, const Specimen& specimen) {
  return {.area = specimen.area, .sample_every = scene.output.history_every};
}

CompressionResult run_scene_compression(World& world, const SceneDescription& scene, const Specimen& specimen,
                                        const CompressionProgressFn& progress) {
  return run_compression(world, scene.loading, scene_compression_run(scene, specimen), progress);
}

double slab_axial_stress(const World& world, double z1, double z2, double area) {
  const auto& P = world.particles;
  const auto& S = world.store;
  auto inside = [&](uint32_t a, uint32_t b) {  // signed z-length of the branch inside the slab
    const double za = P.position[a].z, zb = P.position[b].z;
    const double lo = std::max(std::min(za, zb), z1), hi = std::min(std::max(za, zb), z2);
    return hi > lo ? (zb >= za ? hi - lo : lo - hi) : 0.0;
  };
  double sum = 0.0;
  const auto& C = world.contacts;
  for (size_t c = 0; c < C.size(); ++c) sum += S.force[S.pair_begin + c].z * inside(C.i[c], C.j[c]);
  const auto& B = world.bonds;
  const auto& lone = world.neighbours.lone_bonds;
  for (size_t k = 0; k < lone.size(); ++k)
    sum += S.force[S.lone_bond_begin + k].z * inside(B.i[lone[k]], B.j[lone[k]]);
  return sum / (area * (z2 - z1));
}

}  // namespace gf
