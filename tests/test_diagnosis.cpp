// test_diagnosis.cpp: the pieces of `grainfrac diagnose` (tools/diagnosis/) against answers known
// in closed form, the similarity surrogate against direct runs at scaled parameters, and the
// command end to end on a small generated data set (contract keys, exit codes, resume).
#include <catch2/catch.hpp>

#include "scratch.hpp"
#include "tiny_scene.hpp"

#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

#include <nlohmann/json.hpp>

#include "scenes/scene_file.hpp"
#include "scenes/specimen_builder.hpp"
#include "tools/calibration/calibration_model.hpp"
#include "tools/calibration/calibration_targets.hpp"
#include "tools/calibration/measured_data.hpp"
#include "tools/diagnosis/candidate_fit.hpp"
#include "tools/diagnosis/discrepancies.hpp"
#include "tools/diagnosis/run_cache.hpp"
#include "tools/diagnosis/scene_keys.hpp"
#include "tools/diagnosis/simulations.hpp"
#include "tools/diagnosis/specimen_scenes.hpp"
#include "tools/lab/curve_similarity.hpp"
#include "tools/lab/least_squares.hpp"

namespace {

using namespace gf;
using namespace gf::diagnosis;

// A bilinear-then-falling curve: linear with modulus E from (eps0, 0) up to the peak at
// eps_p, then down with slope -E/2; rows every 1e-4.
LabCurve bilinear(double E, double eps0, double eps_p, double end) {
  LabCurve c;
  const auto rows = static_cast<int>(std::floor(end / 1e-4 + 1e-8));  // rows 0 ... end
  for (int i = 0; i <= rows; ++i) {
    const double e = i * 1e-4;
    c.strain.push_back(e);
    const double up = E * std::max(0.0, e - eps0), peak = E * (eps_p - eps0);
    c.stress.push_back(e <= eps_p ? up : peak - 0.5 * E * (e - eps_p));
    c.lateral.push_back(0.2 * e);
  }
  return c;
}

// The tiny paper grain without VTK or plots.
SceneDescription tiny_scene() {
  SceneDescription s = gf::test::tiny_paper_scene();
  s.output.vtk = s.output.plots = false;
  return s;
}

}  // namespace

TEST_CASE("curve features of a bilinear curve: modulus and toe and curvature and post-peak slope",
          "[unit][diagnosis]") {
  const CurveFeatures f = curve_features(bilinear(500e6, 0.002, 0.03, 0.05));
  REQUIRE(f.valid);
  // exact line inside the 20-50 % window: least squares returns it to rounding
  CHECK(f.modulus == Approx(500e6).epsilon(1e-9));
  CHECK(f.strain_at_peak == Approx(0.03).margin(1e-9));
  CHECK(f.toe == Approx(0.002 / 0.03).epsilon(1e-6));
  CHECK(f.curvature == Approx(0.0).margin(1e-6));  // linear right up to the peak
  REQUIRE(f.post_peak_slope);
  // the first row at or below 80 % of the peak lies within one row spacing (1e-4) of the
  // exact 80 % point; the secant from the peak to it is -E/2 exactly on this line
  CHECK(*f.post_peak_slope == Approx(-0.5).epsilon(1e-9));
  REQUIRE(f.poisson);
  CHECK(*f.poisson == Approx(0.2).epsilon(1e-9));
  CHECK_FALSE(f.crack_onset);  // no crack column
}

TEST_CASE("noise estimate: the sd of Gaussian noise on a smooth curve", "[unit][diagnosis]") {
  LabCurve c = bilinear(500e6, 0.0, 0.04, 0.05);
  for (size_t k = 0; k < c.strain.size(); ++k) c.stress[k] = 15e6 * std::sin(30.0 * c.strain[k]);  // smooth
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 0.1e6);
  for (double& s : c.stress) s += noise(rng);
  // 400 pre-peak rows: the estimate of an sd from ~400 residuals has a relative sd of about
  // 1/sqrt(2 x 400) = 3.5 %; 12 % is more than three of those
  CHECK(smooth_curve(c).noise == Approx(0.1e6).epsilon(0.12));
}

