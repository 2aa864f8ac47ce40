// scene.hpp: the in-memory scene description, what a scene file (TOML) is parsed into and what
// the builders (grain geometry, genesis, walls, joint planes) and the lab test consume.
// Units are SI throughout; scene files name units in their keys (e.g. height_mm).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "ecs/materials.hpp"
#include "ecs/vec3.hpp"

namespace gf {

struct GrainSpec {
  std::string shape = "hex_prism";  // hex_prism | cylinder | box | mesh
  double height = 11.40e-3;         // prism / cylinder height, m
  double side = 5.70e-3;            // hexagon side, m
  double radius = 0.0;              // cylinder radius, m
  Vec3 box_size;                    // box edges, m
  bool perforated = false;          // seven perforations of the real grain
  double hole_diameter = 0.0;       // m
  double hole_circle_radius = 0.0;  // distance of the six outer holes from the axis, m
  std::string mesh_file;            // STL/OBJ for shape = mesh
};

struct PackingSpec {
  double radius_min = 0.20e-3;      // m
  double radius_ratio = 1.5;        // Rmax / Rmin
  double porosity = 0.2595;         // target porosity
  uint64_t seed = 1;
  double isotropic_stress = 0.1e6;  // locked-in stress target before bonding, Pa
  double bond_gap = 0.0;            // bond pairs with gap <= this (relative to mean radius)
};

struct LoadingSpec {
  double platen_speed = 5.7e-3;     // each platen, m/s
  double platen_friction = 0.0;
  double max_strain = 0.05;
  double post_peak_fraction = 0.8;
  double density_scaling = 1.0;     // inertial mass factor (1: off)
};

struct OutputSpec {
  std::string folder = "runs/case";
  uint64_t history_every = 100;     // steps between history rows
  bool vtk = true;
  bool plots = true;
};

// A defect joint plane (bpm-physics.md section 3.3).
struct JointSpec {
  std::string name;
  Vec3 point, normal;
  std::string extent = "infinite";  // infinite | disc | rectangle
  double radius = 0.0;              // disc radius, m
  Vec3 axis_u;                      // rectangle in-plane axis
  double half_u = 0.0, half_v = 0.0;  // rectangle half sizes, m
  double activated_ratio = 0.0;     // fraction of crossing bonded contacts turned smooth-joint
  uint64_t seed = 1;
  double normal_stiffness = 0.0, shear_stiffness = 0.0;  // Pa/m
  double friction = 0.1;
  double dilation = 0.0;            // rad
};

struct SceneDescription {
  std::string source_file;          // for error messages and the summary
  std::string name = "case";
  GrainSpec grain;
  PackingSpec packing;
  Materials materials;
  LoadingSpec loading;
  OutputSpec output;
  std::vector<JointSpec> joints;
};

}  // namespace gf
