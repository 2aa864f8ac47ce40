// genesis.cpp: the genesis stages of genesis.hpp, in order.
#include "scenes/genesis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "ecs/columns.hpp"
#include "kernels/spatial_sort.hpp"
#include "kernels/systems.hpp"
#include "scenes/bonding.hpp"
#include "scenes/contact_relief.hpp"
#include "scenes/packing_stress.hpp"

namespace gf {
namespace {

using std::numbers::pi;
constexpr int kGrowthIncrements = 20;  // half to full radius in 20 geometric increments
constexpr uint64_t kStepsPerIncrement = 100;
constexpr uint64_t kCheckEvery = 50;  // steps between equilibrium checks
constexpr int kFloaterRounds = 5;
constexpr double kFloaterGrowth = 1.02;  // per round
constexpr uint64_t kRelaxSteps = 200;
constexpr int kStressIterations = 12;     // radius changes to install sigma0, at most
constexpr double kStressTolerance = 0.1;  // |p / sigma0 - 1| accepted
constexpr double kMaxScaleShrink = 0.05;  // largest change of ln(radius scale) per step,
constexpr double kMaxScaleGrowth = 0.01;  // down and up

// Uniform double in [0, 1) from 53 random bits (bitwise the same with any standard library).
double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// Random non-overlapping placement in the vessel, with a cell grid for the overlap test.
struct Placer {
  Vec3 lo, hi;
  double cell;
  int nx, ny, nz;
  std::vector<std::vector<uint32_t>> cells;

