// calibration.hpp: find the micro-parameters that reproduce measured macro-properties (Young's
// modulus E, Poisson's ratio nu, peak strength), against any model function
//     MacroModel = MacroProperties(const MicroParameters&, uint64_t seed)
// (the simulator, calibration_model.hpp, or a synthetic model in the tests). Reused by diagnosis.
//
// Unknowns (log scale, so every parameter stays positive): x0 = ln M, the modulus factor
// applied to contact and bond modulus together (their ratio kept); x1 = ln kappa, the
// stiffness ratio of contact and bond (their ratio kept), searched only if nu is a target;
// x2 = ln S, the strength factor applied to bond tensile strength and cohesion (ratio kept).
// The platen (ball-wall) modulus follows the contact modulus (ratio kept): the platen contacts
// are in series with the specimen and the axial strain is measured between the platens, so E
// is proportional to the moduli only if they scale too. Friction and the bond radius
// multiplier stay as given.
// Residuals: r = (ln(E/E_t), nu - nu_t, ln(P/P_t)), each divided by its tolerance; with the
// whole measured curve as the target (CalibrationFit::WholeCurve, curve_target.hpp)
// r = (-ln a, nu - nu_t, -ln s), a and s the factors on moduli and strengths that make the
// simulated curve match the measured ones best.
//
// Search (paper section 1.3 scalings, then a secant least-squares method):
//  1. evaluate the start point;
//  2. scaling step, exact for the scalings: at fixed geometry and stiffness ratio E is
//     proportional to the moduli, and the peak to the bond strengths; in the same run kappa is
//     moved by a factor 1.25 towards the target nu (nu rises with kappa), which measures the
//     kappa column of the Jacobian. The prior Jacobian is d ln E/d ln M = 1, d ln P/d ln S = 1,
//     zero cross terms; the kappa column comes from that run;
//  3. Levenberg-Marquardt steps on the normalised residuals with Broyden's rank-one update of
//     the Jacobian after every run (one model run per iteration, no finite-difference runs);
//     steps limited to a factor 2 per parameter, kappa kept in [kappa_min, kappa_max].
//  Stops when every residual is within tolerance, or when a parameter sits at its bound with
//  its residual still pointing outward (the target is outside the reachable range: the other
//  bound is then run once to report the range), or after max_evaluations runs.
// Targets that no material has (E <= 0, peak <= 0, nu outside (-1, 0.5)) are refused without
// running the model.
#pragma once
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ecs/materials.hpp"
#include "tools/calibration/measured_data.hpp"
#include "tools/lab/curve_features.hpp"

