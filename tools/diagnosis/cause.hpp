// cause.hpp: a candidate cause of a discrepancy between data and the baseline model, as one
// module that gives the diagnosis four things:
//  (a) its identifiability rule: can the data set reveal it at all (the condition that
//      defines it must vary; shape features need curves);
//  (b) its signature: the significant discrepancy it produces (discrepancies.hpp), required
//      before it may be named;
//  (c) its parameters and how they act on the simulated response: either per-test modulus and
//      strength factors (a scaling cause: the rate and temperature laws at each test's nominal
//      rate), evaluated on the baseline curve through the similarity surrogate with no new
//      simulation, or one or two shape-changing parameters simulated on the product of their
//      grid axes in the response library and interpolated between them (a shape cause);
//  (d) the scene keys of a direct simulation of the extended model (scene_keys.hpp).
// The causes of the contract's vocabulary are listed by all_causes() (causes.cpp), one file
// each (cause_*.cpp). The baseline is `none`: no parameter, no key.
// What every extension must give the diagnosis: its keys parsed into the SceneDescription and
// emitted by write_scene (the cache key is the resolved scene text: a key left out of it would
// let runs with different parameters share a cache file), rejected by a parser that does not
// know them (the cause is then fitted through the surrogate only, or not simulated), and
// resolved into the materials by extended_materials (scenes/extension_laws.hpp), which
// simulations.cpp applies to its copy of the packed specimen.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "tools/diagnosis/conditions.hpp"
#include "tools/diagnosis/discrepancies.hpp"
#include "tools/diagnosis/scene_keys.hpp"

namespace gf::diagnosis {

// Data-set-wide values the laws are written about (the same for every fold).
struct References {
  double strain_rate = 1.0;     // rate0, 1/s: geometric mean of the tests' nominal rates
  double temperature_c = 20.0;  // Tref: the mean test temperature
  // The temperature shift: Arrhenius, written in the WLF form the extension reads
  // (arrhenius_shift in rate_law.hpp; why Arrhenius: cause_temperature.cpp).
  double wlf_c1 = 0.0, wlf_c2_k = 0.0;
  double simulated_platen_speed = 0.0;  // m/s, the base scene's
  double closure_mm = 0.0;              // largest seating closure of the grid (from the measured toes)
  // largest |ln(x / x0)| over the tests of the rate and of the WLF-reduced rate (law bounds)
  double rate_log_range = 0.0, reduced_rate_log_range = 0.0;
};

struct CauseParameter {
  std::string name, unit;  // as in diagnosis.json
  double start = 0.0, lower = 0.0, upper = 0.0, step = 1e-4;
};

struct Factors {
  double modulus = 1.0, strength = 1.0;
};

struct Verdict {
  bool yes = false;
  std::string reason;
};

class Cause {
 public:
  virtual ~Cause() = default;
  virtual std::string name() const = 0;
  virtual std::string extension() const = 0;  // the scene tables it drives, for the report
  virtual Verdict identifiable(const DatasetConditions& data) const = 0;
  virtual Verdict signature(const std::vector<Discrepancy>& found) const = 0;
  virtual std::vector<CauseParameter> parameters(const std::vector<Discrepancy>& found,
                                                 const References& r) const = 0;
  // shape cause: its parameters are simulated on the product of these axes (one per parameter,
  // ascending); a point whose first parameter is the first axis's first value is the baseline
  virtual bool shape_cause() const { return false; }
  virtual std::vector<std::vector<double>> grid(const References&) const { return {}; }
  // scaling cause: the factors on the moduli and strengths of one test
  virtual Factors factors(const std::vector<double>&, const TestConditions&, const References&) const {
    return {};
  }
  // The cause's parameters for a direct run whose modulus and strength factors (a, s) are those
  // of a library curve (at a = s = 1) through the similarity surrogate: strain_scale = s / a.
  // The similarity maps every displacement by s / a, so a parameter that is a length in a law
  // (the seating closure) scales by it; dimensionless ones do not change (the default).
  virtual std::vector<double> direct_parameters(const std::vector<double>& p, double /*strain_scale*/) const {
    return p;
  }
  virtual SceneKeys scene_keys(const std::vector<double>& p, const TestConditions& test, const References& r,
                               uint64_t seed) const = 0;
};

std::vector<std::unique_ptr<Cause>> all_causes();

// The points of a shape cause's grid (the product of its axes, the last parameter varying
// fastest) that are not the baseline's.
std::vector<std::vector<double>> grid_points(const Cause& c, const References& r);

// One file per cause (cause_*.cpp).
std::unique_ptr<Cause> make_no_cause();
std::unique_ptr<Cause> make_rate_cause();
std::unique_ptr<Cause> make_temperature_cause();
std::unique_ptr<Cause> make_platen_friction_cause();
std::unique_ptr<Cause> make_heterogeneity_cause();
// The Weibull modulus m whose mean-1 factor has the variance v (the heterogeneity cause's
// parameter; cause_heterogeneity.cpp).
double weibull_modulus_of_variance(double v);
std::unique_ptr<Cause> make_seating_cause();

}  // namespace gf::diagnosis