TEST_CASE("similarity map and seed mean and interpolation between simulated points", "[unit][diagnosis]") {
  const LabCurve c = bilinear(400e6, 0.0, 0.03, 0.05);
  const CurveFeatures f = curve_features(similar_curve(c, 1.5, 0.8));
  CHECK(f.modulus == Approx(1.5 * 400e6).epsilon(1e-9));              // modulus x a
  CHECK(f.peak == Approx(0.8 * 400e6 * 0.03).epsilon(1e-9));          // peak x s
  CHECK(f.strain_at_peak == Approx(0.03 * 0.8 / 1.5).epsilon(1e-9));  // strain at peak x s/a
  CHECK(*f.poisson == Approx(0.2).epsilon(1e-9));                     // nu unchanged
  // the mean of two curves that peak at different strains keeps a sharp peak at the mean
  // strain at peak (equal normalised strain), with the mean peak stress
  const LabCurve a = bilinear(400e6, 0.0, 0.02, 0.05), b = bilinear(400e6, 0.0, 0.04, 0.08);
  const CurveFeatures m = curve_features(seed_mean({a, b}));
  CHECK(m.strain_at_peak == Approx(0.03).epsilon(1e-6));
  CHECK(m.peak == Approx(0.5 * 400e6 * (0.02 + 0.04)).epsilon(1e-6));
  CHECK(m.curvature == Approx(0.0).margin(1e-6));
  const CurveFeatures w = curve_features(between(a, b, 0.25));
  CHECK(w.strain_at_peak == Approx(0.025).epsilon(1e-6));
  CHECK(curve_features(between(a, b, 0.0)).strain_at_peak == Approx(0.02).epsilon(1e-9));
  CHECK(seed_stress_spread({a, a}) == Approx(0.0).margin(1e-6));  // Pa, rounding of the resampling
  size_t rows = 0;
  CHECK(curve_rmse(a, a, &rows) == 0.0);
  CHECK(rows == a.strain.size());
}

TEST_CASE("least squares recovers the parameters of an exact model within its bounds", "[unit][diagnosis]") {
  FitProblem f;
  f.start = {0.0, 1.0};
  f.lower = {-5.0, 0.0};
  f.upper = {5.0, 1.5};  // the true 2.0 lies outside: the fit must stop at the bound
  f.step = {1e-6, 1e-6};
  f.residuals = [](const std::vector<double>& x, std::vector<double>& r) {
    r.clear();
    for (int k = 0; k < 20; ++k)
      r.push_back(x[0] * std::exp(-0.1 * k) + x[1] * 0.01 * k - (1.7 * std::exp(-0.1 * k) + 0.02 * k));
  };
  const FitResult r = least_squares(f);
  CHECK(r.x[1] == 1.5);
  f.upper[1] = 5.0;
  const FitResult free = least_squares(f);
  // a linear model: Gauss-Newton lands on the exact answer; forward differences of a linear
  // residual are exact up to rounding
  CHECK(free.x[0] == Approx(1.7).epsilon(1e-8));
  CHECK(free.x[1] == Approx(2.0).epsilon(1e-8));
  CHECK(free.cost < 1e-20);
}

TEST_CASE("the split honours every role the data set gives and splits only the tests without one",
          "[unit][diagnosis]") {
  using Folds = std::vector<std::vector<size_t>>;
  const Split free = make_split({"", "", ""});  // no roles: each test held out in turn
  CHECK(free.kind == "leave_one_out");
  CHECK(free.calibration == std::vector<size_t>{0, 1, 2});
  CHECK(free.validation.empty());
  CHECK(free.train == Folds{{1, 2}, {0, 2}, {0, 1}});
  CHECK(free.held_out == Folds{{0}, {1}, {2}});

  const Split pinned = make_split({"calibrate", "", ""});  // test 0 is in every fit, never held out
  CHECK(pinned.kind == "leave_one_out");
  CHECK(pinned.train == Folds{{0, 2}, {0, 1}});
  CHECK(pinned.held_out == Folds{{1}, {2}});

  const Split roles = make_split({"validate", "", "calibrate"});  // the test without a role calibrates
  CHECK(roles.kind == "roles");
  CHECK(roles.calibration == std::vector<size_t>{1, 2});
  CHECK(roles.validation == std::vector<size_t>{0});
  CHECK(roles.train == Folds{{1, 2}});
  CHECK(roles.held_out == Folds{{0}});

  for (const std::vector<std::string>& nothing_held_out :
       {std::vector<std::string>{"calibrate", "calibrate"}, std::vector<std::string>{""}}) {
    const Split none = make_split(nothing_held_out);
    CHECK(none.kind == "none");
    CHECK(none.calibration.size() == nothing_held_out.size());
    CHECK(none.train.empty());
    CHECK(none.held_out.empty());
  }
}

