// test_calibration.cpp: the calibration machinery against a synthetic model with a known answer
// (recovers the parameters that produced the targets; unreachable and impossible targets are
// reported as such, with few runs).
#include <catch2/catch.hpp>

#include "scratch.hpp"

#include <algorithm>
#include <cmath>

#include "synthetic_model.hpp"
#include "tools/calibration/calibration.hpp"

using namespace gf;
using namespace gf::test;

TEST_CASE("calibration recovers the parameters that produced the targets", "[unit][calibration]") {
  const MacroModel model = [](const MicroParameters& p, uint64_t seed) { return synthetic(p, seed); };
  const MicroParameters truth = with(paper_table3(), 600e6, 2.0, 14e6);
  CalibrationSettings s;
  s.young_tolerance = s.peak_tolerance = 1e-4;
  s.poisson_tolerance = 1e-4;
  const CalibrationResult r = calibrate(model, paper_table3(), targets_of(synthetic(truth, 1)), s);
  INFO(r.explanation);
  REQUIRE(r.status == CalibrationStatus::Converged);
  // residuals within 1e-4 and a well-conditioned model (sensitivities of order 1) put each
  // parameter within ~1e-3 relative; 1 % leaves room for the weak cross couplings
  CHECK(r.params.contact_modulus == Approx(600e6).epsilon(0.01));
  CHECK(r.params.contact_stiffness_ratio == Approx(2.0).epsilon(0.01));
  CHECK(r.params.tensile_strength == Approx(14e6).epsilon(0.01));
  CHECK(r.params.bond_modulus == r.params.contact_modulus);  // tied as in the start point
  CHECK(r.params.cohesion == r.params.tensile_strength);
  CHECK(r.params.friction == paper_table3().friction);  // not searched
  CHECK(r.iterations.size() <= 10);
  CHECK(r.best.worst <= 1.0);
}

TEST_CASE("calibration without a nu target keeps the stiffness ratio", "[unit][calibration]") {
  const MacroModel model = [](const MicroParameters& p, uint64_t seed) { return synthetic(p, seed); };
  const MicroParameters truth = with(paper_table3(), 300e6, 1.175, 20e6);
  const CalibrationResult r = calibrate(model, paper_table3(), targets_of(synthetic(truth, 1), false), {});
  REQUIRE(r.status == CalibrationStatus::Converged);
  CHECK(r.params.contact_stiffness_ratio == paper_table3().contact_stiffness_ratio);
  CHECK(r.simulated.young == Approx(synthetic(truth, 1).young).epsilon(0.005));
  CHECK(r.simulated.peak == Approx(synthetic(truth, 1).peak).epsilon(0.005));
}

TEST_CASE("an unreachable Poisson's ratio is reported with the reachable range", "[unit][calibration]") {
  int runs = 0;
  const MacroModel model = [&](const MicroParameters& p, uint64_t seed) {
    ++runs;
    return synthetic(p, seed);
  };
  CalibrationTargets t;
  t.young = 585.09e6;
  t.poisson = 0.45;
  t.peak = 15.10e6;
  CalibrationSettings s;
  s.max_evaluations = 30;
  const CalibrationResult r = calibrate(model, paper_table3(), t, s);
  INFO(r.explanation);
  CHECK(r.status == CalibrationStatus::Unreachable);
  CHECK(r.explanation.find("outside the range") != std::string::npos);
  // the range reported is the model's own nu at the two stiffness-ratio bounds
  REQUIRE(r.poisson_at_max_ratio);
  REQUIRE(r.poisson_at_min_ratio);
  const MicroParameters at_max =
      with(paper_table3(), r.best.params.contact_modulus, 10.0, r.best.params.tensile_strength);
  CHECK(*r.poisson_at_max_ratio == Approx(synthetic(at_max, 1).poisson).margin(0.01));
  CHECK(*r.poisson_at_min_ratio < 0.0);
  CHECK(runs < 15);  // stops at the bound, not at the run limit
}

