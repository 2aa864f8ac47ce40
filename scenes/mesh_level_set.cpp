// mesh_level_set.cpp: a validated mesh -> the grain's box, volume and vessel (the outline),
// with the bounds of the level set checked, then the OpenVDB level set.
#include "scenes/mesh_level_set.hpp"

#include <openvdb/openvdb.h>
#include <openvdb/tools/Interpolation.h>
#include <openvdb/tools/MeshToVolume.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace gf {
namespace {

// The grid lives in millimetres (x / kUnit): OpenVDB rejects transforms whose determinant is
// below 1e-15, which a voxel of 10 um expressed in metres would be.
constexpr double kUnit = 1e-3;

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& what) {
  throw MeshFileError("mesh file '" + file.string() + "': " + what);
}

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// Convex hull of the xy projection, counter-clockwise (Andrew's monotone chain).
std::vector<Vec3> convex_hull_xy(std::vector<Vec3> p) {
  std::sort(p.begin(), p.end(),
            [](const Vec3& a, const Vec3& b) { return a.x != b.x ? a.x < b.x : a.y < b.y; });
  auto turn = [](const Vec3& o, const Vec3& a, const Vec3& b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
  };
  std::vector<Vec3> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && turn(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && turn(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k > 1 ? k - 1 : k);
  for (Vec3& v : h) v.z = 0.0;
  return h;
}

struct Outline {
  TriangleMesh mesh;   // validated, scaled to metres, outward
  GrainShape shape;    // without the signed distance
  double voxel = 0.0;  // m
};

Outline outline(const std::filesystem::path& file, const MeshGrainSettings& s) {
  if (!(s.scale > 0.0 && std::isfinite(s.scale))) fail(file, "mesh scale must be a finite number > 0");
  if (!(s.band_voxels > 0.0 && std::isfinite(s.band_voxels)))
    fail(file, "the narrow band must be > 0 voxels");
  Outline o;
  TriangleMesh& mesh = o.mesh;
  mesh = read_triangle_mesh(file);
  check_solid_mesh(mesh, file.string());
  for (Vec3& v : mesh.vertices) {
    v = s.scale * v;
    if (!(std::fabs(v.x) <= kMaxMeshCoordinate && std::fabs(v.y) <= kMaxMeshCoordinate &&
          std::fabs(v.z) <= kMaxMeshCoordinate))
      fail(file, "a vertex lies farther than " + number(kMaxMeshCoordinate) +
                     " m from the origin after scaling (expected a grain-sized mesh; is the unit right?)");
  }
  double volume = mesh_volume(mesh);
  if (volume < 0.0) {  // inward-oriented: flip, the solid is the same
    for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
    volume = -volume;
  }
  GrainShape& g = o.shape;
  g.kind = "mesh";
  g.lo = g.hi = mesh.vertices[0];
  for (const Vec3& v : mesh.vertices) {
    g.lo = {std::min(g.lo.x, v.x), std::min(g.lo.y, v.y), std::min(g.lo.z, v.z)};
    g.hi = {std::max(g.hi.x, v.x), std::max(g.hi.y, v.y), std::max(g.hi.z, v.z)};
  }
  const Vec3 ext = g.hi - g.lo;
  if (!(ext.x > 0.0 && ext.y > 0.0 && ext.z > 0.0))
    fail(file, "the mesh is flat (zero extent along an axis)");
  g.volume = volume;
  g.cross_section = volume / ext.z;
  const std::vector<Vec3> hull = convex_hull_xy(mesh.vertices);
  double area2 = 0.0;
  for (size_t k = 0; k < hull.size(); ++k) {
    const Vec3 p = hull[k], q = hull[(k + 1) % hull.size()];
    area2 += p.x * q.y - q.x * p.y;
    const Vec3 d = q - p;
    g.side_walls.push_back({p, (1.0 / std::hypot(d.x, d.y)) * Vec3{-d.y, d.x, 0.0}});  // inward (left)
  }
  g.vessel_area = 0.5 * area2;

  // The level set's bounds, before it is built.
  o.voxel = s.voxel > 0.0 ? s.voxel : std::min({ext.x, ext.y, ext.z}) / 100.0;
  const double voxel_mm = o.voxel / kUnit;
  if (!(voxel_mm >= kMinVoxelMm))
    fail(file, "level-set voxel " + number(voxel_mm) + " mm is below " + number(kMinVoxelMm) +
                   " mm (set grain.mesh_voxel_mm, or the mesh is far smaller than a grain)");
  const double smallest_mm = g.smallest_size() / kUnit;
  if (!(voxel_mm * kMinVoxelsAcross <= smallest_mm))
    fail(file, "level-set voxel " + number(voxel_mm) + " mm is more than 1/" + number(kMinVoxelsAcross) +
                   " of the mesh's smallest size, " + number(smallest_mm) +
                   " mm: the level set cannot place its surface (expected grain.mesh_voxel_mm <= " +
                   number(smallest_mm / kMinVoxelsAcross) + ", or 0 for 1/100)");
  const double reach = std::max({std::fabs(g.lo.x), std::fabs(g.lo.y), std::fabs(g.lo.z), std::fabs(g.hi.x),
                                 std::fabs(g.hi.y), std::fabs(g.hi.z)}) /
                       o.voxel;
  if (!(reach <= kMaxVoxelsFromOrigin))
    fail(file,
         "the mesh reaches " + number(reach) + " voxels from the origin, more than the " +
             number(kMaxVoxelsFromOrigin) +
             " at which the level set (single precision) still places it to 1/1000 voxel: move the mesh "
             "to the origin or use a larger grain.mesh_voxel_mm");
  double area = 0.0;
  for (const auto& t : mesh.triangles)
    area += 0.5 *
            norm(cross(mesh.vertices[t[1]] - mesh.vertices[t[0]], mesh.vertices[t[2]] - mesh.vertices[t[0]]));
  const double band = area / (o.voxel * o.voxel) * (2.0 * s.band_voxels + 1.0);
  if (!(band <= kMaxBandVoxels))
    fail(file, "the level set's narrow band would hold about " + number(band) + " voxels, more than " +
                   number(kMaxBandVoxels) + " (use a larger grain.mesh_voxel_mm)");
  return o;
}

}  // namespace

