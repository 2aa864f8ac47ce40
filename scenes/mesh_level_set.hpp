// mesh_level_set.hpp: arbitrary grain shapes from a closed triangle mesh (STL ascii or binary,
// or Wavefront OBJ). The mesh is read, checked (closed, consistently oriented, non-degenerate),
// scaled to metres and converted to an OpenVDB narrow-band level set
// (openvdb::tools::meshToLevelSet, sign flood-filled), which is wrapped in the GrainShape
// interface of scenes/grain_shape.hpp so the same genesis fills it.
//
// Frame: the mesh is used in its own coordinates (times `scale`); the grain axis is z and the
// platens sit at the mesh's lowest and highest z. The vessel is the convex hull of the mesh in
// the xy plane (a convex prism), so concave faces and holes are carved after packing.
// Signed distance: exact to the voxel within `band_voxels` of the surface, clamped beyond it;
// the sign is right everywhere (the level set is flood-filled), which is what carving needs.
// Cross-section: volume / height (exact for prismatic grains, a mean section otherwise).
// OpenVDB stays inside mesh_level_set.cpp.
#pragma once
#include <array>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "ecs/vec3.hpp"
#include "scenes/grain_shape.hpp"

namespace gf {

// A bad mesh file: the message names the file, the line (text formats) and what was expected.
struct MeshFileError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

struct TriangleMesh {
  std::vector<Vec3> vertices;                  // in file units until scaled
  std::vector<std::array<uint32_t, 3>> triangles;
};

struct MeshGrainSettings {
  double scale = 1e-3;      // file units -> m (1e-3: the file is in millimetres)
  double voxel = 0.0;       // level-set voxel, m (0: 1/100 of the smallest bounding-box edge)
  double band_voxels = 3.0; // half width of the narrow band, voxels
};

// Reads an STL (ascii or binary, by content) or OBJ (by extension .obj) file; vertices of STL
// facets are welded by exact coordinates. Throws MeshFileError.
TriangleMesh read_triangle_mesh(const std::filesystem::path& file);

// Writes a mesh as OBJ (vertices and 1-based faces), `precision` significant digits.
void write_obj(const std::filesystem::path& file, const TriangleMesh& mesh, const std::string& comment,
               int precision = 10);

// Throws MeshFileError (naming `file`) unless every edge is shared by exactly two triangles with
// opposite directions (closed, consistently oriented) and no triangle is degenerate.
void check_closed_mesh(const TriangleMesh& mesh, const std::string& file);

// Signed volume by the divergence theorem (positive for outward-oriented triangles).
double mesh_volume(const TriangleMesh& mesh);

// The grain shape of a mesh file (kind "mesh"). Throws MeshFileError for a bad file.
GrainShape make_mesh_grain_shape(const std::filesystem::path& file, const MeshGrainSettings& s = {});

}  // namespace gf
