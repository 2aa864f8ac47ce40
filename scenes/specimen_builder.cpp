// specimen_builder.cpp: dispatch on the grain shape, then joint planes.
#include "scenes/specimen_builder.hpp"

#include <stdexcept>

#include "scenes/box_specimen.hpp"
#include "scenes/grain_shape.hpp"
#include "scenes/joint_builder.hpp"
#include "scenes/mesh_level_set.hpp"

namespace gf {
namespace {

Specimen build_lattice(World& world, const SceneDescription& scene) {
  BoxSpecimenSettings s;
  s.nx = scene.grain.lattice_nx;
  s.ny = scene.grain.lattice_ny;
  s.nz = scene.grain.lattice_nz;
  s.radius = scene.packing.radius_min;
  s.materials = scene.materials;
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
                                              3.14159265358979323846 * s.radius * s.radius *
                                              s.radius / sp.volume;
  sp.genesis.settled = true;
  return sp;
}

}  // namespace

GrainShape scene_grain_shape(const GrainSpec& grain) {
  if (grain.shape != "mesh") return make_grain_shape(grain);
  MeshGrainSettings m;
  m.voxel = grain.mesh_voxel;  // 0: the level set's default (1/100 of the smallest edge)
  return make_mesh_grain_shape(grain.mesh_file, m);  // file in millimetres
}

Specimen build_specimen(World& world, const SceneDescription& scene,
                        const GenesisProgressFn& progress) {
  Specimen sp;
  if (scene.grain.shape == "lattice") {
    sp = build_lattice(world, scene);
  } else {
    const GrainShape shape = scene_grain_shape(scene.grain);
    sp.kind = shape.kind;
    sp.area = shape.cross_section;
    sp.volume = shape.volume;
    sp.genesis = run_genesis(world, shape, scene.packing, scene.materials, progress);
  }
  world.integration.local_damping = scene.loading.local_damping;
  if (!scene.joints.empty()) sp.joints = install_joint_planes(world, scene.joints);
  return sp;
}

}  // namespace gf
