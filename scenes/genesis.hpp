// genesis.hpp: bonded-particle specimen genesis (bpm-physics.md 4.1/4.2, Potyondy & Cundall 2004
// with the PFC 5 stress relief): balls with radii uniform in [Rmin, Rmax] placed at random at
// half size inside the vessel (the shape's lateral walls and the two platens), radii grown to
// full size, cycled with zero friction to equilibrium (mean unbalanced-force ratio below a
// threshold), optionally all radii scaled down to a low isotropic stress (P&C sigma0), balls
// outside the solid carved away (holes, curved faces), floaters grown then removed, parallel
// bonds installed, all contact forces zeroed (locked-in stress relieved),
// lateral walls removed, platens kept. Same shape, packing and seed: bitwise the same specimen.
// The packing is built in a world of its own whose new contacts take the frictionless packing
// material (packing_contact); the bonded specimen takes over its balls and platens with the
// specimen's materials, so each world's materials are set once.
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include "ecs/world.hpp"
#include "scenes/grain_shape.hpp"
#include "scenes/scene.hpp"

namespace gf {

// Genesis's stages in order; the sigma0 ones run only with an isotropic stress to install.
enum class GenesisStage : uint8_t {
  Expansion,     // radii grown from half to full size, fixed steps
  Settle,        // settling at the target porosity (loosely when sigma0 follows)
  StressStep,    // settling after one radius change towards sigma0 (loosely)
  StressSettle,  // the full settling once p is within tolerance of sigma0
  CarveRelax,    // relaxation after carving, fixed steps
  FloaterRelax,  // relaxation after one round of floater growth, fixed steps
  BondRelax,     // relaxation after bonding and relief, fixed steps
};

// How a stage ended: after its fixed steps, or how its settling ended (genesis.cpp settle).
enum class SettleEnd : uint8_t { Fixed, Threshold, Stalled, StepCap };

// One stage as run: its steps, how it ended, and for settlings the unbalanced ratio and the
// vessel's mean stress at its end (0 for fixed stages).
struct GenesisPhase {
  GenesisStage stage = GenesisStage::Expansion;
  SettleEnd end = SettleEnd::Fixed;
  uint64_t steps = 0;
  double unbalanced_ratio = 0.0;
  double mean_stress = 0.0;  // Pa
};

struct GenesisReport {
  size_t balls_placed = 0;      // balls generated in the vessel
  size_t balls_carved = 0;      // removed because their centre lies outside the solid
  size_t floaters_found = 0;    // balls with fewer than min_contacts contacts after settling
  size_t floaters_removed = 0;  // still floating after the growth rounds, deleted
  size_t balls = 0;             // final count
  size_t bonds = 0;
  double porosity_ball_volume = 0.0;  // 1 - sum(4/3 pi R^3) / V_solid (overlaps ignored)
  double porosity_mean_radius = 0.0;  // 1 - N 4/3 pi Rmean^3 / V_solid (P&C count rule)
  double coordination = 0.0;          // mean touching contacts per ball at bonding (ball-ball)
  double bonds_per_ball = 0.0;        // 2 bonds / balls
  double locked_in_stress = 0.0;      // mean stress of the settled packing at the target porosity, Pa
  double installed_stress = 0.0;      // mean stress at bonding: isotropic_stress if set, else locked-in
  double radius_scale = 1.0;          // uniform radius factor that installed isotropic_stress
  double residual_stress = 0.0;       // mean platen stress after relief and relaxation, Pa
  double unbalanced_ratio = 0.0;      // at the end of settling
  uint64_t settle_steps = 0, steps = 0;
  bool settled = false;                     // the last settling reached equilibrium_ratio
  SettleEnd settle_end = SettleEnd::Fixed;  // how the last settling ended
  std::vector<GenesisPhase> phases;         // every stage in order; their steps add up to `steps`
};

// Stage name and fraction done of that stage.
using GenesisProgressFn = std::function<void(const char*, double)>;

// Replaces `world` by a new specimen with the given materials. Platens: "bottom" at z = lo.z
// (normal +z), "top" at z = hi.z (normal -z).
GenesisReport run_genesis(World& world, const GrainShape& shape, const PackingSpec& packing,
                          const Materials& materials, const GenesisProgressFn& progress = {});

// The frictionless linear contact genesis packs with (PackingSpec::modulus, stiffness_ratio).
ContactMaterial packing_contact(const PackingSpec& packing, const Materials& materials);

// Mean unbalanced-force ratio (PFC ratio-average): mean |resultant force| over the balls divided
// by the mean normal force of the touching ball-ball and ball-wall contacts (0 if none touch).
double mean_unbalanced_ratio(const World& world);

// Number of balls the packing rule gives for a solid volume (PackingSpec::porosity_definition).
size_t genesis_ball_count(const PackingSpec& packing, double volume);

}  // namespace gf
