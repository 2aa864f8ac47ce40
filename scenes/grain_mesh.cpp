// grain_mesh.cpp: sub-sector polygons, ear clipping and assembly of the rosette grain mesh.
#include "scenes/grain_mesh.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <stdexcept>
#include <tuple>

namespace gf {
namespace {

using std::numbers::pi;

struct Corner {
  double x, y;
  bool boundary;  // the edge from this corner to the next lies on the grain surface
};
using Polygon = std::vector<Corner>;

double cross2(const Corner& o, const Corner& a, const Corner& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// The sub-sector between 0 and 30 deg, counter-clockwise: central hole -> ray at 0 deg -> upper
// half of the outer hole -> ray to the corner -> half face (scalloped) -> ray at 30 deg -> back
// along the central hole.
Polygon sub_sector(const RosetteGrainSettings& s) {
  const double rh = 0.5 * s.hole_diameter, Rh = s.hole_circle_radius;
  const int hole_quarter = s.hole_segments / 12, hole_half = s.hole_segments / 2;
  const int half_face = s.scallop_depth > 0.0 ? s.face_segments / 2 : 1;  // flat face: one edge
  Polygon p;
  p.push_back({rh, 0.0, false});         // ray 0 deg, inner part
  for (int j = 0; j < hole_half; ++j) {  // outer hole, phi = pi .. 0
    const double phi = pi - pi * j / hole_half;
    p.push_back({Rh + rh * std::cos(phi), rh * std::sin(phi), true});
  }
  p.push_back({Rh + rh, 0.0, false});                                    // ray 0 deg, outer part
  const double c1x = s.side * 0.5, c1y = s.side * std::sqrt(3.0) / 2.0;  // corner at 60 deg
  const double nx = std::cos(pi / 6), ny = std::sin(pi / 6);             // face outward normal
  for (int j = 0; j < half_face; ++j) {                                  // corner .. mid-face
    const double t = 0.5 * j / half_face, dip = s.scallop_depth * std::sin(pi * t);
    p.push_back({s.side + t * (c1x - s.side) - dip * nx, t * c1y - dip * ny, true});
  }
  const double am = s.side * std::sqrt(3.0) / 2.0 - s.scallop_depth;  // mid-face on the 30 deg ray
  p.push_back({am * nx, am * ny, false});                             // ray 30 deg
  for (int j = 0; j < hole_quarter; ++j) {                            // central hole, 30 .. 0 deg
    const double a = pi / 6 - pi / 6 * j / hole_quarter;
    p.push_back({rh * std::cos(a), rh * std::sin(a), true});
  }
  return p;
}

// Ear clipping of a simple counter-clockwise polygon; returns corner-index triples.
std::vector<std::array<size_t, 3>> ear_clip(const Polygon& p) {
  std::vector<size_t> left(p.size());
  for (size_t k = 0; k < p.size(); ++k) left[k] = k;
  std::vector<std::array<size_t, 3>> tris;
  auto inside = [&](size_t a, size_t b, size_t c, size_t q) {
    return cross2(p[a], p[b], p[q]) >= 0 && cross2(p[b], p[c], p[q]) >= 0 && cross2(p[c], p[a], p[q]) >= 0;
  };
  while (left.size() > 3) {
    bool clipped = false;
    for (size_t k = 0; k < left.size() && !clipped; ++k) {
      const size_t a = left[(k + left.size() - 1) % left.size()], b = left[k],
                   c = left[(k + 1) % left.size()];
      if (cross2(p[a], p[b], p[c]) <= 0) continue;  // reflex or flat: not an ear
      bool empty = true;
      for (size_t q : left)
        if (q != a && q != b && q != c && inside(a, b, c, q)) {
          empty = false;
          break;
        }
      if (!empty) continue;
      tris.push_back({a, b, c});
      left.erase(left.begin() + static_cast<std::ptrdiff_t>(k));
      clipped = true;
    }
    if (!clipped) throw std::logic_error("rosette grain mesh: ear clipping found no ear");
  }
  tris.push_back({left[0], left[1], left[2]});
  return tris;
}

// Mirror in y (reverses the orientation, so the corner order is reversed too).
Polygon mirrored(const Polygon& p) {
  Polygon m;
  const size_t n = p.size();
  for (size_t k = 0; k < n; ++k) {
    const Corner& c = p[n - 1 - k];
    m.push_back({c.x, -c.y, p[(2 * n - 2 - k) % n].boundary});  // edge (k) = old edge (n-2-k)
  }
  return m;
}

Polygon rotated(const Polygon& p, double angle) {
  Polygon r;
  const double c = std::cos(angle), s = std::sin(angle);
  for (const Corner& q : p) r.push_back({c * q.x - s * q.y, s * q.x + c * q.y, q.boundary});
  return r;
}

struct MeshBuilder {
  TriangleMesh mesh;
  std::map<std::tuple<long long, long long, long long>, uint32_t> index;
  uint32_t vertex(double x, double y, double z) {  // weld on a 1e-7 mm grid
    const auto key = std::make_tuple(std::llround(x * 1e7), std::llround(y * 1e7), std::llround(z * 1e7));
    auto [it, fresh] = index.try_emplace(key, static_cast<uint32_t>(mesh.vertices.size()));
    if (fresh) mesh.vertices.push_back({x, y, z});
    return it->second;
  }
};

}  // namespace

TriangleMesh make_rosette_grain_mesh(const RosetteGrainSettings& s) {
  const double rh = 0.5 * s.hole_diameter, apothem = s.side * std::sqrt(3.0) / 2.0;
  if (!(s.side > 0 && s.height > 0 && rh > 0 && s.scallop_depth >= 0))
    throw std::invalid_argument(
        "rosette grain: side, height and hole diameter must be > 0, scallop depth >= 0");
  if (s.hole_segments < 12 || s.hole_segments % 12 || s.face_segments < 2 || s.face_segments % 2)
    throw std::invalid_argument("rosette grain: hole segments a multiple of 12, face segments even");
  if (s.hole_circle_radius - rh < rh)
    throw std::invalid_argument("rosette grain: outer holes overlap the central hole");
  if (rh >= s.hole_circle_radius * std::sin(pi / 6))
    throw std::invalid_argument("rosette grain: outer holes overlap each other");
  if (s.hole_circle_radius + rh >= apothem - s.scallop_depth)
    throw std::invalid_argument("rosette grain: outer holes reach the side faces");
  const Polygon base = sub_sector(s);
  MeshBuilder b;
  for (int k = 0; k < 6; ++k) {
    for (const Polygon& p : {rotated(base, k * pi / 3), rotated(mirrored(base), k * pi / 3)}) {
      for (const auto& t : ear_clip(p)) {
        const auto& A = p[t[0]];
        const auto& B = p[t[1]];
        const auto& C = p[t[2]];
        b.mesh.triangles.push_back(
            {b.vertex(A.x, A.y, s.height), b.vertex(B.x, B.y, s.height), b.vertex(C.x, C.y, s.height)});
        b.mesh.triangles.push_back(
            {b.vertex(A.x, A.y, 0.0), b.vertex(C.x, C.y, 0.0), b.vertex(B.x, B.y, 0.0)});
      }
      for (size_t e = 0; e < p.size(); ++e) {
        if (!p[e].boundary) continue;
        const Corner& P = p[e];
        const Corner& Q = p[(e + 1) % p.size()];
        const uint32_t p0 = b.vertex(P.x, P.y, 0.0), q0 = b.vertex(Q.x, Q.y, 0.0);
        const uint32_t p1 = b.vertex(P.x, P.y, s.height), q1 = b.vertex(Q.x, Q.y, s.height);
        b.mesh.triangles.push_back({p0, q0, q1});  // outward: (Q - P) x z points away from the solid
        b.mesh.triangles.push_back({p0, q1, p1});
      }
    }
  }
  return b.mesh;
}

std::string rosette_mesh_comment(const RosetteGrainSettings& s) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "seven-hole rosette grain, mm, written by `grainfrac mesh`: side %g height %g hole "
                "diameter %g on circle %g scallop depth %g",
                s.side, s.height, s.hole_diameter, s.hole_circle_radius, s.scallop_depth);
  return buf;
}

double rosette_section_area(const RosetteGrainSettings& s) {
  const double rh = 0.5 * s.hole_diameter;
  const double hexagon = 1.5 * std::sqrt(3.0) * s.side * s.side;
  const double scallop = s.scallop_depth * s.side * 2.0 / pi;  // integral of d sin(pi t) over a side
  return hexagon - 6.0 * scallop - 7.0 * pi * rh * rh;
}

}  // namespace gf
