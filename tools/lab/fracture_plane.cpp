// fracture_plane.cpp: RANSAC + PCA plane fit to crack positions (method in the header).
#include "tools/lab/fracture_plane.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace gf {
namespace {

struct PointNormal {
  Vec3 point, normal;
};

double distance(const PointNormal& p, const Vec3& x) { return std::abs(dot(x - p.point, p.normal)); }

std::vector<size_t> band_of(const PointNormal& p, std::span<const CrackRecord> cracks, double h) {
  std::vector<size_t> band;
  for (size_t k = 0; k < cracks.size(); ++k)
    if (distance(p, cracks[k].position) <= h) band.push_back(k);
  return band;
}

// Centroid and principal axes (ascending variance) of the selected cracks.
struct Principal {
  Vec3 centroid, axis[3];
};

Principal principal_axes(std::span<const CrackRecord> cracks, const std::vector<size_t>& sel) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (size_t k : sel) c += Eigen::Vector3d(cracks[k].position.x, cracks[k].position.y, cracks[k].position.z);
  c /= static_cast<double>(sel.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (size_t k : sel) {
    const Eigen::Vector3d d =
        Eigen::Vector3d(cracks[k].position.x, cracks[k].position.y, cracks[k].position.z) - c;
    cov += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  Principal p;
  p.centroid = {c.x(), c.y(), c.z()};
  for (int a = 0; a < 3; ++a) {
    const Eigen::Vector3d v = eig.eigenvectors().col(a);
    p.axis[a] = {v.x(), v.y(), v.z()};
  }
  return p;
}

// Span between the 5 % and 95 % quantiles.
double quantile_span(std::vector<double> v) {
  if (v.size() < 2) return 0.0;
  std::sort(v.begin(), v.end());
  const auto at = [&](double q) {
    return v[static_cast<size_t>(std::lround(q * static_cast<double>(v.size() - 1)))];
  };
  return at(0.95) - at(0.05);
}

PointNormal best_ransac_plane(std::span<const CrackRecord> cracks, double h, const PlaneFitSettings& s) {
  std::mt19937_64 rng(s.seed);
  const size_t n = cracks.size();
  PointNormal best{};
  size_t best_count = 0;
  for (int t = 0; t < s.trials; ++t) {
    const size_t a = rng() % n, b = rng() % n, c = rng() % n;
    if (a == b || b == c || a == c) continue;
    const Vec3 ab = cracks[b].position - cracks[a].position, ac = cracks[c].position - cracks[a].position;
    const Vec3 nrm = cross(ab, ac);
    const double len = norm(nrm);
    if (len <= 1e-12 * norm2(ab) + 1e-300) continue;  // collinear triple
    const PointNormal trial{cracks[a].position, (1.0 / len) * nrm};
    size_t count = 0;
    for (const auto& cr : cracks) count += distance(trial, cr.position) <= h;
    if (count > best_count) {
      best_count = count;
      best = trial;
    }
  }
  return best;
}

}  // namespace

SpecimenFrame specimen_frame(std::span<const Vec3> ball_centres, const Vec3& axis) {
  SpecimenFrame f;
  f.axis = (1.0 / norm(axis)) * axis;
  if (ball_centres.empty()) return f;
  f.axial_min = f.axial_max = dot(ball_centres[0], f.axis);
  for (const auto& x : ball_centres) {
    const double z = dot(x, f.axis);
    f.axial_min = std::min(f.axial_min, z);
    f.axial_max = std::max(f.axial_max, z);
    f.centre += x;
  }
  f.centre *= 1.0 / static_cast<double>(ball_centres.size());
  return f;
}

FracturePlane fit_fracture_plane(std::span<const CrackRecord> cracks, std::span<const Vec3> ball_centres,
                                 const SpecimenFrame& frame, const PlaneFitSettings& s) {
  FracturePlane out;
  if (cracks.size() < 3 || ball_centres.empty()) return out;
  double h = s.band_half_width;
  if (h <= 0.0) {
    double mean_size = 0.0;
    for (const auto& c : cracks) mean_size += c.size;
    h = 3.0 * mean_size / static_cast<double>(cracks.size());
  }
  PointNormal plane = best_ransac_plane(cracks, h, s);
  if (norm2(plane.normal) == 0.0) return out;
  std::vector<size_t> band = band_of(plane, cracks, h);
  for (int r = 0; r < s.refinements && band.size() >= 3; ++r) {
    const Principal p = principal_axes(cracks, band);
    const PointNormal refined{p.centroid, p.axis[0]};
    std::vector<size_t> next = band_of(refined, cracks, h);
    if (next.size() < band.size()) break;  // refinement must not lose the band
    plane = refined;
    const bool same = next == band;
    band = std::move(next);
    if (same) break;
  }
  if (dot(plane.normal, frame.axis) < 0.0) plane.normal = -plane.normal;

  out.found = true;
  out.point = plane.point;
  out.normal = plane.normal;
  out.angle_to_axis_deg =
      std::asin(std::min(1.0, std::abs(dot(plane.normal, frame.axis)))) * 180.0 / std::numbers::pi;
  out.band_half_width = h;
  out.band_cracks = band.size();
  for (size_t k : band) (cracks[k].mode == BondState::Tensile ? out.band_tensile : out.band_shear)++;
  out.band_fraction = static_cast<double>(band.size()) / static_cast<double>(cracks.size());
  std::vector<Vec3> section;
  for (const auto& x : ball_centres)
    if (distance(plane, x) <= h) section.push_back(x);
  out.section_fraction = static_cast<double>(section.size()) / static_cast<double>(ball_centres.size());
  out.concentration = out.section_fraction > 0.0 ? out.band_fraction / out.section_fraction : 0.0;

  // dip direction: the axis projected on the plane, or the band's longest axis if horizontal
  Vec3 dip = frame.axis - dot(frame.axis, plane.normal) * plane.normal;
  if (norm(dip) < 0.05 && band.size() >= 3) dip = principal_axes(cracks, band).axis[2];
  dip = (1.0 / norm(dip)) * dip;
  std::vector<double> crack_axial, crack_dip, section_dip;
  for (size_t k : band) {
    crack_axial.push_back(dot(cracks[k].position, frame.axis));
    crack_dip.push_back(dot(cracks[k].position, dip));
  }
  for (const auto& x : section) section_dip.push_back(dot(x, dip));
  const double height = frame.height();
  out.axial_coverage = height > 0.0 ? quantile_span(crack_axial) / height : 0.0;
  const double section_span = quantile_span(section_dip);
  out.dip_coverage = section_span > 0.0 ? quantile_span(crack_dip) / section_span : 0.0;
  return out;
}

}  // namespace gf