namespace gf {

struct MicroParameters {
  double contact_modulus = 0.0, bond_modulus = 0.0;                  // E*, E_bar*, Pa
  double contact_stiffness_ratio = 0.0, bond_stiffness_ratio = 0.0;  // kappa*, kappa_bar*
  double tensile_strength = 0.0, cohesion = 0.0;                     // sigma_c, c_bar, Pa
  double friction = 0.0;                                             // ball-ball mu
  double platen_modulus = 0.0;                                       // ball-wall E*, Pa
};

MicroParameters micro_parameters_of(const Materials& m);
void apply_micro_parameters(const MicroParameters& p, Materials& m);

struct MacroProperties {
  double young = 0.0;  // Pa
  double poisson = 0.0;
  double peak = 0.0;  // Pa
  LabCurve curve;     // strain and stress (Pa) of the run; empty when the model gives none
};

using MacroModel = std::function<MacroProperties(const MicroParameters&, uint64_t seed)>;

// What the search matches: E and peak (with nu), or the whole measured curve (with nu) by the
// similarity factors of curve_target.hpp; Automatic is decided by choose_fit before a search.
enum class CalibrationFit { Automatic, Features, WholeCurve };
const char* to_string(CalibrationFit f);  // auto, features, whole_curve (the --fit names)
std::optional<CalibrationFit> calibration_fit_named(const std::string& name);

struct MeasuredCurveTarget {
  std::string id;
  LabCurve curve;                    // stress in Pa
  CurveFeatures features;            // read off it once (curve_features.hpp)
  bool has_summary = false;          // the test also gives its E and peak
  bool noise_known = false;          // enough rows for the noise estimate
  double noise = 0.0;                // Pa per row (curve_features.hpp)
  double peak_uncertainty = 0.0;     // relative: the bias of the largest noisy row (curve_target.hpp)
  double modulus_uncertainty = 0.0;  // relative: standard error of the 20-50 % slope / E
  // a modulus and a peak can be read off it, after a rise from its first row
  bool readable() const {
    return features.valid && features.peak > 0.0 && features.modulus > 0.0 &&
           features.strain_at_peak > curve.strain.front();
  }
};

struct CalibrationTargets {
  double young = 0.0;                 // Pa
  std::optional<double> poisson;      // absent: kappa is not searched
  double peak = 0.0;                  // Pa
  std::string source;                 // where the targets came from
  std::vector<std::string> warnings;  // values whose size suggests a unit mistake (file: key: why)
  CalibrationFit fit = CalibrationFit::Automatic;  // choose_fit (curve_target.hpp) decides
  std::string fit_reason;                          // why this fit (choose_fit)
  std::vector<MeasuredCurveTarget> curves;         // every fitted test's curve, or empty
  std::string no_whole_curve;                      // why `curves` is empty ("test 'a' has no curve")
  // the fitted tests' ids and specimens (measured data sets only), to compare with the scene's grain
  std::vector<std::pair<std::string, MeasuredSpecimen>> specimens;
};

struct CalibrationIteration {
  int evaluation = 0;       // 1-based run counter over all stages
  std::string stage, step;  // e.g. "small specimen", "scaling + kappa probe"
  uint64_t seed = 0;
  MicroParameters params;
  MacroProperties simulated;
  double young_error = 0.0;    // E/E_t - 1 (whole curve: 1/a - 1, and 1/s - 1 for the peak)
  double poisson_error = 0.0;  // nu - nu_t (0 when nu is no target)
  double peak_error = 0.0;     // P/P_t - 1
  double curve_rmse = 0.0;     // Pa, whole-curve fit only: stress RMSE of the best match
  double worst = 0.0;          // max |residual| / tolerance (<= 1: converged)
  double wall_s = 0.0;         // wall time of this run
};

struct CalibrationSettings {
  double young_tolerance = 0.005;    // relative
  double poisson_tolerance = 0.005;  // absolute
  double peak_tolerance = 0.005;     // relative
  int max_evaluations = 12;
  double min_stiffness_ratio = 0.5, max_stiffness_ratio = 10.0;
  uint64_t seed = 1;
  std::string stage = "calibration";
  int first_evaluation = 1;      // numbering continues across stages
  std::vector<double> jacobian;  // 9 values, row-major (ln E, nu, ln P) x (ln M, ln kappa,
                                 // ln S): a previous stage's; empty = scaling step first
  std::function<void(const CalibrationIteration&)> on_iteration;  // progress report
};

enum class CalibrationStatus { Converged, Unreachable, NotConverged };
const char* to_string(CalibrationStatus s);

struct CalibrationResult {
  CalibrationStatus status = CalibrationStatus::NotConverged;
  std::string explanation;    // what happened, in a sentence or two
  MicroParameters params;     // best point
  MacroProperties simulated;  // the model at the best point
  CalibrationIteration best;
  std::vector<CalibrationIteration> iterations;
  std::vector<double> jacobian;  // final secant Jacobian (same layout as the settings')
  // Poisson's ratio reached at the two stiffness-ratio bounds (when the search hit one)
  std::optional<double> poisson_at_min_ratio, poisson_at_max_ratio;
};

CalibrationResult calibrate(const MacroModel& model, const MicroParameters& start,
                            const CalibrationTargets& targets, const CalibrationSettings& settings);

// One Newton step with a calibration's secant Jacobian (CalibrationResult::jacobian) from
// parameters p, where the model gave `at`, towards the targets (ratios kept as in p). Used to
// correct the calibrated parameters by the mean over packing seeds.
MicroParameters secant_correction(const MicroParameters& p, const MacroProperties& at,
                                  const CalibrationTargets& t, const std::vector<double>& jacobian);

// Mean and sample standard deviation of the model over several packing seeds.
struct SeedSpread {
  std::vector<uint64_t> seeds;
  std::vector<MacroProperties> runs;
  MacroProperties mean, sd;
};
SeedSpread seed_spread(const MacroModel& model, const MicroParameters& p, const std::vector<uint64_t>& seeds);
// The same statistics from runs already made (runs[k] with seeds[k]).
SeedSpread spread_of(std::vector<uint64_t> seeds, std::vector<MacroProperties> runs);

}  // namespace gf
