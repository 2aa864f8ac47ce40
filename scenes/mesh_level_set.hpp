// mesh_level_set.hpp: arbitrary grain shapes from a closed triangle mesh (STL ascii or binary,
// or Wavefront OBJ; scenes/triangle_mesh.hpp). The mesh is read, checked as the boundary of a
// solid (scenes/mesh_validation.hpp: closed, oriented, not self-intersecting), scaled to metres
// and converted to an OpenVDB narrow-band level set (openvdb::tools::meshToLevelSet, sign
// flood-filled), which is wrapped in the GrainShape interface of scenes/grain_shape.hpp so the
// same genesis fills it.
//
// Frame: the mesh is used in its own coordinates (times `scale`); the grain axis is z and the
// platens sit at the mesh's lowest and highest z. The vessel is the convex hull of the mesh in
// the xy plane (a convex prism), so concave faces and holes are carved after packing.
// Signed distance: exact to the voxel within `band_voxels` of the surface, clamped beyond it;
// the sign is right everywhere (the level set is flood-filled), which is what carving needs.
// Cross-section: volume / height (exact for prismatic grains, a mean section otherwise).
// Bounds, checked before anything is allocated: coordinates within kMaxMeshCoordinate of the
// origin (so volumes and areas stay far inside the double range); the level set's voxel at
// least kMinVoxelMm and at most 1/kMinVoxelsAcross of the smallest bounding-box edge (a coarser
// grid has no voxel inside a thin grain and carves every ball: trilinear sampling places the
// surface to about a voxel); the grid within kMaxVoxelsFromOrigin voxels of the origin (its points are
// single precision: there a vertex is placed to 1/1000 voxel); its narrow band at most
// kMaxBandVoxels voxels (about 1 GB with OpenVDB's construction buffers).
// OpenVDB stays inside mesh_level_set.cpp.
#pragma once
#include <filesystem>

#include "scenes/grain_shape.hpp"
#include "scenes/mesh_validation.hpp"
#include "scenes/triangle_mesh.hpp"

namespace gf {

inline constexpr double kMaxMeshCoordinate = 1e3;        // m
inline constexpr double kMinVoxelMm = 1e-4;              // mm (OpenVDB needs scales >= 1e-5)
inline constexpr double kMinVoxelsAcross = 10.0;         // voxels across the smallest edge
inline constexpr double kMaxVoxelsFromOrigin = 16384.0;  // 2^14: float spacing <= 2^-10 voxel
inline constexpr double kMaxBandVoxels = 1e8;

struct MeshGrainSettings {
  double scale = 1e-3;       // file units -> m (1e-3: the file is in millimetres)
  double voxel = 0.0;        // level-set voxel, m (0: 1/100 of the smallest bounding-box edge)
  double band_voxels = 3.0;  // half width of the narrow band, voxels
};

// The grain shape of a mesh file (kind "mesh"). Throws MeshFileError for a bad file or a level
// set beyond the bounds above.
GrainShape make_mesh_grain_shape(const std::filesystem::path& file, const MeshGrainSettings& s = {});

// The same without the level set (signed_distance left empty): box, volume, section and vessel,
// with every check of make_mesh_grain_shape, for estimates before the specimen is built.
GrainShape mesh_grain_outline(const std::filesystem::path& file, const MeshGrainSettings& s = {});

}  // namespace gf