TEST_CASE("physically impossible targets are refused without running the model", "[unit][calibration]") {
  int runs = 0;
  const MacroModel model = [&](const MicroParameters& p, uint64_t seed) {
    ++runs;
    return synthetic(p, seed);
  };
  CalibrationTargets t;
  t.young = -585e6;
  t.peak = 15e6;
  CalibrationResult r = calibrate(model, paper_table3(), t, {});
  CHECK(r.status == CalibrationStatus::Unreachable);
  CHECK(r.explanation.find("Young's modulus must be positive") != std::string::npos);
  t.young = 585e6;
  t.poisson = 0.5;
  r = calibrate(model, paper_table3(), t, {});
  CHECK(r.status == CalibrationStatus::Unreachable);
  CHECK(r.explanation.find("(-1, 0.5)") != std::string::npos);
  CHECK(runs == 0);
}

TEST_CASE("a second stage reuses the first stage's Jacobian", "[unit][calibration]") {
  const MacroModel small = [](const MicroParameters& p, uint64_t seed) { return synthetic(p, seed); };
  // the "full specimen" is 4 % stiffer and 3 % weaker at the same micro-parameters
  const MacroModel full = [](const MicroParameters& p, uint64_t seed) {
    MacroProperties m = synthetic(p, seed);
    m.young *= 1.04;
    m.peak *= 0.97;
    return m;
  };
  const CalibrationTargets t = targets_of(synthetic(with(paper_table3(), 500e6, 1.6, 12e6), 1));
  const CalibrationResult first = calibrate(small, paper_table3(), t, {});
  REQUIRE(first.status == CalibrationStatus::Converged);
  CalibrationSettings s2;
  s2.jacobian = first.jacobian;
  s2.first_evaluation = static_cast<int>(first.iterations.size()) + 1;
  s2.stage = "full specimen";
  const CalibrationResult second = calibrate(full, first.params, t, s2);
  REQUIRE(second.status == CalibrationStatus::Converged);
  CHECK(second.iterations.size() <= 4);  // start + a couple of secant steps
  CHECK(second.iterations.front().evaluation == s2.first_evaluation);
  CHECK(second.iterations.front().stage == "full specimen");
}

TEST_CASE("seed spread: mean and sample standard deviation", "[unit][calibration]") {
  const MacroModel model = [](const MicroParameters& p, uint64_t seed) { return synthetic(p, seed, 0.03); };
  const SeedSpread s = seed_spread(model, paper_table3(), {2, 3, 4});  // jitter -1/3, 0, +1/3 of 3 %
  const double e0 = synthetic(paper_table3(), 3).young;
  CHECK(s.runs.size() == 3);
  CHECK(s.mean.young == Approx(e0).epsilon(1e-12));
  CHECK(s.sd.young == Approx(0.01 * e0).epsilon(1e-9));
}

// ---- the simulator as the model (small specimen) ----

#include "tiny_scene.hpp"

using gf::test::tiny_paper_scene;

