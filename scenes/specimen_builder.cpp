// specimen_builder.cpp: dispatch on the grain shape, then joint planes; the size estimate. The specimen is
// built with the scene's materials after its model extensions (scenes/extension_laws.hpp); a stiffness law
// leaves the genesis packing as it is without it (the packing's contacts keep the scene's modulus), so that
// only the bonded specimen's stiffnesses change.
#include "scenes/specimen_builder.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>

#include "ecs/columns.hpp"
#include "scenes/box_specimen.hpp"
#include "scenes/extension_laws.hpp"
#include "scenes/grain_shape.hpp"
#include "scenes/joint_builder.hpp"
#include "scenes/mesh_level_set.hpp"

namespace gf {
namespace {

std::string millimetres(double metres) {
  char text[32];
  std::snprintf(text, sizeof text, "%g mm", metres * 1e3);
  return text;
}

Specimen build_lattice(World& world, const SceneDescription& scene) {
  BoxSpecimenSettings s;
  s.nx = scene.grain.lattice_nx;
  s.ny = scene.grain.lattice_ny;
  s.nz = scene.grain.lattice_nz;
  s.radius = scene.packing.radius_min;
  s.materials = extended_materials(scene, 2.0 * s.radius * s.nz);
  build_box_specimen(world, s);
  Specimen sp;
  sp.kind = "lattice";
  const double d = 2.0 * s.radius;
  sp.area = (d * s.nx) * (d * s.ny);
  sp.volume = sp.area * d * s.nz;
  sp.analytic_young = box_specimen_modulus(s);
  sp.analytic_young_gauge = box_specimen_gauge_modulus(s);
  sp.genesis.balls = sp.genesis.balls_placed = world.particles.size();
  sp.genesis.bonds = world.bonds.size();
  sp.genesis.bonds_per_ball = 2.0 * static_cast<double>(sp.genesis.bonds) / sp.genesis.balls;
  sp.genesis.porosity_ball_volume = 1.0 - static_cast<double>(sp.genesis.balls) * 4.0 / 3.0 *
                                              3.14159265358979323846 * s.radius * s.radius * s.radius /
                                              sp.volume;
  sp.genesis.settled = true;
  return sp;
}

// The packing of a genesis specimen built with `materials`: the scene's, its contacts pinned to
// the scene's modulus where the materials' differs (a stiffness law), as genesis would pack
// them without it.
PackingSpec packing_of(const SceneDescription& scene, const Materials& materials) {
  PackingSpec p = scene.packing;
  if (p.modulus == 0.0 && materials.contact.modulus != scene.materials.contact.modulus)
    p.modulus = scene.materials.contact.modulus;
  return p;
}

// Rows per ball of a bonded specimen at its densest (a face-centred cubic packing: 12 touching
// neighbours, so 6 bonds and 6 touching pairs per ball), plus the candidate pairs within the
// Verlet skin; every ball may touch a platen. Measured for comparison: the paper grain has 2.8
// bonds and 4.9 candidate pairs per ball, table data 1.7 KB and peak RSS 3.1 KB per ball.
constexpr double kBondsPerBall = 6.0, kContactsPerBall = 7.0, kWallContactsPerBall = 1.0;
constexpr double kSlotsPerBall = kContactsPerBall + kWallContactsPerBall;  // + lone bonds (few)
constexpr double kCracksPerBall = 1.0;  // 0.37 at the paper grain's 80 % post-peak stop
// Every row is counted with every column it may hold a value in (RowColumns::Largest: the bonds'
// own strength columns of scattered strengths, and an own normal for every bond, as each bond has
// at installation). Growing vectors hold up to twice their rows for a while, and genesis keeps
// its packing world beside the specimen while it hands the balls over: half as much again as the
// tables.
constexpr double kSlack = 1.5;
constexpr double kProgramBytes = 64e6;  // code, libraries, TBB, output buffers

template <class Table>
double largest_row() {
  return static_cast<double>(row_bytes<Table>(RowColumns::Largest));
}

double bytes_per_ball() {
  const double particle = largest_row<ParticleTable>() + sizeof(Vec3);     // + position at build
  const double contact = largest_row<ContactTable>() + sizeof(uint32_t);   // + its bond row
  const double slot = largest_row<ForceStore>() + 2.0 * sizeof(uint32_t);  // + CSR entries
  const double tables = particle + kContactsPerBall * contact + kBondsPerBall * largest_row<BondTable>() +
                        kWallContactsPerBall * largest_row<WallContactTable>() + kSlotsPerBall * slot +
                        sizeof(uint32_t) /* CSR offset */ + kCracksPerBall * sizeof(CrackRecord);
  return kSlack * tables;
}

}  // namespace

SpecimenSize estimate_specimen_size(const SceneDescription& scene) {
  SpecimenSize z;
  const PackingSpec& p = scene.packing;
  if (scene.grain.shape == "lattice") {
    z.balls = static_cast<double>(scene.grain.lattice_nx) * scene.grain.lattice_ny * scene.grain.lattice_nz;
  } else {
    GrainShape shape;
    if (scene.grain.shape == "mesh") {
      MeshGrainSettings m;
      m.voxel = scene.grain.mesh_voxel;
      shape = mesh_grain_outline(scene.grain.mesh_file, m);
      if (!balls_fit(shape, p.radius_min * p.radius_ratio))  // the reader checks the other shapes
        throw MeshFileError("mesh file '" + scene.grain.mesh_file + "': packing.radius_min_mm: " +
                            kBallsTooLarge + " (" + millimetres(shape.smallest_size()) +
                            ", against 4 Rmax = " + millimetres(4.0 * p.radius_min * p.radius_ratio) + ")");
    } else {
      shape = make_grain_shape(scene.grain);
    }
    const double vessel = shape.vessel_area * shape.height();
    // No more balls than the vessel holds at radius Rmin with no pores; below that bound the
    // packing rule's exact count (whose integer conversion needs a value in range).
    const double bound = vessel / (4.0 / 3.0 * std::numbers::pi * p.radius_min * p.radius_min * p.radius_min);
    z.balls = bound < 1e15 ? static_cast<double>(genesis_ball_count(p, vessel)) : bound;
  }
  z.bytes_per_ball = bytes_per_ball();
  z.bytes = z.balls * z.bytes_per_ball + kProgramBytes;
  // Rows are uint32_t; the force store's CSR entries (two per slot) are indexed by uint32_t too.
  z.addressable = z.balls * kSlotsPerBall * 2.0 < 4294967295.0;
  return z;
}

GrainShape scene_grain_shape(const GrainSpec& grain) {
  if (grain.shape != "mesh") return make_grain_shape(grain);
  MeshGrainSettings m;
  m.voxel = grain.mesh_voxel;  // 0: the level set's default (1/100 of the smallest edge)
  return make_mesh_grain_shape(grain.mesh_file, m);  // file in millimetres
}

Specimen build_specimen(World& world, const SceneDescription& scene, const GenesisProgressFn& progress) {
  Specimen sp;
  if (scene.grain.shape == "lattice") {
    sp = build_lattice(world, scene);
  } else {
    const GrainShape shape = scene_grain_shape(scene.grain);
    sp.kind = shape.kind;
    sp.area = shape.cross_section;
    sp.volume = shape.volume;
    const Materials materials = extended_materials(scene, shape.height());
    sp.genesis = run_genesis(world, shape, packing_of(scene, materials), materials, progress);
    if (world.particles.size() == 0)
      throw std::invalid_argument("grain: no ball of the packing lies inside the grain (" + shape.kind +
                                  "): expected a grain larger than its balls and, for a mesh, a level-set "
                                  "voxel that resolves it");
  }
  world.integration.local_damping = scene.loading.local_damping;
  if (!scene.joints.empty()) sp.joints = install_joint_planes(world, scene.joints);
  return sp;
}

}  // namespace gf
