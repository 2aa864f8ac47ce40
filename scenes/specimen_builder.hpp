// specimen_builder.hpp: SceneDescription -> World: the grain's geometry, genesis (or the box
// lattice), then the scene's joint planes. The result carries what the lab test needs (the
// cross-section area of the solid) and the genesis figures for the summary. Before building,
// estimate_specimen_size() says how many balls the scene makes and how much memory its run
// needs, so that commands can refuse a scene that cannot fit instead of failing mid-way.
#pragma once
#include <string>
#include <vector>

#include "ecs/world.hpp"
#include "scenes/genesis.hpp"
#include "scenes/joint_activation.hpp"
#include "scenes/scene.hpp"

namespace gf {

struct Specimen {
  std::string kind;                   // grain shape
  double area = 0.0;                  // cross-section of the solid normal to the axis, m^2
  double volume = 0.0;                // solid volume, m^3
  double analytic_young = 0.0;        // closed-form modulus (lattice only), Pa
  double analytic_young_gauge = 0.0;  // the same, gauge strain of the middle third (lattice only)
  GenesisReport genesis;              // genesis figures (counts only for a lattice)
  std::vector<JointActivation> joints;
};

// The grain shape of a genesis scene (not "lattice"): analytic, or the level set of the mesh
// file (millimetres). Throws MeshFileError for a bad mesh file.
GrainShape scene_grain_shape(const GrainSpec& grain);

// What a scene's run needs, estimated before anything is built.
struct SpecimenSize {
  double balls = 0.0;           // balls placed by genesis (the packing rule), or the lattice's
  double bytes_per_ball = 0.0;  // memory per ball over the whole run, B
  double bytes = 0.0;           // balls x bytes_per_ball + the program's own, B
  bool addressable = true;      // the tables' 32-bit row and slot indices can hold it
};

// Counts in double (no overflow for absurd scenes). A mesh grain's file is read and checked, but
// its level set is not built. Throws MeshFileError for a bad mesh or one too small for its balls.
SpecimenSize estimate_specimen_size(const SceneDescription& scene);

// Replaces `world` by the scene's specimen between the platens "bottom" and "top".
// Throws std::invalid_argument for a scene it cannot build (e.g. a plane crossing no bond, a
// grain that no ball lies inside).
Specimen build_specimen(World& world, const SceneDescription& scene, const GenesisProgressFn& progress = {});

}  // namespace gf