TEST_CASE("simulator: E doubles when every modulus and strength doubles at the same v/c",
          "[calibration][simulator]") {
  // Doubling every stiffness and strength and loading sqrt(2) times faster is a similarity of
  // the equations of motion: with the masses kept, the timestep (sqrt(m/k)) shrinks by sqrt(2),
  // so the platens travel the same distance per step, every position is the same at every step,
  // velocities are sqrt(2) and forces 2 times the original ones, and each bond breaks at the same
  // step (force and strength both doubled). Stresses, E among them, double and nu stays; the
  // platen speed over the wave speed, v/c, which sets the dynamic part of the measured slope, is
  // the same in both runs. Only rounding differs (dt/sqrt(2) and v sqrt(2) are not exact), and it
  // reaches the fit through the few bond breaks inside its 20-50 % window, whose order it may
  // change: a change of bits moves E by a few 1e-6 here (the density-scaling test, dt 10 times
  // apart, test_uniaxial.cpp). Bound 0.5 % on E, 0.005 on nu.
  // (The earlier form, the moduli alone doubled at the same platen speed, measured 1.964: c grows
  // by sqrt(2) while the strain at a given stress halves, so the dynamic part of the slope, of
  // order v/(c eps), is sqrt(2) times larger in the doubled run, about 2 % at this scene's mass
  // scaling of 1e3, and the unchanged strengths move the breaks inside the window.)
  const SceneDescription scene = tiny_paper_scene();
  SceneDescription faster = scene;
  faster.loading.platen_speed *= std::sqrt(2.0);
  const MacroModel model = packed_simulator_model(scene), model_faster = packed_simulator_model(faster);
  const MicroParameters p = paper_table3();
  MicroParameters doubled = p;
  doubled.contact_modulus *= 2.0;
  doubled.bond_modulus *= 2.0;
  doubled.platen_modulus *= 2.0;  // the platen contacts are in series with the specimen
  doubled.tensile_strength *= 2.0;
  doubled.cohesion *= 2.0;
  const MacroProperties a = model(p, 1), b = model_faster(doubled, 1);
  INFO("E " << a.young << " -> " << b.young << ", nu " << a.poisson << " -> " << b.poisson << ", peak "
            << a.peak << " -> " << b.peak);
  CHECK(b.young / a.young == Approx(2.0).epsilon(0.005));
  CHECK(b.poisson == Approx(a.poisson).margin(0.005));
  CHECK(b.peak / a.peak == Approx(2.0).epsilon(0.02));  // the peak is after many breaks: 2 %
}

namespace {

// The truth of the simulator cases, 530 MPa, kappa 1.6, 9 MPa. Default tolerances: 0.5 % on E
// and peak, 0.005 on nu. d nu / d ln kappa is about 0.1 here (runs 1-2 of the search), so nu
// pins kappa to ~5 %; E then pins the modulus and the peak the strength to ~1-2 % (the kappa
// error enters each with a weight below 0.3). Seen (2026-12-13): 0.2 %, 0.1 %, 0.6 % after 6
// runs.
void check_recovered_simulator_truth(const CalibrationResult& r) {
  CHECK(r.params.contact_modulus == Approx(530e6).epsilon(0.03));
  CHECK(r.params.contact_stiffness_ratio == Approx(1.6).epsilon(0.06));
  CHECK(r.params.tensile_strength == Approx(9.0e6).epsilon(0.03));
}

}  // namespace

TEST_CASE("simulator: calibration recovers the micro-parameters that produced the targets",
          "[calibration][simulator]") {
  const MacroModel model = packed_simulator_model(tiny_paper_scene());
  const MicroParameters truth = with(paper_table3(), 530e6, 1.6, 9.0e6);
  const CalibrationTargets t = targets_of(model(truth, 1));
  CalibrationSettings s;
  s.max_evaluations = 14;
  const CalibrationResult r = calibrate(model, paper_table3(), t, s);
  INFO(r.explanation);
  REQUIRE(r.status == CalibrationStatus::Converged);
  check_recovered_simulator_truth(r);
  CHECK(r.iterations.size() <= 10);
}

TEST_CASE("simulator: on a curve with 2 % noise the whole-curve target recovers the micro-parameters",
          "[calibration][simulator]") {
  const MacroModel model = packed_simulator_model(tiny_paper_scene());
  const MicroParameters truth = with(paper_table3(), 530e6, 1.6, 9.0e6);
  const MacroProperties exact = model(truth, 1);
  CalibrationSettings s;
  s.max_evaluations = 14;
  // the largest relative error of modulus, stiffness ratio and strength
  const auto worst_error = [](const CalibrationResult& r) {
    return std::max({std::abs(r.params.contact_modulus / 530e6 - 1.0),
                     std::abs(r.params.contact_stiffness_ratio / 1.6 - 1.0),
                     std::abs(r.params.tensile_strength / 9.0e6 - 1.0)});
  };
  double whole_sum = 0.0, features_sum = 0.0;
  for (uint64_t draw = 1; draw <= 3; ++draw) {
    INFO("noise draw " << draw);
    CalibrationTargets t = noisy_curve_targets(exact, 0.02, draw, s);
    INFO(t.fit_reason);
    REQUIRE(t.fit == CalibrationFit::WholeCurve);
    const CalibrationResult whole = calibrate(model, paper_table3(), t, s);
    INFO(whole.explanation);
    REQUIRE(whole.status == CalibrationStatus::Converged);
    // Seen (2026-12-18): worst errors 0.8, 1.2, 1.0 % (the modulus); the bound is twice the largest.
    CHECK(worst_error(whole) < 0.025);
    whole_sum += worst_error(whole);
    t.fit = CalibrationFit::Features;
    features_sum += worst_error(calibrate(model, paper_table3(), t, s));
  }
  // E and peak read off the noisy curves: worst errors 3.6, 7.2, 2.1 % (seen 2026-12-18)
  CHECK(whole_sum < 0.5 * features_sum);
}

