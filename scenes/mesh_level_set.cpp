// mesh_level_set.cpp: triangle-mesh readers (STL ascii/binary, OBJ), closedness check and the
// OpenVDB level-set grain shape.
#include "scenes/mesh_level_set.hpp"

#include <openvdb/openvdb.h>
#include <openvdb/tools/Interpolation.h>
#include <openvdb/tools/MeshToVolume.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>

namespace gf {
namespace {

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& what, size_t line = 0) {
  std::string where = "mesh file '" + file.string() + "'";
  if (line) where += ", line " + std::to_string(line);
  throw MeshFileError(where + ": " + what);
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Vertex welding by exact coordinates (deterministic: std::map, insertion order of first use).
struct Welder {
  TriangleMesh& mesh;
  std::map<std::tuple<double, double, double>, uint32_t> index;
  uint32_t add(const Vec3& v) {
    auto [it, fresh] = index.try_emplace({v.x, v.y, v.z}, static_cast<uint32_t>(mesh.vertices.size()));
    if (fresh) mesh.vertices.push_back(v);
    return it->second;
  }
};

TriangleMesh read_binary_stl(const std::filesystem::path& file, const std::string& bytes) {
  uint32_t n = 0;
  std::memcpy(&n, bytes.data() + 80, 4);
  TriangleMesh mesh;
  Welder weld{mesh, {}};
  for (uint32_t t = 0; t < n; ++t) {
    const char* rec = bytes.data() + 84 + 50 * static_cast<size_t>(t);
    std::array<uint32_t, 3> tri{};
    for (int k = 0; k < 3; ++k) {
      float xyz[3];
      std::memcpy(xyz, rec + 12 + 12 * k, 12);  // after the 12-byte facet normal
      const Vec3 v{xyz[0], xyz[1], xyz[2]};
      if (!finite(v)) fail(file, "facet " + std::to_string(t + 1) + " has a non-finite vertex");
      tri[k] = weld.add(v);
    }
    mesh.triangles.push_back(tri);
  }
  return mesh;
}

TriangleMesh read_ascii_stl(const std::filesystem::path& file, const std::string& text) {
  TriangleMesh mesh;
  Welder weld{mesh, {}};
  std::istringstream in(text);
  std::string line;
  size_t lineno = 0;
  std::vector<Vec3> loop;
  bool in_facet = false, ended = false;
  while (std::getline(in, line)) {
    ++lineno;
    std::istringstream ls(line);
    std::string word;
    if (!(ls >> word)) continue;
    word = lower(word);
    if (ended) fail(file, "text after 'endsolid'", lineno);
    if (word == "solid") continue;
    if (word == "endsolid") { ended = true; continue; }
    if (word == "facet") {
      if (in_facet) fail(file, "'facet' inside a facet (missing 'endfacet')", lineno);
      in_facet = true;
      loop.clear();
    } else if (word == "outer" || word == "endloop") {
      if (!in_facet) fail(file, "'" + word + "' outside a facet", lineno);
    } else if (word == "vertex") {
      Vec3 v;
      if (!in_facet || !(ls >> v.x >> v.y >> v.z)) fail(file, "expected 'vertex x y z' inside a facet", lineno);
      if (!finite(v)) fail(file, "non-finite vertex", lineno);
      loop.push_back(v);
    } else if (word == "endfacet") {
      if (!in_facet || loop.size() != 3)
        fail(file, "a facet needs exactly 3 vertices, found " + std::to_string(loop.size()), lineno);
      mesh.triangles.push_back({weld.add(loop[0]), weld.add(loop[1]), weld.add(loop[2])});
      in_facet = false;
    } else {
      fail(file, "unexpected '" + word + "' (ascii STL: solid, facet, outer loop, vertex, endloop, endfacet, endsolid)", lineno);
    }
  }
  if (in_facet) fail(file, "file ends inside a facet", lineno);
  return mesh;
}

// OBJ face corner "i", "i/t", "i//n" or "i/t/n"; negative indices count from the end.
uint32_t obj_index(const std::filesystem::path& file, const std::string& corner, size_t nverts, size_t lineno) {
  const std::string head = corner.substr(0, corner.find('/'));
  long long i = 0;
  size_t used = 0;
  try { i = std::stoll(head, &used); } catch (const std::exception&) { used = 0; }
  if (used == 0 || used != head.size()) fail(file, "bad face index '" + corner + "'", lineno);
  const long long idx = i > 0 ? i - 1 : static_cast<long long>(nverts) + i;
  if (i == 0 || idx < 0 || idx >= static_cast<long long>(nverts))
    fail(file, "face index " + head + " out of range (" + std::to_string(nverts) + " vertices so far)", lineno);
  return static_cast<uint32_t>(idx);
}

TriangleMesh read_obj(const std::filesystem::path& file, const std::string& text) {
  TriangleMesh mesh;
  std::istringstream in(text);
  std::string line;
  size_t lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    const size_t hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::istringstream ls(line);
    std::string word;
    if (!(ls >> word)) continue;
    if (word == "v") {
      Vec3 v;
      if (!(ls >> v.x >> v.y >> v.z)) fail(file, "expected 'v x y z'", lineno);
      if (!finite(v)) fail(file, "non-finite vertex", lineno);
      mesh.vertices.push_back(v);
    } else if (word == "f") {
      std::vector<uint32_t> poly;
      std::string corner;
      while (ls >> corner) poly.push_back(obj_index(file, corner, mesh.vertices.size(), lineno));
      if (poly.size() < 3) fail(file, "a face needs at least 3 vertices", lineno);
      for (size_t k = 1; k + 1 < poly.size(); ++k) mesh.triangles.push_back({poly[0], poly[k], poly[k + 1]});
    } else if (word != "vn" && word != "vt" && word != "o" && word != "g" && word != "s" &&
               word != "usemtl" && word != "mtllib") {
      fail(file, "unsupported OBJ statement '" + word + "' (expected v, f, or vn/vt/o/g/s/usemtl/mtllib)", lineno);
    }
  }
  return mesh;
}

// Convex hull of the xy projection, counter-clockwise (Andrew's monotone chain).
std::vector<Vec3> convex_hull_xy(std::vector<Vec3> p) {
  std::sort(p.begin(), p.end(), [](const Vec3& a, const Vec3& b) { return a.x != b.x ? a.x < b.x : a.y < b.y; });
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

}  // namespace

TriangleMesh read_triangle_mesh(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) fail(file, "cannot open");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.empty()) fail(file, "is empty");
  const std::string ext = lower(file.extension().string());
  TriangleMesh mesh;
  if (ext == ".obj") {
    mesh = read_obj(file, bytes);
  } else if (ext == ".stl") {
    uint32_t n = 0;
    if (bytes.size() >= 84) std::memcpy(&n, bytes.data() + 80, 4);
    if (bytes.size() >= 84 && bytes.size() == 84 + 50 * static_cast<size_t>(n))
      mesh = read_binary_stl(file, bytes);
    else if (lower(bytes.substr(0, 5)) == "solid")
      mesh = read_ascii_stl(file, bytes);
    else
      fail(file, "neither ascii STL (starts with 'solid') nor binary STL (size 84 + 50 n for n facets)");
  } else {
    fail(file, "unknown mesh format '" + ext + "' (expected .stl or .obj)");
  }
  if (mesh.triangles.empty()) fail(file, "contains no triangles");
  return mesh;
}