GrainShape mesh_grain_outline(const std::filesystem::path& file, const MeshGrainSettings& s) {
  return outline(file, s).shape;
}

GrainShape make_mesh_grain_shape(const std::filesystem::path& file, const MeshGrainSettings& s) {
  Outline o = outline(file, s);
  const TriangleMesh& mesh = o.mesh;
  GrainShape g = std::move(o.shape);
  openvdb::initialize();
  std::vector<openvdb::Vec3s> points;  // grid world space, mm
  points.reserve(mesh.vertices.size());
  for (const Vec3& v : mesh.vertices)
    points.emplace_back(static_cast<float>(v.x / kUnit), static_cast<float>(v.y / kUnit),
                        static_cast<float>(v.z / kUnit));
  std::vector<openvdb::Vec3I> tris;
  tris.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) tris.emplace_back(t[0], t[1], t[2]);
  openvdb::FloatGrid::Ptr grid;
  try {
    const auto xform = openvdb::math::Transform::createLinearTransform(o.voxel / kUnit);
    grid = openvdb::tools::meshToLevelSet<openvdb::FloatGrid>(*xform, points, tris,
                                                              static_cast<float>(s.band_voxels));
  } catch (const openvdb::Exception& e) {
    fail(file, std::string("the level set cannot be built: ") + e.what());
  }
  std::shared_ptr<const openvdb::FloatGrid> level_set = grid;
  g.signed_distance = [level_set](const Vec3& x) {
    const openvdb::Vec3R ijk =
        level_set->transform().worldToIndex(openvdb::Vec3R(x.x / kUnit, x.y / kUnit, x.z / kUnit));
    return kUnit * static_cast<double>(openvdb::tools::BoxSampler::sample(level_set->tree(), ijk));
  };
  return g;
}

}  // namespace gf
