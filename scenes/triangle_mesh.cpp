// triangle_mesh.cpp: the STL (ascii, binary) and OBJ readers and the OBJ writer.
#include "scenes/triangle_mesh.hpp"

#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>

#include "scenes/input_file.hpp"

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
    for (size_t k = 0; k < 3; ++k) {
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
    if (word == "endsolid") {
      ended = true;
      continue;
    }
    if (word == "facet") {
      if (in_facet) fail(file, "'facet' inside a facet (missing 'endfacet')", lineno);
      in_facet = true;
      loop.clear();
    } else if (word == "outer" || word == "endloop") {
      if (!in_facet) fail(file, "'" + word + "' outside a facet", lineno);
    } else if (word == "vertex") {
      Vec3 v;
      if (!in_facet || !(ls >> v.x >> v.y >> v.z))
        fail(file, "expected 'vertex x y z' inside a facet", lineno);
      if (!finite(v)) fail(file, "non-finite vertex", lineno);
      loop.push_back(v);
    } else if (word == "endfacet") {
      if (!in_facet || loop.size() != 3)
        fail(file, "a facet needs exactly 3 vertices, found " + std::to_string(loop.size()), lineno);
      mesh.triangles.push_back({weld.add(loop[0]), weld.add(loop[1]), weld.add(loop[2])});
      in_facet = false;
    } else {
      fail(
          file,  // the word is not repeated: the file may be anything (a secret, a binary)
          "not an ascii STL keyword (expected solid, facet, outer loop, vertex, endloop, endfacet, endsolid)",
          lineno);
    }
  }
  if (in_facet) fail(file, "file ends inside a facet", lineno);
  return mesh;
}

// OBJ face corner "i", "i/t", "i//n" or "i/t/n"; negative indices count from the end.
uint32_t obj_index(const std::filesystem::path& file, const std::string& corner, size_t nverts,
                   size_t lineno) {
  const std::string head = corner.substr(0, corner.find('/'));
  long long i = 0;
  size_t used = 0;
  try {
    i = std::stoll(head, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != head.size())
    fail(file, "a face corner that is not an integer vertex index (expected i, i/t, i//n or i/t/n)", lineno);
  const long long idx = i > 0 ? i - 1 : static_cast<long long>(nverts) + i;
  if (i == 0 || idx < 0 || idx >= static_cast<long long>(nverts))
    fail(file,
         "face index " + std::to_string(i) + " out of range (" + std::to_string(nverts) + " vertices so far)",
         lineno);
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
      fail(file,  // the word is not repeated: the file may be anything (a secret, a binary)
           "not a supported OBJ statement (expected v, f, or vn/vt/o/g/s/usemtl/mtllib; points, lines, "
           "curves and surfaces are not read)",
           lineno);
    }
  }
  return mesh;
}

}  // namespace

TriangleMesh read_triangle_mesh(const std::filesystem::path& file) {
  std::string why;
  const std::optional<std::string> bytes =
      read_input_file(file, kMaxMeshInputBytes, "an STL or OBJ mesh file", why);
  if (!bytes) fail(file, "cannot open: " + why);
  return parse_triangle_mesh(*bytes, file);
}

TriangleMesh parse_triangle_mesh(const std::string& bytes, const std::filesystem::path& file) {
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

double mesh_volume(const TriangleMesh& mesh) {
  double six_v = 0.0;
  for (const auto& t : mesh.triangles)
    six_v += dot(mesh.vertices[t[0]], cross(mesh.vertices[t[1]], mesh.vertices[t[2]]));
  return six_v / 6.0;
}

}  // namespace gf