void write_obj(const std::filesystem::path& file, const TriangleMesh& mesh, const std::string& comment,
               int precision) {
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
  std::ofstream out(file);
  if (!out) throw std::runtime_error("cannot write " + file.string());
  out << "# " << comment << '\n';
  out.precision(precision);
  for (const Vec3& v : mesh.vertices) out << "v " << v.x << ' ' << v.y << ' ' << v.z << '\n';
  for (const auto& t : mesh.triangles) out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
}

void check_closed_mesh(const TriangleMesh& mesh, const std::string& file) {
  std::map<std::pair<uint32_t, uint32_t>, uint32_t> directed;
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const Vec3 a = mesh.vertices[tri[0]], b = mesh.vertices[tri[1]], c = mesh.vertices[tri[2]];
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2] || norm2(cross(b - a, c - a)) == 0.0)
      fail(file, "triangle " + std::to_string(t + 1) + " is degenerate (zero area)");
    for (int k = 0; k < 3; ++k)
      if (++directed[{tri[k], tri[(k + 1) % 3]}] > 1)
        fail(file, "an edge is used twice in the same direction (inconsistent orientation or non-manifold)");
  }
  size_t open = 0;
  for (const auto& [edge, count] : directed) open += !directed.count({edge.second, edge.first});
  if (open) fail(file, "the mesh is not closed: " + std::to_string(open) + " edges have no opposite edge");
}