  Placer(const Vec3& l, const Vec3& h, double c) : lo(l), hi(h), cell(c) {
    nx = std::max(1, static_cast<int>((hi.x - lo.x) / c) + 1);
    ny = std::max(1, static_cast<int>((hi.y - lo.y) / c) + 1);
    nz = std::max(1, static_cast<int>((hi.z - lo.z) / c) + 1);
    cells.resize(static_cast<size_t>(nx) * ny * nz);
  }
  int index(double v, double l, int n) const {
    return std::clamp(static_cast<int>((v - l) / cell), 0, n - 1);
  }
  bool free(const World& w, const Vec3& x, double r) const {
    const int ci = index(x.x, lo.x, nx), cj = index(x.y, lo.y, ny), ck = index(x.z, lo.z, nz);
    for (int k = std::max(0, ck - 1); k <= std::min(nz - 1, ck + 1); ++k)
      for (int j = std::max(0, cj - 1); j <= std::min(ny - 1, cj + 1); ++j)
        for (int i = std::max(0, ci - 1); i <= std::min(nx - 1, ci + 1); ++i)
          for (uint32_t p : cells[(static_cast<size_t>(k) * ny + j) * nx + i]) {
            const double s = r + w.particles.radius[p];
            if (norm2(w.particles.position[p] - x) < s * s) return false;
          }
    return true;
  }
  void insert(const Vec3& x, uint32_t p) {
    cells[(static_cast<size_t>(index(x.z, lo.z, nz)) * ny + index(x.y, lo.y, ny)) * nx + index(x.x, lo.x, nx)]
        .push_back(p);
  }
};

double mean_ball_volume(const PackingSpec& s) {
  const double a = s.radius_min, b = s.radius_min * s.radius_ratio;
  if (s.porosity_definition == "mean_radius") return 4.0 / 3.0 * pi * std::pow(0.5 * (a + b), 3);
  if (b - a <= 0.0) return 4.0 / 3.0 * pi * a * a * a;
  return 4.0 / 3.0 * pi * (b * b * b * b - a * a * a * a) / (4.0 * (b - a));  // <R^3>, uniform R
}

void set_radii(World& w, const std::vector<double>& radius, double scale) {
  for (size_t p = 0; p < w.particles.size(); ++p) w.particles.radius[p] = scale * radius[p];
  w.update_mass_from_density();
  w.contacts = ContactTable{};           // fresh contacts take kn from the new radii (frictionless:
  w.wall_contacts = WallContactTable{};  // no shear history to lose)
  w.neighbours.valid = false;
  w.neighbours.skin = 0.0;  // chosen again from the new radii
}

void run_steps(World& w, uint64_t n) {
  for (uint64_t k = 0; k < n; ++k) step(w);
}

// A stage of fixed length: its steps run and recorded.
void run_stage(World& w, GenesisStage stage, uint64_t n, GenesisReport& rep) {
  run_steps(w, n);
  rep.phases.push_back({.stage = stage, .steps = n});
}

// Settles until the unbalanced-force ratio is below the threshold, or it has set no new low for
// stall_steps (0: never; a frictionless packing near jamming creeps, and its ratio has a floor
// that can lie above the threshold), or the step cap is reached. Records the stage (its steps,
// which rule ended it, the ratio and the vessel's mean stress at its end), adds its steps to
// settle_steps and sets settle_end; returns the ratio at its end.
double settle(World& w, double threshold, const PackingSpec& s, double volume, GenesisStage stage,
              GenesisReport& rep, const GenesisProgressFn& progress) {
  uint64_t done = 0, lowest_at = 0;
  double lowest = std::numeric_limits<double>::infinity();
  double ratio = 1.0;
  SettleEnd end = SettleEnd::StepCap;
  while (done < s.max_settle_steps) {
    run_steps(w, kCheckEvery);
    done += kCheckEvery;
    ratio = mean_unbalanced_ratio(w);
    if (progress) progress("settle", std::min(1.0, std::log(ratio) / std::log(threshold)));
    if (ratio < threshold) {
      end = SettleEnd::Threshold;
      break;
    }
    if (ratio < lowest) {
      lowest = ratio;
      lowest_at = done;
    }
    if (s.settle_stall_steps > 0 && done - lowest_at >= s.settle_stall_steps) {
      end = SettleEnd::Stalled;
      break;
    }
  }
  rep.settle_steps += done;
  rep.settle_end = end;
  rep.phases.push_back({.stage = stage,
                        .end = end,
                        .steps = done,
                        .unbalanced_ratio = ratio,
                        .mean_stress = mean_contact_stress(w, volume)});
  return ratio;
}

// Touching contacts per ball: ball-ball with a compressive force, ball-wall with an overlap
// g_r - g >= 0 (a platen seated on a cut face touches before it carries force).
std::vector<uint32_t> contact_counts(const World& w) {
  std::vector<uint32_t> n(w.particles.size(), 0);
  const auto& C = w.contacts;
  for (size_t c = 0; c < C.size(); ++c)
    if (C.normal_force[c] > 0.0) {
      ++n[C.i[c]];
      ++n[C.j[c]];
    }
  const auto& P = w.particles;
  const auto& W = w.wall_contacts;
  for (size_t c = 0; c < W.size(); ++c) {
    const uint32_t a = W.ball[c], k = W.wall[c];
    const double gap = dot(P.position[a] - w.walls.point[k], w.walls.normal[k]) - P.radius[a];
    if (W.normal_force[c] > 0.0 || W.ref_gap[c] - gap >= 0.0) ++n[a];
  }
  return n;
}

void remove_flagged(World& w, const std::vector<uint8_t>& flag) {
  w.remove(flag);
  w.contacts = ContactTable{};
  w.wall_contacts = WallContactTable{};
  w.neighbours.valid = false;
}

// P&C 2004 step 2: all radii scaled uniformly until the vessel's mean stress p is within
// kStressTolerance of sigma0, settling after each change. The first step is Newton's with dp/ds
// from the touching contacts at fixed centres (packing_stress.hpp); p(s) is convex there
// (contacts open as s falls), so it does not overshoot. The packing rearranges as it settles,
// so later steps are secant steps on the settled p(ln s). Steering settles stop at ten times the
// equilibrium ratio; a step that lands in tolerance is settled fully and checked again.
// Returns the radius scale applied; sets the report's installed stress and unbalanced ratio.
double install_isotropic_stress(World& w, std::vector<double>& radius, double volume, const PackingSpec& s,
                                GenesisReport& rep) {
  const double sigma0 = s.isotropic_stress;
  double scale = 1.0, ratio = 1.0;
  double p = mean_contact_stress(w, volume);
  double slope = mean_stress_per_radius_scale(w, volume);  // dp / d ln s
  for (int it = 0; it < kStressIterations; ++it) {
    if (std::fabs(p / sigma0 - 1.0) <= kStressTolerance) {
      ratio = settle(w, s.equilibrium_ratio, s, volume, GenesisStage::StressSettle, rep, {});
      p = rep.phases.back().mean_stress;
      if (std::fabs(p / sigma0 - 1.0) <= kStressTolerance) break;
    }
    const double step = slope > 0.0 ? (sigma0 - p) / slope : std::copysign(kMaxScaleGrowth, sigma0 - p);
    const double previous_scale = scale, previous_p = p;
    scale *= std::exp(std::clamp(step, -kMaxScaleShrink, kMaxScaleGrowth));
    set_radii(w, radius, scale);
    ratio = settle(w, 10.0 * s.equilibrium_ratio, s, volume, GenesisStage::StressStep, rep, {});
    p = rep.phases.back().mean_stress;
    slope = (p - previous_p) / std::log(scale / previous_scale);
  }
  for (double& r : radius) r *= scale;
  rep.installed_stress = p;
  rep.unbalanced_ratio = ratio;
  return scale;
}

void place_balls(World& w, const GrainShape& shape, const PackingSpec& s, size_t n, std::mt19937_64& rng,
                 std::vector<double>& radius) {
  const double rmin = s.radius_min, rmax = s.radius_min * s.radius_ratio;
  Placer grid(shape.lo, shape.hi, rmax);  // half radii: 2 * (rmax / 2) = cell
  const Vec3 lo = shape.lo, hi = shape.hi;
  radius.resize(n);
  for (size_t k = 0; k < n; ++k) {
    const double r = rmin + (rmax - rmin) * uniform01(rng);
    const double rh = 0.5 * r;
    bool placed = false;
    for (int attempt = 0; attempt < 10000 && !placed; ++attempt) {
      const Vec3 x{lo.x + (hi.x - lo.x) * uniform01(rng), lo.y + (hi.y - lo.y) * uniform01(rng),
                   lo.z + rh + (hi.z - lo.z - 2.0 * rh) * uniform01(rng)};
      bool inside = true;
      for (const Plane& p : shape.side_walls) inside = inside && dot(x - p.point, p.normal) >= rh;
      if (!inside || !grid.free(w, x, rh)) continue;
      grid.insert(x, w.add_particle(x, rh));
      placed = true;
    }
    if (!placed)
      throw std::runtime_error("genesis: no free place for ball " + std::to_string(k) + " of " +
                               std::to_string(n) + " at half radius (porosity too low?)");
    radius[k] = r;
  }
}

// The materials the packing steps with: the frictionless packing contact (packing_contact),
// vessel walls and platens frictionless with its stiffness, the specimen's density.
Materials packing_materials(const PackingSpec& s, const Materials& materials) {
  Materials m = materials;
  m.contact = packing_contact(s, materials);
  m.wall = {m.contact.modulus, m.contact.stiffness_ratio, 0.0};
  return m;
}

double vessel_volume(const GrainShape& shape) { return shape.vessel_area * shape.height(); }

// Mean ball radius after the radius scale that installed sigma0 (1 without).
double mean_radius(const PackingSpec& s, const GenesisReport& rep) {
  return 0.5 * s.radius_min * (1.0 + s.radius_ratio) * rep.radius_scale;
}

// Placement: the balls at half radius in the vessel, rows in Morton order (spatial_sort.hpp:
// placed at random, balls move little after), then the platens and the vessel's lateral walls.
// Returns each row's full radius.
std::vector<double> place_in_vessel(World& w, const GrainShape& shape, const PackingSpec& s,
                                    GenesisReport& rep) {
  std::mt19937_64 rng(s.seed);
  std::vector<double> radius;
  place_balls(w, shape, s, genesis_ball_count(s, vessel_volume(shape)), rng, radius);
  const std::vector<uint32_t> order = morton_order(w.particles.position, 2.0 * s.radius_min * s.radius_ratio);
  w.permute(order);
  std::vector<double> target(radius.size());
  for (size_t k = 0; k < order.size(); ++k) target[k] = radius[order[k]];
  rep.balls_placed = w.particles.size();
  w.add_wall("bottom", WallKind::Platen, {0, 0, shape.lo.z}, {0, 0, 1}, 0.0);
  w.add_wall("top", WallKind::Platen, {0, 0, shape.hi.z}, {0, 0, -1}, 0.0);
  for (size_t k = 0; k < shape.side_walls.size(); ++k)
    w.add_wall(("side" + std::to_string(k)).c_str(), WallKind::Confining, shape.side_walls[k].point,
               shape.side_walls[k].normal, 0.0);
  return target;
}

// Expansion and settling: radii grown from half to full size, then cycled to equilibrium. With
// sigma0 to install, the packing at the target porosity is only a start: settled loosely.
void expand_and_settle(World& w, const std::vector<double>& radius, const PackingSpec& s, double volume,
                       GenesisReport& rep, const GenesisProgressFn& progress) {
  for (int k = 1; k <= kGrowthIncrements; ++k) {  // radius expansion, 0.5 -> 1
    set_radii(w, radius, 0.5 * std::pow(2.0, static_cast<double>(k) / kGrowthIncrements));
    run_steps(w, kStepsPerIncrement);
    if (progress) progress("expand", static_cast<double>(k) / kGrowthIncrements);
  }
  rep.phases.push_back({.stage = GenesisStage::Expansion, .steps = kGrowthIncrements * kStepsPerIncrement});
  const bool loosely = s.isotropic_stress > 0.0;
  rep.unbalanced_ratio =
      settle(w, (loosely ? 10.0 : 1.0) * s.equilibrium_ratio, s, volume, GenesisStage::Settle, rep, progress);
  rep.locked_in_stress = rep.installed_stress = rep.phases.back().mean_stress;
}

// A specimen cut from a taller packing: the platens move onto the cut faces (z = lo, hi of the
// solid) and every ball that reaches through a face touches its platen stress-free (g_r = g, the
// relief PFC 5 applies to ball-ball contacts), as a specimen ground flat is seated.
void seat_platens(World& w, const GrainShape& shape) {
  for (size_t k = 0; k < w.walls.size(); ++k)
    if (w.walls.kind[k] == WallKind::Platen)
      w.walls.point[k].z = w.walls.normal[k].z > 0.0 ? shape.lo.z : shape.hi.z;
  w.wall_contacts = WallContactTable{};
  w.neighbours.valid = false;
  update_neighbours(w);
  zero_wall_contact_forces(w);
}

// Carving: the balls whose centre lies outside the solid (holes, curved faces, and the packing
// beyond the end faces of a cut specimen, whose platens are then seated) go, and the rest relaxes.
void carve(World& w, const GrainShape& shape, bool cut_ends, GenesisReport& rep) {
  std::vector<uint8_t> outside(w.particles.size(), 0);
  for (size_t p = 0; p < w.particles.size(); ++p)
    outside[p] = shape.signed_distance(w.particles.position[p]) > 0.0;
  rep.balls_carved = static_cast<size_t>(std::count(outside.begin(), outside.end(), 1));
  if (rep.balls_carved == 0 && !cut_ends) return;
  remove_flagged(w, outside);
  if (cut_ends) seat_platens(w, shape);
  run_stage(w, GenesisStage::CarveRelax, kRelaxSteps, rep);
}

// Floaters (P&C step 3): balls with fewer than min_contacts touching contacts grow a little,
// round after round; those still floating after kFloaterRounds are removed.
void remove_floaters(World& w, const PackingSpec& s, GenesisReport& rep) {
  for (int round = 0; round < kFloaterRounds; ++round) {
    const auto n = contact_counts(w);
    size_t floaters = 0;
    for (size_t p = 0; p < n.size(); ++p) {
      if (n[p] >= s.min_contacts) continue;
      ++floaters;
      w.particles.radius[p] *= kFloaterGrowth;
    }
    if (round == 0) rep.floaters_found = floaters;
    if (floaters == 0) break;
    w.update_mass_from_density();
    w.neighbours.valid = false;
    run_stage(w, GenesisStage::FloaterRelax, kRelaxSteps, rep);
  }
  const auto n = contact_counts(w);
  std::vector<uint8_t> floater(n.size(), 0);
  rep.floaters_removed = 0;
  for (size_t p = 0; p < n.size(); ++p) {
    floater[p] = n[p] < s.min_contacts;
    rep.floaters_removed += floater[p];
  }
  if (rep.floaters_removed > 0) remove_flagged(w, floater);
}

// The bonded specimen takes over the packing's balls and platens (the vessel's lateral walls
// go) with the specimen's materials, which new contacts take from here on. It continues the
// packing's clock (genesis counts all its steps, and a bond that breaks while relaxing records
// its step) and keeps its Verlet skin (chosen from the radii at the last radius change).
void take_over_packing(World& specimen, World& packing, const Materials& materials) {
  specimen = World{};
  specimen.materials = materials;
  specimen.particles = std::move(packing.particles);
  specimen.next_id = packing.next_id;
  std::vector<uint32_t> platens;
  for (uint32_t k = 0; k < packing.walls.size(); ++k)
    if (packing.walls.kind[k] == WallKind::Platen) platens.push_back(k);
  specimen.walls = std::move(packing.walls);
  gather_rows(specimen.walls, platens);
  for (double& f : specimen.walls.friction) f = materials.wall.friction;  // the platens' own
  specimen.clock = packing.clock;
  specimen.neighbours.skin = packing.neighbours.skin;
}

// Bonding and relief (P&C step 4, PFC 5 relief, bpm-physics.md 4.2): bonds between near
// neighbours, every contact force zeroed, balls at rest, a short relaxation. Returns the
// touching ball-ball contacts at bonding.
size_t bond_and_relieve(World& w, const GrainShape& shape, const PackingSpec& s, const BondMaterial& bond,
                        GenesisReport& rep) {
  rep.bonds = install_bonds(w, bond, s.bond_gap * mean_radius(s, rep));
  update_neighbours(w);
  const auto& P = w.particles;
  const auto& C = w.contacts;
  size_t touching = 0;
  for (size_t c = 0; c < C.size(); ++c)
    touching += norm(P.position[C.j[c]] - P.position[C.i[c]]) <= P.radius[C.i[c]] + P.radius[C.j[c]];
  zero_contact_forces(w);
  zero_wall_contact_forces(w);
  for (auto& v : w.particles.velocity) v = Vec3{};
  for (auto& v : w.particles.spin) v = Vec3{};
  run_stage(w, GenesisStage::BondRelax, kRelaxSteps, rep);
  const auto& W = w.walls;
  rep.residual_stress = 0.5 * (std::fabs(W.force[0].z) + std::fabs(W.force[1].z)) / shape.cross_section;
  return touching;
}

// The specimen's figures; the clock starts again at step 0 for the test.
void report(World& w, const GrainShape& shape, const PackingSpec& s, size_t touching, GenesisReport& rep) {
  rep.balls = w.particles.size();
  double vb = 0.0;
  for (double r : w.particles.radius) vb += 4.0 / 3.0 * pi * r * r * r;
  const double rmean = mean_radius(s, rep);
  rep.porosity_ball_volume = 1.0 - vb / shape.volume;
  rep.porosity_mean_radius = 1.0 - rep.balls * 4.0 / 3.0 * pi * rmean * rmean * rmean / shape.volume;
  rep.coordination = 2.0 * static_cast<double>(touching) / static_cast<double>(rep.balls);
  rep.bonds_per_ball = 2.0 * static_cast<double>(rep.bonds) / static_cast<double>(rep.balls);
  rep.steps = w.clock.step;
  w.clock = Clock{};
  w.clock.dt = estimate_timestep(w);
}

}  // namespace

double mean_unbalanced_ratio(const World& w) {
  const auto& P = w.particles;
  double unbalanced = 0.0;
  for (size_t p = 0; p < P.size(); ++p) unbalanced += norm(P.force[p]);
  double contact = 0.0;
  size_t touching = 0;
  for (double f : w.contacts.normal_force)
    if (f > 0.0) {
      contact += f;
      ++touching;
    }
  for (double f : w.wall_contacts.normal_force)
    if (f > 0.0) {
      contact += f;
      ++touching;
    }
  if (touching == 0 || P.size() == 0) return 0.0;
  return (unbalanced / static_cast<double>(P.size())) / (contact / static_cast<double>(touching));
}

size_t genesis_ball_count(const PackingSpec& s, double volume) {
  return static_cast<size_t>(std::llround((1.0 - s.porosity) * volume / mean_ball_volume(s)));
}

ContactMaterial packing_contact(const PackingSpec& s, const Materials& m) {
  ContactMaterial c = m.contact;
  if (s.modulus > 0.0) c.modulus = s.modulus;
  if (s.stiffness_ratio > 0.0) c.stiffness_ratio = s.stiffness_ratio;
  c.friction = 0.0;  // packing is frictionless (P&C step 1)
  return c;
}

GenesisReport run_genesis(World& world, const GrainShape& shape, const PackingSpec& s,
                          const Materials& materials, const GenesisProgressFn& progress) {
  GenesisReport rep;
  World packing;
  packing.materials = packing_materials(s, materials);
  GrainShape vessel = shape;  // taller by the end margin at each end when the specimen is cut
  vessel.lo.z -= s.end_margin;
  vessel.hi.z += s.end_margin;
  std::vector<double> radius = place_in_vessel(packing, vessel, s, rep);
  expand_and_settle(packing, radius, s, vessel_volume(vessel), rep, progress);
  if (s.isotropic_stress > 0.0) {
    if (progress) progress("isotropic stress", 0.0);
    rep.radius_scale = install_isotropic_stress(packing, radius, vessel_volume(vessel), s, rep);
  }
  rep.settled = rep.unbalanced_ratio < s.equilibrium_ratio;
  carve(packing, shape, s.end_margin > 0.0, rep);
  remove_floaters(packing, s, rep);
  take_over_packing(world, packing, materials);
  const size_t touching = bond_and_relieve(world, shape, s, materials.bond, rep);
  report(world, shape, s, touching, rep);
  return rep;
}

}  // namespace gf