// ---- targets files and the command line ----

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "tools/calibration/calibration_targets.hpp"
#include "tools/calibration/curve_target.hpp"
#include "tools/calibration/measured_data.hpp"

TEST_CASE("calibration targets: TOML, JSON and a measured data set give the same targets",
          "[unit][calibration]") {
  const std::filesystem::path dir = GRAINFRAC_SOURCE_DIR "/calibration";
  for (const auto& file : {dir / "paper_tab2.toml", dir / "paper_tab2.json", dir / "paper-tab2-dataset",
                           dir / "paper-tab2-dataset" / "dataset.toml"}) {
    INFO(file);
    const CalibrationTargets t = read_calibration_targets(file);
    CHECK(t.young == Approx(585.09e6));
    REQUIRE(t.poisson);
    CHECK(*t.poisson == Approx(0.181));
    CHECK(t.peak == Approx(15.10e6));
  }
}

TEST_CASE("calibration targets: a data set of curves alone gives E and nu and peak read off its curves",
          "[unit][calibration]") {
  const auto dir = gf::test::scratch_root() / "grainfrac_test_targets_curves";
  std::filesystem::create_directories(dir);
  // two linear curves to their peaks (E = 500 and 600 MPa, nu = 0.2 and 0.3, peaks 15 and 17
  // MPa), then falling: the 20-50 % least squares returns each line exactly
  const auto curve = [&](const char* name, double E, double nu, double peak) {
    std::ofstream out(dir / name);
    out << "axial_strain,axial_stress_mpa,lateral_strain\n";
    const double e_peak = peak / E;
    for (int k = 0; k <= 90; ++k) {  // row 60 is the peak
      const double e = e_peak * k / 60.0;
      out << e << ',' << (e <= e_peak ? E * e : peak - 0.5 * E * (e - e_peak)) << ',' << nu * e << '\n';
    }
  };
  curve("a.csv", 500.0, 0.2, 15.0);
  curve("b.csv", 600.0, 0.3, 17.0);
  std::ofstream(dir / "dataset.toml")
      << "[dataset]\nname = \"curves\"\n"
         "[[test]]\nid = \"a\"\nkind = \"ucs\"\ncurve = \"a.csv\"\nplaten_speed_m_s = 1e-3\ntemperature_c = "
         "20\n"
         "[test.specimen]\nshape = \"cylinder\"\nheight_mm = 20\ndiameter_mm = 10\n"
         "[[test]]\nid = \"b\"\nkind = \"ucs\"\ncurve = \"b.csv\"\nplaten_speed_m_s = 1e-3\ntemperature_c = "
         "20\n"
         "[test.specimen]\nshape = \"cylinder\"\nheight_mm = 20\ndiameter_mm = 10\n";
  const CalibrationTargets t = read_calibration_targets(dir);
  CHECK(t.young == Approx(550e6).epsilon(1e-6));  // the mean of the two tests
  REQUIRE(t.poisson);
  CHECK(*t.poisson == Approx(0.25).epsilon(1e-6));
  CHECK(t.peak == Approx(16e6).epsilon(1e-6));
  CHECK(t.source.find("a (curve)") != std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST_CASE("calibration targets: the whole curve needs a readable curve for every fitted test",
          "[unit][calibration]") {
  const auto dir = gf::test::scratch_root() / "grainfrac_test_targets_mixed";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream a(dir / "a.csv");
  a << "axial_strain,axial_stress_mpa\n";
  for (int k = 0; k <= 12; ++k) a << 0.005 * k << ',' << 2.5 * k << '\n';  // a line to 30 MPa
  a << "0.07,20\n";
  a.close();
  // a rise of 3 rows: 10 is the only one between 20 and 50 % of the peak, no modulus to read
  std::ofstream(dir / "short.csv") << "axial_strain,axial_stress_mpa\n0,0\n0.01,10\n0.02,30\n0.03,20\n";
  const std::string test = "kind = \"ucs\"\nplaten_speed_m_s = 1e-3\ntemperature_c = 20\n";
  const std::string specimen = "[test.specimen]\nshape = \"cylinder\"\nheight_mm = 20\ndiameter_mm = 10\n";
  const std::string summary = "[test.summary]\nmodulus_mpa = 500\npeak_mpa = 30\n";
  const auto data_set = [&](const std::string& second) {
    std::ofstream(dir / "dataset.toml")
        << "[dataset]\nname = \"mixed\"\n[[test]]\nid = \"a\"\ncurve = \"a.csv\"\n"
        << test << specimen << "[[test]]\nid = \"b\"\n"
        << second << test << specimen << summary;
    return read_calibration_targets(dir);
  };
  CalibrationTargets summary_only = data_set("");
  CHECK(summary_only.curves.empty());
  CHECK(summary_only.no_whole_curve == "test 'b' has no curve (a summary only)");
  CalibrationTargets forced = summary_only;
  choose_fit(summary_only, 0.01, 0.01);
  CHECK(summary_only.fit == CalibrationFit::Features);
  CHECK(summary_only.fit_reason == "test 'b' has no curve (a summary only)");
  forced.fit = CalibrationFit::WholeCurve;
  CHECK_THROWS_WITH(choose_fit(forced, 0.01, 0.01), Catch::Contains("test 'b' has no curve"));
  CalibrationTargets short_curve = data_set("curve = \"short.csv\"\n");
  REQUIRE(short_curve.curves.size() == 2);
  CHECK(!short_curve.curves[1].readable());
  short_curve.fit = CalibrationFit::WholeCurve;
  CHECK_THROWS_WITH(choose_fit(short_curve, 0.01, 0.01),
                    Catch::Contains("test 'b': its curve has no modulus and peak to match"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("calibration targets: tests of another specimen than the scene's grain are warned about",
          "[unit][calibration]") {
  const GrainSpec paper = paper_intact_scene().grain;  // solid hex prism, 11.4 x 5.7 mm
  const CalibrationTargets tab2 =
      read_calibration_targets(GRAINFRAC_SOURCE_DIR "/calibration/paper-tab2-dataset");
  CHECK(specimen_mismatch_warning(tab2, paper).empty());
  CHECK(
      specimen_mismatch_warning(read_calibration_targets(GRAINFRAC_SOURCE_DIR "/calibration/paper_tab2.toml"),
                                paper)
          .empty());  // numbers: no specimen to compare
  CalibrationTargets other = tab2;
  const auto prism = [](double height_mm, double side_mm, int holes) {
    return MeasuredSpecimen{"hex_prism", height_mm, side_mm, 0.0, holes, holes ? 0.8 : 0.0};
  };
  const auto cylinder_of = [](double height_mm, double diameter_mm) {
    return MeasuredSpecimen{"cylinder", height_mm, 0.0, diameter_mm, 0, 0.0};
  };
  other.specimens.emplace_back("tall", prism(22.8, 5.7, 0));
  other.specimens.emplace_back("cyl", cylinder_of(20.0, 10.0));
  other.specimens.emplace_back("holed", prism(11.4, 5.7, 7));
  const std::string w = specimen_mismatch_warning(other, paper);
  CHECK_THAT(w, Catch::StartsWith("test 'tall' (hex_prism, 22.8 x 5.7 mm) and 2 other fitted test(s) differ "
                                  "from the scene's grain (hex_prism, 11.4 x 5.7 mm)"));
  CHECK_THAT(w, Catch::Contains("grainfrac diagnose"));
  GrainSpec cylinder = paper;
  cylinder.shape = "cylinder";
  cylinder.height = 20e-3;
  cylinder.radius = 5e-3;
  CalibrationTargets cylinders = tab2;
  cylinders.specimens = {{"cyl", cylinder_of(20.05, 10.0)}};  // within 1 %
  CHECK(specimen_mismatch_warning(cylinders, cylinder).empty());
}

TEST_CASE("calibration targets: bad files are rejected with file and key", "[unit][calibration]") {
  const auto dir = gf::test::scratch_root() / "grainfrac_test_targets";
  std::filesystem::create_directories(dir);
  const auto rejected = [&](const char* name, const char* text, const char* fragment) {
    std::ofstream(dir / name) << text;
    try {
      read_calibration_targets(dir / name);
      FAIL("accepted " << name);
    } catch (const DataError& e) {
      INFO(e.what());
      CHECK(std::string(e.what()).find(fragment) != std::string::npos);
      CHECK(std::string(e.what()).find(name) != std::string::npos);
    }
  };
  rejected("a.toml", "[targets]\nmodulus_mpa = 585\npeak = 15\n", "unknown key 'peak'");
  rejected("b.toml", "[targets]\nmodulus_mpa = 585\n", "missing required key 'peak_mpa'");
  rejected("c.toml", "[targets]\nmodulus_mpa = \"585\"\npeak_mpa = 15\n", "expected a number");
  rejected("d.json", "{\"modulus_mpa\": 585, \"peak_mpa\": }", "JSON syntax");
  rejected("e.json", "{\"modulus_mpa\": 585, \"peak_mpa\": 15, \"nu\": 0.2}", "unknown key 'nu'");
  rejected("f.txt", "modulus 585", "expected a .toml or .json");
  std::filesystem::remove_all(dir);
}

TEST_CASE("grainfrac calibrate: bad and impossible targets exit with code 2", "[unit][calibration][cli]") {
  const auto dir = gf::test::scratch_root() / "grainfrac_test_calibrate_cli";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "negative.toml") << "[targets]\nmodulus_mpa = -585\npoisson = 0.18\npeak_mpa = 15\n";
  std::ofstream(dir / "typo.toml") << "[targets]\nmodulus_mpa = 585\npeak_mp = 15\n";
  const auto run = [&](const std::string& args) {
    const std::string cmd = std::string(GRAINFRAC_BINARY) + " calibrate " + args + " -o " +
                            (dir / "out").string() + " > " + (dir / "log.txt").string() + " 2>&1";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  CHECK(run((dir / "negative.toml").string()) == 2);  // explained without a single model run
  std::ifstream log(dir / "log.txt");
  const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  CHECK(text.find("Young's modulus must be positive") != std::string::npos);
  CHECK(run((dir / "typo.toml").string()) == 2);
  CHECK(run((dir / "missing.toml").string()) == 2);
  // the whole-curve target without curves: numbers, or a data set of summaries
  std::filesystem::remove_all(dir / "out");
  CHECK(run("--fit whole_curve " GRAINFRAC_SOURCE_DIR "/calibration/paper_tab2.toml") == 2);
  std::ifstream numbers_log(dir / "log.txt");
  CHECK(std::string((std::istreambuf_iterator<char>(numbers_log)), std::istreambuf_iterator<char>())
            .find("--fit whole_curve: the targets have no curves") != std::string::npos);
  CHECK(run("--fit whole_curve " GRAINFRAC_SOURCE_DIR "/calibration/paper-tab2-dataset") == 2);
  std::ifstream summary_log(dir / "log.txt");
  CHECK(std::string((std::istreambuf_iterator<char>(summary_log)), std::istreambuf_iterator<char>())
            .find("test 'lab' has no curve") != std::string::npos);
  CHECK(run("--fit bogus " GRAINFRAC_SOURCE_DIR "/calibration/paper_tab2.toml") == 2);
  CHECK(!std::filesystem::exists(dir / "out"));  // refused before anything is written
  std::filesystem::remove_all(dir);
}