double mesh_volume(const TriangleMesh& mesh) {
  double six_v = 0.0;
  for (const auto& t : mesh.triangles)
    six_v += dot(mesh.vertices[t[0]], cross(mesh.vertices[t[1]], mesh.vertices[t[2]]));
  return six_v / 6.0;
}

GrainShape make_mesh_grain_shape(const std::filesystem::path& file, const MeshGrainSettings& s) {
  if (!(s.scale > 0.0)) fail(file, "mesh scale must be > 0");
  TriangleMesh mesh = read_triangle_mesh(file);
  check_closed_mesh(mesh, file.string());
  for (Vec3& v : mesh.vertices) v = s.scale * v;
  double volume = mesh_volume(mesh);
  if (volume < 0.0) {  // inward-oriented: flip, the solid is the same
    for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
    volume = -volume;
  }
  GrainShape g;
  g.kind = "mesh";
  g.lo = g.hi = mesh.vertices[0];
  for (const Vec3& v : mesh.vertices) {
    g.lo = {std::min(g.lo.x, v.x), std::min(g.lo.y, v.y), std::min(g.lo.z, v.z)};
    g.hi = {std::max(g.hi.x, v.x), std::max(g.hi.y, v.y), std::max(g.hi.z, v.z)};
  }
  const Vec3 ext = g.hi - g.lo;
  if (!(ext.x > 0.0 && ext.y > 0.0 && ext.z > 0.0)) fail(file, "the mesh is flat (zero extent along an axis)");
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

  // The grid lives in millimetres (x / kUnit): OpenVDB rejects transforms whose determinant is
  // below 1e-15, which a voxel of 10 um expressed in metres would be.
  constexpr double kUnit = 1e-3;
  openvdb::initialize();
  const double voxel = s.voxel > 0.0 ? s.voxel : std::min({ext.x, ext.y, ext.z}) / 100.0;
  const auto xform = openvdb::math::Transform::createLinearTransform(voxel / kUnit);
  std::vector<openvdb::Vec3s> points;  // grid world space, mm
  points.reserve(mesh.vertices.size());
  for (const Vec3& v : mesh.vertices)
    points.emplace_back(static_cast<float>(v.x / kUnit), static_cast<float>(v.y / kUnit),
                        static_cast<float>(v.z / kUnit));
  std::vector<openvdb::Vec3I> tris;
  tris.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) tris.emplace_back(t[0], t[1], t[2]);
  openvdb::FloatGrid::Ptr grid =
      openvdb::tools::meshToLevelSet<openvdb::FloatGrid>(*xform, points, tris, static_cast<float>(s.band_voxels));
  std::shared_ptr<const openvdb::FloatGrid> level_set = grid;
  g.signed_distance = [level_set](const Vec3& x) {
    const openvdb::Vec3R ijk =
        level_set->transform().worldToIndex(openvdb::Vec3R(x.x / kUnit, x.y / kUnit, x.z / kUnit));
    return kUnit * static_cast<double>(openvdb::tools::BoxSampler::sample(level_set->tree(), ijk));
  };
  return g;
}

}  // namespace gf
