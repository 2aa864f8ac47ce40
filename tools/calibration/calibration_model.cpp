// calibration_model.cpp: the simulator as a MacroModel (packed once per seed, parameters re-assigned).
#include "tools/calibration/calibration_model.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>

#include "kernels/systems.hpp"
#include "scenes/specimen_builder.hpp"
#include "tools/lab/compression_protocol.hpp"
#include "tools/lab/curve_features.hpp"
#include "tools/lab/elastic_fit.hpp"

namespace gf {

SceneDescription scaled_specimen(SceneDescription scene, double factor) {
  GrainSpec& g = scene.grain;
  g.height *= factor;
  g.side *= factor;
  g.radius *= factor;
  g.box_size *= factor;
  g.hole_diameter *= factor;
  g.hole_circle_radius *= factor;
  const auto scaled = [&](uint32_t n) {
    return std::max<uint32_t>(2, static_cast<uint32_t>(std::lround(factor * static_cast<double>(n))));
  };
  g.lattice_nx = scaled(g.lattice_nx);
  g.lattice_ny = scaled(g.lattice_ny);
  g.lattice_nz = scaled(g.lattice_nz);
  scene.name += "-small";
  return scene;
}

void assign_micro_parameters(World& w, const MicroParameters& from, const MicroParameters& to) {
  // kn ~ modulus (eqs. 1.1, 2.2), ks = kn / kappa; forces and moments follow their stiffness.
  // The bonds' stiffnesses are the material's (kernels/parallel_bond.hpp bond_stiffness), set
  // by apply_micro_parameters below, and so are their strengths unless they have their own
  // (ecs/bonds.hpp), which scale with the material's.
  const double contact_n = to.contact_modulus / from.contact_modulus;
  const double contact_s = contact_n * from.contact_stiffness_ratio / to.contact_stiffness_ratio;
  ContactTable& C = w.contacts;
  for (size_t c = 0; c < C.size(); ++c) {
    C.kn[c] *= contact_n;
    C.ks[c] *= contact_s;
    C.shear_force[c] *= contact_s;  // friction: the material's (contact_friction), set below
  }
  const double wall_n = to.platen_modulus / from.platen_modulus;
  WallContactTable& WC = w.wall_contacts;
  for (size_t c = 0; c < WC.kn.size(); ++c) {
    WC.kn[c] *= wall_n;
    WC.ks[c] *= wall_n;
    WC.shear_force[c] *= wall_n;
  }
  const double bond_n = to.bond_modulus / from.bond_modulus;
  const double bond_s = bond_n * from.bond_stiffness_ratio / to.bond_stiffness_ratio;
  const double tensile = to.tensile_strength / from.tensile_strength, cohesion = to.cohesion / from.cohesion;
  BondTable& B = w.bonds;
  if (own_strengths(B)) {
    for (double& s : B.tensile_strength) s *= tensile;
    for (double& s : B.cohesion) s *= cohesion;
  }
  for (size_t b = 0; b < B.size(); ++b) {
    B.normal_force[b] *= bond_n;
    B.shear_force[b] *= bond_s;
    B.twist_moment[b] *= bond_s;  // twist: ks J
    B.bend_moment[b] *= bond_n;   // bend: kn I
  }
  apply_micro_parameters(to, w.materials);
  w.neighbours.valid = false;
  w.clock.dt = estimate_timestep(w);
}

MacroModel packed_simulator_model(const SceneDescription& scene) {
  struct Packed {
    std::once_flag built;
    World world;
    Specimen specimen;
  };
  auto cache = std::make_shared<std::map<uint64_t, std::shared_ptr<Packed>>>();
  auto lock = std::make_shared<std::mutex>();
  const MicroParameters packed_with = micro_parameters_of(scene.materials);
  return [scene, cache, lock, packed_with](const MicroParameters& p, uint64_t seed) {
    std::shared_ptr<Packed> base;
    {
      std::lock_guard<std::mutex> guard(*lock);
      auto& slot = (*cache)[seed];
      if (!slot) slot = std::make_shared<Packed>();
      base = slot;
    }
    std::call_once(base->built, [&] {  // seeds pack concurrently, each once
      SceneDescription s = scene;
      s.packing.seed = seed;
      base->specimen = build_specimen(base->world, s);
    });
    World w = base->world;
    assign_micro_parameters(w, packed_with, p);
    const CompressionResult r = run_scene_compression(w, scene, base->specimen);  // as run_case runs it
    const ElasticFit fit = fit_elastic(r.history);
    LabCurve curve = lab_curve_of(r.history);  // the whole-curve target needs strain and stress only
    curve.lateral.clear();
    curve.cracks.clear();
    return MacroProperties{fit.young, fit.poisson, r.peak_stress, std::move(curve)};
  };
}

}  // namespace gf
