// synthetic_model.hpp: a smooth stand-in for the simulator as a calibration model, with a known
// answer (the calibration tests recover the parameters that produced its targets), and the
// functions that set up its parameters and targets (numbers, or noisy measured curves).
#pragma once
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "ecs/materials.hpp"
#include "seeded_random.hpp"
#include "tools/calibration/calibration.hpp"
#include "tools/calibration/curve_target.hpp"

namespace gf::test {

// A smooth stand-in for the simulator with the same qualitative laws as a bonded packing:
// E proportional to the modulus and falling with the stiffness ratio, nu rising with the
// stiffness ratio towards a ceiling of ~0.26, the peak proportional to the bond strength with
// weak couplings to the ratio and the modulus. `noise` adds a seed-dependent relative offset.
inline MacroProperties synthetic(const MicroParameters& p, uint64_t seed, double noise = 0.0) {
  const double k = p.contact_stiffness_ratio;
  const double jitter = noise * (static_cast<double>(seed % 7) - 3.0) / 3.0;
  MacroProperties m;
  m.young = 1.38 * p.contact_modulus * (1.0 + 0.5 / k) / (1.0 + 0.5 / 1.175) * (1.0 + jitter);
  m.poisson = 0.02 + 0.28 * (k - 1.0) / (k + 1.5) + 0.01 * std::log(p.tensile_strength / 11.2e6);
  m.peak = 1.35 * p.tensile_strength * (1.0 + 0.05 * std::log(k)) *
           std::pow(p.contact_modulus / 424e6, 0.03) * (1.0 - jitter);
  return m;
}

inline MicroParameters paper_table3() {
  Materials m;  // defaults = paper Tab. 3
  return micro_parameters_of(m);
}

inline MicroParameters with(MicroParameters p, double modulus, double ratio, double strength) {
  p.contact_modulus = p.bond_modulus = p.platen_modulus = modulus;
  p.contact_stiffness_ratio = p.bond_stiffness_ratio = ratio;
  p.tensile_strength = p.cohesion = strength;
  return p;
}

inline CalibrationTargets targets_of(const MacroProperties& m, bool with_poisson = true) {
  CalibrationTargets t;
  t.young = m.young;
  t.peak = m.peak;
  if (with_poisson) t.poisson = m.poisson;
  return t;
}

// Targets from measured curves as the data-set reader makes them (the features averaged, the
// curves kept, the fit left automatic).
inline CalibrationTargets curve_targets(const std::vector<LabCurve>& curves, double poisson) {
  CalibrationTargets t;
  for (size_t k = 0; k < curves.size(); ++k) {
    t.curves.push_back(curve_target("t" + std::to_string(k), curves[k]));
    const CurveFeatures f = curve_features(curves[k]);
    t.young += f.modulus / static_cast<double>(curves.size());
    t.peak += f.peak / static_cast<double>(curves.size());
  }
  t.poisson = poisson;
  t.fit = CalibrationFit::Automatic;
  return t;
}

// The curve with Gaussian noise of standard deviation sd (Pa) on every stress, draw `seed`.
inline LabCurve noisy(LabCurve c, double sd, uint64_t seed) {
  SeededRandom random(seed);
  for (double& s : c.stress) s += sd * random.normal();
  return c;
}

// The targets of `exact`'s curve with noise of noise_of_peak x its peak (draw `draw`), the fit
// chosen with the settings' tolerances.
inline CalibrationTargets noisy_curve_targets(const MacroProperties& exact, double noise_of_peak,
                                              uint64_t draw, const CalibrationSettings& s) {
  CalibrationTargets t = curve_targets({noisy(exact.curve, noise_of_peak * exact.peak, draw)}, exact.poisson);
  choose_fit(t, s.young_tolerance, s.peak_tolerance);
  return t;
}

}  // namespace gf::test