TEST_CASE("discrepancies: a trend beyond the noise is significant and noise alone is not",
          "[unit][diagnosis]") {
  std::vector<TestConditions> conditions;
  std::vector<FeatureComparison> tests;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> scatter(0.0, 0.01);
  for (int k = 0; k < 6; ++k) {
    TestConditions c;
    c.id = "t" + std::to_string(k);
    c.strain_rate = std::pow(10.0, k - 3);
    c.temperature_c = 20.0;
    c.height_to_width = 1.0 + 0.5 * (k % 2);
    conditions.push_back(c);
    FeatureComparison f;
    f.difference["peak_stress"] = 0.05 * (k - 2.5) + scatter(rng);  // 25 % over the 5 decades
    f.difference["modulus"] = scatter(rng);
    f.data_sd["peak_stress"] = f.data_sd["modulus"] = 0.01;
    f.seed_sd["peak_stress"] = f.seed_sd["modulus"] = 0.01;
    tests.push_back(f);
  }
  const std::vector<Discrepancy> d = analyse_discrepancies(tests, conditions, 2);
  const Discrepancy* rate = significant(d, "peak_stress", "platen_speed_m_s");
  REQUIRE(rate);
  CHECK(rate->size == Approx(0.25).margin(0.05));  // 5 decades x 0.05, scatter 0.01 per test
  CHECK(rate->text.find("rises with the loading rate") != std::string::npos);
  CHECK_FALSE(significant(d, "modulus", "platen_speed_m_s"));
  CHECK_FALSE(significant(d, "modulus", "height_to_width"));
  // threshold = sqrt(noise^2 + seed^2 (1 + 1/K)) with noise = seed = 0.01, K = 2
  CHECK(rate->threshold == Approx(0.01 * std::sqrt(2.5)).epsilon(1e-12));
}

TEST_CASE("discrepancies: tests at one strain rate up to rounding give no trend with the rate",
          "[unit][diagnosis]") {
  // A height series at one nominal rate 2v/H = 1 /s: the rates differ in their last bits only,
  // one rate for the identifiability rules, so no trend may be taken against the rate (its log10
  // is +-1e-16 and a slope against it is a division of noise by rounding).
  std::vector<TestConditions> conditions;
  std::vector<FeatureComparison> tests;
  for (int k = 0; k < 5; ++k) {
    TestConditions c;
    c.id = "t" + std::to_string(k);
    c.strain_rate = 2.0 * (0.5e-3 * (7.0 + k)) / ((7.0 + k) * 1e-3);
    c.strain_rate = k % 2 ? std::nextafter(c.strain_rate, 2.0) : c.strain_rate;
    c.height_to_width = 0.7 + 0.3 * k;
    conditions.push_back(c);
    FeatureComparison f;
    f.difference["peak_stress"] = 0.1 * k;
    f.data_sd["peak_stress"] = f.seed_sd["peak_stress"] = 0.01;
    tests.push_back(f);
  }
  const std::vector<Discrepancy> d = analyse_discrepancies(tests, conditions, 2);
  for (const Discrepancy& x : d) CHECK(x.varies_with != "platen_speed_m_s");
  CHECK(significant(d, "peak_stress", "height_to_width"));
}

TEST_CASE("the causes: identifiability from the conditions and scene keys checked by the parser",
          "[unit][diagnosis]") {
  DatasetConditions one;
  one.tests = one.curves = 3;
  one.strain_rates = one.temperatures = one.shapes = 1;
  DatasetConditions varied = one;
  varied.strain_rates = varied.temperatures = varied.shapes = 3;
  for (const auto& c : all_causes()) {
    INFO(c->name());
    if (c->name() == "none") continue;
    const bool needs_condition = c->name() == "rate_dependence" || c->name() == "temperature_dependence" ||
                                 c->name() == "platen_friction";
    CHECK(c->identifiable(one).yes == !needs_condition);
    CHECK(c->identifiable(varied).yes);
  }
  DatasetConditions summaries = varied;
  summaries.curves = 0;
  CHECK_FALSE(make_heterogeneity_cause()->identifiable(summaries).yes);
  CHECK_FALSE(make_seating_cause()->identifiable(summaries).yes);
  // platen friction is an existing key: written through the scene text and parsed back
  const SceneDescription s =
      with_scene_keys(tiny_scene(), make_platen_friction_cause()->scene_keys({0.3}, {}, {}, 1));
  CHECK(s.materials.wall.friction == 0.3);
  CHECK(write_scene(with_scene_keys(tiny_scene(), {})) == write_scene(tiny_scene()));
  CHECK_THROWS_AS(with_scene_keys(tiny_scene(), {{"extensions.no_such_law", "x", 1.0}}), SceneError);
  // A refused value names the keys set and the parser's key, never a line of the generated text.
  CHECK_THROWS_WITH(
      with_scene_keys(tiny_scene(), {{"platens", "friction", -1.0}}),
      Catch::StartsWith("(built-in paper-intact) with [platens] friction = -1: platens.friction: ") &&
          !Catch::Contains("generated"));
}

