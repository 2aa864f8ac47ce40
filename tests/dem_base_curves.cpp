// dem_base_curves.cpp: DEM specimens for the generated data sets (see the header), and the
// process-wide cache of their curves.
#include "dem_base_curves.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <sstream>

#include "scenes/genesis.hpp"
#include "scenes/grain_shape.hpp"
#include "scenes/scene_file.hpp"
#include "scenes/specimen_builder.hpp"
#include "seeded_random.hpp"
#include "tools/lab/compression_protocol.hpp"

namespace gf::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

SceneDescription specimen_scene(const SceneDescription& base, const SpecimenGeometry& g, double radius_min,
                                uint64_t seed) {
  SceneDescription s = base;
  s.grain = g.grain();
  s.packing.radius_min = radius_min;
  s.packing.seed = seed;
  s.output.vtk = false;
  s.output.plots = false;
  return s;
}

CurveRows compressed_curve(const SceneDescription& scene, const BondScatter& scatter) {
  World world;
  const Specimen specimen = build_specimen(world, scene);
  scatter_bond_strengths(world, scatter);
  const CompressionResult r = run_scene_compression(world, scene, specimen);
  CurveRows c;
  c.axial_strain = {0.0};
  c.axial_stress_mpa = {0.0};
  c.lateral_strain = {0.0};
  c.cracks = {0.0};
  for (const HistoryRow& row : r.history) {
    c.axial_strain.push_back(row.axial_strain);
    c.axial_stress_mpa.push_back(row.axial_stress * 1e-6);
    c.lateral_strain.push_back(row.lateral_strain);
    c.cracks.push_back(static_cast<double>(row.tensile_breaks + row.shear_breaks));
  }
  return c;
}

}  // namespace

double SpecimenGeometry::width_mm() const {
  if (shape == "cylinder") return diameter_mm;
  return std::sqrt(4.0 * (1.5 * std::sqrt(3.0) * side_mm * side_mm) / kPi);  // hexagon area 3 sqrt(3)/2 s^2
}

GrainSpec SpecimenGeometry::grain() const {
  GrainSpec g;
  g.shape = shape;
  g.height = height_mm * 1e-3;
  g.side = side_mm * 1e-3;
  g.radius = 0.5 * diameter_mm * 1e-3;
  return g;
}

double CurveRows::peak_mpa() const {
  return *std::max_element(axial_stress_mpa.begin(), axial_stress_mpa.end());
}

double CurveRows::strain_at_peak() const {
  const auto at =
      std::max_element(axial_stress_mpa.begin(), axial_stress_mpa.end()) - axial_stress_mpa.begin();
  return axial_strain[static_cast<size_t>(at)];
}

double radius_min_for_balls(const SceneDescription& base, const std::vector<SpecimenGeometry>& specimens,
                            size_t balls) {
  std::vector<double> volumes;
  for (const SpecimenGeometry& g : specimens) volumes.push_back(make_grain_shape(g.grain()).volume);
  std::sort(volumes.begin(), volumes.end());
  const double median = volumes[volumes.size() / 2];
  // The count at fixed radius ratio and porosity goes as radius^-3 under either porosity rule.
  const double at_base = static_cast<double>(genesis_ball_count(base.packing, median));
  return base.packing.radius_min * std::cbrt(at_base / static_cast<double>(balls));
}

void scatter_bond_strengths(World& world, const BondScatter& scatter) {
  if (scatter.sigma_ln <= 0.0) return;
  SeededRandom random(scatter.seed);
  BondTable& b = world.bonds;
  give_own_strengths(b, world.materials.bond);
  const double s = scatter.sigma_ln;
  for (size_t k = 0; k < b.size(); ++k) {
    const double w = std::exp(s * random.normal() - 0.5 * s * s);
    b.tensile_strength[k] *= w;
    b.cohesion[k] *= w;
  }
}

CurveRows dem_base_curve(const SceneDescription& base, const SpecimenGeometry& geometry, double radius_min,
                         uint64_t packing_seed, const BondScatter& scatter) {
  static std::mutex lock;
  static std::map<std::string, CurveRows> cache;
  const SceneDescription scene = specimen_scene(base, geometry, radius_min, packing_seed);
  std::ostringstream key;
  key.precision(17);
  key << write_scene(scene) << "\nscatter " << scatter.sigma_ln << ' ' << scatter.seed;
  {
    std::lock_guard<std::mutex> guard(lock);
    if (auto hit = cache.find(key.str()); hit != cache.end()) return hit->second;
  }
  CurveRows c = compressed_curve(scene, scatter);
  std::lock_guard<std::mutex> guard(lock);
  return cache.emplace(key.str(), std::move(c)).first->second;
}

}  // namespace gf::test