TEST_CASE("the heterogeneity cause's variance parameter: the Weibull modulus of a factor variance",
          "[unit][diagnosis]") {
  // Var(w) = Gamma(1 + 2/m) / Gamma(1 + 1/m)^2 - 1 for the mean-1 Weibull factor; the inversion
  // bisects to a relative width of 1e-12 in m, so 1e-9 leaves room for the gamma function's
  // rounding.
  for (double m : {1.5, 2.0, 4.0, 8.0, 50.0}) {
    const double g1 = std::tgamma(1.0 + 1.0 / m);
    CHECK(weibull_modulus_of_variance(std::tgamma(1.0 + 2.0 / m) / (g1 * g1) - 1.0) ==
          Approx(m).epsilon(1e-9));
  }
  // a grid point's scene keys name that modulus (m = 8: variance 0.0220133...)
  const SceneKeys keys = make_heterogeneity_cause()->scene_keys({0.022013327016718}, {}, {}, 3);
  REQUIRE(keys.size() == 2);
  CHECK(keys[0].value == Approx(8.0).epsilon(1e-9));
  CHECK(make_heterogeneity_cause()->scene_keys({0.0}, {}, {}, 3).empty());
}

TEST_CASE("run cache: a stored run is found by its key text and another key misses", "[unit][diagnosis]") {
  const auto dir = gf::test::scratch_root() / "grainfrac_test_run_cache";
  std::filesystem::remove_all(dir);
  RunCache cache(dir);
  SimulatedCurve run;
  run.curve = bilinear(400e6, 0.0, 0.03, 0.04);
  run.balls = 321;
  run.stop_reason = "post-peak stress fraction";
  cache.store("key one", run);
  const auto back = cache.load("key one");
  REQUIRE(back);
  CHECK(back->curve.stress == run.curve.stress);  // bit for bit (JSON doubles round-trip)
  CHECK(back->balls == 321);
  CHECK_FALSE(cache.load("key two"));
  CHECK(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator{}) == 1);
  std::filesystem::remove_all(dir);
}

TEST_CASE("similarity surrogate against direct runs at scaled moduli and strengths",
          "[diagnosis][simulator]") {
  const auto dir = gf::test::scratch_root() / "grainfrac_test_surrogate";
  std::filesystem::remove_all(dir);
  Simulator sim(RunCache(dir), 2);
  const SceneDescription scene = tiny_scene();
  const SceneDescription packing = packing_scene(scene, scene.grain, scene.packing.radius_min, 1);
  const MicroParameters base = micro_parameters_of(packing.materials);
  std::vector<SimulationRequest> runs = {{packing, packing}};
  // (a, s, bound on the RMSE over the peak). Measured on this 300-ball specimen (2026-12-17):
  //  * a = s: the displacement field is the same, only the dynamics differ (dt and the wave
  //    transit go as 1/sqrt(a)): 0.86 % here, 0.29 % at the paper scene's quasi-static
  //    loading (density scaling 100, 5.7e-3 m/s); bound 1.5 %;
  //  * s/a within 16 % of 1 (what a re-centred library leaves, diagnosis.hpp): the strains
  //    scale by s/a, contacts that were open close at other strains and the break sequence
  //    of so few balls departs: 0.9-1.4 % (0.75-2.0 % quasi-static); bound 3 %;
  //  * far from 1 (a = 1.6, s = 0.7 and a = 0.6, s = 1.3): 2.8-5.8 % (2.1-3.4 % quasi-static,
  //    peak up to 8.7 % off): the reason for the re-centring; bound 8 %.
  const std::vector<std::array<double, 3>> cases = {
      {1.1, 1.1, 0.015}, {1.1, 0.92, 0.03}, {0.92, 1.08, 0.03}, {1.6, 0.7, 0.08}, {0.6, 1.3, 0.08}};
  for (const auto& [a, s, bound] : cases)
    runs.push_back({packing, run_scene(packing, scaled_parameters(base, a, s))});
  const std::vector<SimulatedCurve> c = sim.run(runs, "surrogate test");
  CHECK(sim.specimens_packed() == 1);  // one packing serves every parameter set
  for (size_t k = 0; k < cases.size(); ++k) {
    const auto [a, s, bound] = cases[k];
    const LabCurve& direct = c[k + 1].curve;
    const double error = curve_rmse(similar_curve(c[0].curve, a, s), direct) / curve_features(direct).peak;
    INFO("a = " << a << ", s = " << s << ": surrogate RMSE " << 100.0 * error << " % of the peak");
    CHECK(error < bound);
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("extensions on a packed specimen are the extensions the specimen is built with",
          "[diagnosis][simulator]") {
  // The diagnosis packs each specimen once and gives every run its extensions afterwards
  // (apply_run_materials). Built with the run scene instead, the packing is the same (its
  // contacts pinned to the packing modulus) and the bonds take the scatter at installation:
  // the per-bond strengths must be the same bits (both are the packing strength x the same
  // draw, and the strength ratio of assign_micro_parameters is exactly 1), the stiffness law's
  // bond modulus (the bonds' stiffnesses follow from it) the same within rounding (E x k
  // against (E x k E) / E: 1e-12), and the kernels' rate law and seating closure the run
  // scene's.
  const SceneDescription packing =
      packing_scene(tiny_scene(), tiny_scene().grain, tiny_scene().packing.radius_min, 1);
  const SceneDescription run =
      with_scene_keys(packing, {{"extensions.heterogeneity", "weibull_modulus", 3.0},
                                {"extensions.heterogeneity", "seed", 7.0, true},
                                {"extensions.rate", "strength_log_slope", 0.05},
                                {"extensions.rate", "stiffness_log_slope", 0.02},
                                {"extensions.rate", "reference_strain_rate_per_s", 1.0},
                                {"extensions.rate", "nominal_strain_rate_per_s", 100.0},
                                {"extensions.seating", "closure_mm", 0.01}});
  World packed, built;
  build_specimen(packed, packing);
  apply_run_materials(packed, packing, run);
  SceneDescription built_scene = run;
  built_scene.extensions
      .seating = {};  // the toe acts on the platens during genesis too: left out of the build
  build_specimen(built, built_scene);
  REQUIRE(packed.bonds.size() == built.bonds.size());
  size_t scattered = 0;
  for (size_t b = 0; b < packed.bonds.size(); ++b) {
    CHECK(packed.bonds.tensile_strength[b] == built.bonds.tensile_strength[b]);
    CHECK(packed.bonds.cohesion[b] == built.bonds.cohesion[b]);
    scattered += packed.bonds.tensile_strength[b] != packing.materials.bond.tensile_strength;
  }
  CHECK(scattered == packed.bonds.size());
  CHECK(packed.materials.bond.modulus == Approx(built.materials.bond.modulus).epsilon(1e-12));
  CHECK(packed.materials.bond.rate.log_slope == 0.05);
  CHECK(packed.materials.bond.rate.rate_factor == built.materials.bond.rate.rate_factor);
  CHECK(packed.materials.wall.seating_closure == Approx(1e-5));
}

// ---- the command end to end ----

namespace {

int run_command(const std::string& args, const std::filesystem::path& log) {
  const std::string cmd = std::string(GRAINFRAC_BINARY) + " " + args + " > " + log.string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string text_of(const std::filesystem::path& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A control data set: tiny-scene DEM curves of two heights at two labelled platen speeds (the
// baseline is rate-independent), packings other than the diagnosis's, 1 % noise on the stress;
// the four tests labelled at `temperatures_c` (the baseline does not depend on them either).
void write_control_dataset(const std::filesystem::path& dir, const SceneDescription& scene,
                           const std::array<double, 4>& temperatures_c = {-40, -40, -40, -40}) {
  std::filesystem::create_directories(dir);
  Simulator sim(RunCache(dir / "generator-cache"), 2);
  std::vector<SimulationRequest> runs;
  const double heights[] = {3.42e-3, 5.0e-3};
  for (int k = 0; k < 4; ++k) {
    GrainSpec g = scene.grain;
    g.height = heights[k / 2];
    const SceneDescription p =
        packing_scene(scene, g, scene.packing.radius_min, 11 + static_cast<uint64_t>(k));
    runs.push_back({p, p});
  }
  const std::vector<SimulatedCurve> curves = sim.run(runs, "control data");
  std::ofstream toml(dir / "dataset.toml");
  toml << "[dataset]\nname = \"tiny-control\"\n";
  std::mt19937_64 rng(17);
  for (int k = 0; k < 4; ++k) {
    const std::string id = "t" + std::to_string(k + 1);
    const LabCurve& c = curves[static_cast<size_t>(k)].curve;
    std::normal_distribution<double> noise(0.0, 0.01 * curve_features(c).peak * 1e-6);
    std::ofstream csv(dir / (id + ".csv"));
    csv << "axial_strain,axial_stress_mpa\n";
    csv.precision(10);
    for (size_t i = 0; i < c.strain.size(); ++i)
      csv << c.strain[i] << ',' << c.stress[i] * 1e-6 + noise(rng) << '\n';
    toml << "\n[[test]]\nid = \"" << id << "\"\nkind = \"ucs\"\ncurve = \"" << id
         << ".csv\"\nplaten_speed_m_s = " << (k % 2 ? 5.7e-3 : 5.7e-4)
         << "\ntemperature_c = " << temperatures_c[static_cast<size_t>(k)]
         << "\n[test.specimen]\nshape = \"hex_prism\"\nheight_mm = " << heights[k / 2] * 1e3
         << "\nside_mm = " << scene.grain.side * 1e3 << "\n";
  }
  std::filesystem::remove_all(dir / "generator-cache");
}

}  // namespace

TEST_CASE("grainfrac diagnose: a malformed data set exits 2 and writes nothing", "[diagnosis][cli]") {
  const auto dir = gf::test::scratch_root() / "grainfrac_test_diagnose_bad";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "data");
  std::ofstream(dir / "data" / "dataset.toml")
      << "[dataset]\nname = \"bad\"\n\n[[test]]\nid = \"a\"\nkind = \"ucs\"\nplaten_speed = 1e-3\n";
  CHECK(run_command("diagnose " + (dir / "data").string() + " --out " + (dir / "out").string(),
                    dir / "log.txt") == 2);
  const std::string log = text_of(dir / "log.txt");
  INFO(log);
  CHECK(log.find("dataset.toml:7") != std::string::npos);  // the line of the misspelt key
  CHECK(log.find("unknown key 'platen_speed'") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir / "out"));  // nothing written
  CHECK(run_command("diagnose " + (dir / "missing").string() + " --out " + (dir / "out").string(),
                    dir / "log.txt") == 2);
  std::filesystem::remove_all(dir);
}

TEST_CASE("grainfrac diagnose: a small control end to end with its outputs and a resumed run",
          "[diagnosis][cli][e2e]") {
  const auto dir = gf::test::scratch_root() / "grainfrac_test_diagnose_control";
  std::filesystem::remove_all(dir);
  const SceneDescription scene = tiny_scene();
  write_control_dataset(dir / "data", scene);
  std::ofstream(dir / "tiny.toml") << write_scene(scene);
  const std::string args = "-t 2 diagnose " + (dir / "data").string() + " --out " + (dir / "out").string() +
                           " --scene " + (dir / "tiny.toml").string() + " --balls 250 --seeds 2";
  REQUIRE(run_command(args, dir / "log.txt") == 0);
  const nlohmann::json j = nlohmann::json::parse(text_of(dir / "out" / "diagnosis.json"));
  INFO(j.dump(1).substr(0, 3000));
  for (const char* key :
       {"dataset", "baseline", "discrepancies", "candidates", "cause", "extended", "gain", "split",
        "criterion", "noise", "seed_spread", "surrogate_error", "identifiability", "wall_time_s", "version"})
    CHECK(j.contains(key));
  for (const char* key : {"params", "fit_rmse_mpa", "heldout_rmse_mpa", "per_test"})
    CHECK(j["baseline"].contains(key));
  CHECK(j["baseline"]["per_test"].size() == 4);
  CHECK(j["candidates"].size() == 6);  // every cause of the vocabulary, tried or not
  CHECK(j["split"]["kind"] == "leave_one_out");
  CHECK(j["identifiability"]["temperature_dependence"]["identifiable"] == false);  // one temperature
  CHECK(j["identifiability"]["rate_dependence"]["identifiable"] == true);
  CHECK(j["cause"] == "none");  // a control: the baseline explains it within its noise
  CHECK(j["gain"]["relative"].get<double>() == 0.0);
  CHECK(std::filesystem::exists(dir / "out" / "report.md"));
  for (const char* ext : {".png", ".dat", ".gp"})
    CHECK(std::filesystem::exists(dir / "out" / "plots" / (std::string("test_t1") + ext)));
  // resumed: every simulation comes from the cache, the diagnosis is the same
  REQUIRE(run_command(args, dir / "log2.txt") == 0);
  const nlohmann::json again = nlohmann::json::parse(text_of(dir / "out" / "diagnosis.json"));
  CHECK(again["simulations"]["run"] == 0);
  CHECK(again["simulations"]["cached"] ==
        j["simulations"]["run"].get<size_t>() + j["simulations"]["cached"].get<size_t>());
  CHECK(again["candidates"] == j["candidates"]);
  CHECK(again["baseline"]["per_test"] == j["baseline"]["per_test"]);
  std::filesystem::remove_all(dir);
}

TEST_CASE("grainfrac diagnose: a cause whose scene keys are refused says which key and why",
          "[diagnosis][cli][e2e]") {
  // t4 at -265 C against the mean -96.25 C: the nominal Arrhenius shift (Ea = 100 kJ/mol) is
  // log10 a_T = (Ea / (R ln 10)) (1 / 8.15 K - 1 / 176.9 K) = 611, beyond the scene parser's
  // |log10 a_T| <= 300, so [extensions.temperature] is refused at t4 (and only there).
  // Before: only the first test's conditions were tried (t1 passed, and the direct runs of a
  // named temperature cause would have thrown at t4), and a refusal was reported as "the scene
  // keys of ... are not in this build" without the parser's reason.
  const auto dir = gf::test::scratch_root() / "grainfrac_test_diagnose_refused";
  std::filesystem::remove_all(dir);
  const SceneDescription scene = tiny_scene();
  write_control_dataset(dir / "data", scene, {-40, -40, -40, -265});
  std::ofstream(dir / "tiny.toml") << write_scene(scene);
  REQUIRE(run_command("-t 2 diagnose " + (dir / "data").string() + " --out " + (dir / "out").string() +
                          " --scene " + (dir / "tiny.toml").string() + " --balls 250 --seeds 2",
                      dir / "log.txt") == 0);
  const nlohmann::json j = nlohmann::json::parse(text_of(dir / "out" / "diagnosis.json"));
  nlohmann::json temperature;
  for (const auto& c : j["candidates"])
    if (c["cause"] == "temperature_dependence") temperature = c;
  INFO(temperature.dump(1));
  REQUIRE(temperature.is_object());
  CHECK(temperature["identifiable"] == true);
  CHECK(temperature["simulable"] == false);
  const std::string why = temperature["simulable_reason"].get<std::string>();
  CHECK_THAT(why, Catch::Contains("at test 't4'") &&
                      Catch::Contains("extensions.temperature.temperature_c") &&
                      Catch::Contains("expected a WLF shift |log10 a_T| <= 300"));
  // The scene file it names, with the keys set on it, and no line: the parsed text is generated,
  // so a line of it would point nowhere in tiny.toml (before: "tiny.toml:37: ...").
  CHECK_THAT(why, Catch::Contains("tiny.toml with [") && !Catch::Matches(".*\\.toml:[0-9].*"));
  for (const auto& c : j["candidates"])
    if (c["cause"] != "temperature_dependence") CHECK(c["simulable"] == true);
  std::string cell;  // the reason as report.md's table cell has it ('|' escaped)
  for (char c : why) cell += c == '|' ? std::string("\\|") : std::string(1, c);
  const std::string report = text_of(dir / "out" / "report.md");
  CHECK_THAT(report, Catch::Contains("the scene refuses the keys of " +
                                     temperature["extension"].get<std::string>() + " " + cell) &&
                         !Catch::Contains("in this build"));
  std::filesystem::remove_all(dir);
}
