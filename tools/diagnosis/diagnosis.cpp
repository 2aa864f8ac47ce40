// diagnosis.cpp: the stages of diagnosis.hpp.
#include "tools/diagnosis/diagnosis.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <limits>

#include "scenes/scene_file.hpp"
#include "scenes/specimen_builder.hpp"
#include "scenes/specimen_memory.hpp"
#include "tools/calibration/measured_data.hpp"
#include "tools/diagnosis/feature_comparison.hpp"
#include "tools/diagnosis/simulations.hpp"
#include "tools/diagnosis/specimen_scenes.hpp"
#include "tools/diagnosis/statistics.hpp"
#include "tools/diagnosis/stiffness_ratio.hpp"
#include "tools/diagnosis/test_inputs.hpp"
#include "tools/jobs/jobs.hpp"
#include "tools/lab/curve_similarity.hpp"

namespace gf::diagnosis {
namespace {

// The part of the held-out error a cause removes: errors that add in quadrature (a systematic
// discrepancy and the scatter no model removes) give before^2 = d^2 + e^2, after^2 = e^2 when
// the cause explains d, so d = sqrt(before^2 - after^2). Compared with the noise floor, it asks
// whether what was removed is larger than the scatter, where before - after would be biased
// against effects of the scatter's size (before - after < d whenever e > 0).
double explained_error(double before, double after) {
  return std::sqrt(std::max(0.0, before * before - after * after));
}

// printf-style progress on stdout, checked as such by the compiler (the format attribute); rank 0
// alone under MPI: every rank runs the same steps.
__attribute__((format(printf, 1, 2))) void say(const char* format, ...) {
  if (rank_place().rank != 0) return;
  std::va_list args;
  va_start(args, format);
  std::vprintf(format, args);
  va_end(args);
  std::fflush(stdout);
}

// ---- scenes of the runs ----

// A test's specimen scene passes the scene checks and fits this machine's memory (a data set may
// name a specimen far larger, or far smaller, than the median one that sets the ball size);
// refused with the test named before anything runs.
void check_specimen_scene(const MeasuredDataset& data, const MeasuredTest& t, const SceneDescription& scene) {
  std::string why;
  try {
    check_scene(scene);
    why = judge_specimen_memory(scene).refusal;
  } catch (const SceneError& e) {
    why = e.what();
  }
  if (!why.empty())
    throw DataError(data.toml_file.string() + ":" + std::to_string(t.line) + ": [[test]] '" + t.id +
                    "': its specimen cannot be simulated: " + why);
}

struct Specimens {
  std::vector<std::string> geometries;                 // distinct, in order of first test
  std::vector<std::vector<SceneDescription>> packing;  // [geometry][seed]
  std::string median;                                  // geometry of the median specimen
  const TestConditions* conditions_of(const std::string& g, const std::vector<TestInput>& tests) const {
    for (const auto& t : tests)
      if (t.conditions.geometry == g) return &t.conditions;
    return nullptr;
  }
  size_t index(const std::string& g) const {
    return static_cast<size_t>(std::find(geometries.begin(), geometries.end(), g) - geometries.begin());
  }
};

}  // namespace

DiagnosisResult diagnose(const DiagnosisOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  DiagnosisResult R;
  R.version = GRAINFRAC_VERSION;
  R.min_gain = o.min_gain;
  R.balls_target = o.balls;
  R.seeds = o.seeds;
  // 1. input (throws before anything is written)
  const MeasuredDataset data = read_measured_dataset(o.dataset);
  SceneDescription base = o.scene.empty() ? paper_intact_scene() : load_scene_file(o.scene);
  if (!base.joints.empty())
    throw SceneError(base.source_file +
                     ": diagnose the intact material: the base scene has [[joint]] defects");
  for (const MeasuredTest& t : data.tests)
    for (std::string& w : unit_warnings(data, t)) R.warnings.push_back(std::move(w));
  R.dataset = data.name;
  R.dataset_folder = data.folder.string();
  R.base_scene = base.source_file;
  std::vector<TestInput> tests = test_inputs(data);
  std::vector<TestConditions> conditions;
  std::vector<std::string> roles;
  for (size_t k = 0; k < tests.size(); ++k) {
    conditions.push_back(tests[k].conditions);
    roles.push_back(data.tests[k].role);
  }
  const DatasetConditions dc = dataset_conditions(data, conditions);
  R.references = references_of(tests, base);
  const References& refs = R.references;
  require_a_test_to_fit(data);
  R.split = make_split(roles);
  say("grainfrac diagnose: data set '%s', %zu tests (%zu curves); split: %s\n", data.name.c_str(),
      tests.size(), dc.curves, R.split.kind.c_str());

  // 2. specimens
  Specimens sp;
  std::vector<GrainSpec> grains;
  for (size_t k = 0; k < tests.size(); ++k) {
    grains.push_back(grain_of(data.tests[k].specimen));
    if (std::find(sp.geometries.begin(), sp.geometries.end(), conditions[k].geometry) == sp.geometries.end())
      sp.geometries.push_back(conditions[k].geometry);
  }
  R.radius_min = radius_for_balls(base, grains, o.balls);
  {
    std::vector<std::pair<double, std::string>> by_volume;
    for (size_t k = 0; k < tests.size(); ++k) {
      const GrainShape s = scene_grain_shape(grains[k]);
      by_volume.push_back({s.vessel_area * s.height(), conditions[k].geometry});
    }
    std::sort(by_volume.begin(), by_volume.end());
    sp.median = by_volume[(by_volume.size() - 1) / 2].second;
  }
  for (const auto& g : sp.geometries) {
    size_t first = 0;
    while (conditions[first].geometry != g) ++first;
    std::vector<SceneDescription> seeds;
    for (int k = 0; k < o.seeds; ++k)
      seeds.push_back(
          packing_scene(base, grains[first], R.radius_min, base.packing.seed + static_cast<uint64_t>(k)));
    check_specimen_scene(data, data.tests[first], seeds.front());
    const SceneDescription& scene = seeds.front();
    const double radius_max = scene.packing.radius_min * scene.packing.radius_ratio;
    const GrainShape shape = scene_grain_shape(scene.grain);
    if (const std::string why = unresolved_perforations(shape, radius_max); !why.empty()) {
      const double scale = 2.0 * radius_max / shape.thinnest_perforation;  // Rmax now / Rmax that fits
      R.warnings.push_back(
          "test '" + data.tests[first].id + "': grain: " + why + " (about --balls " +
          std::to_string(static_cast<long long>(std::ceil(o.balls * scale * scale * scale))) + ")");
    }
    sp.packing.push_back(seeds);
  }
  if (o.seeds == 1)
    R.warnings.push_back(
        "one packing seed: the seed spread is unknown and counted as 0, so the discrepancy thresholds "
        "and the noise floor allow for measurement noise only; use --seeds 2 or more");
  if (R.split.kind == "none")
    R.warnings.push_back(tests.size() == 1
                             ? "one test: nothing is held out, so no cause can be named"
                             : "every test has role = \"calibrate\": nothing is held out, so no "
                               "cause can be named (a test without a role is held out in turn)");
  Simulator sim(RunCache(o.out / "cache"), o.jobs);
  say("specimens: %zu geometries x %d seeds, Rmin = %.4g mm for about %zu balls in the median one\n",
      sp.geometries.size(), o.seeds, R.radius_min * 1e3, o.balls);

  // 3. stiffness ratio
  MicroParameters micro = micro_parameters_of(base.materials);
  const SceneDescription& median_packing = sp.packing[sp.index(sp.median)][0];
  if (std::any_of(tests.begin(), tests.end(), [](const TestInput& t) { return t.poisson.has_value(); })) {
    R.stiffness_ratio = stiffness_ratio_probes(tests, R.split, median_packing, micro, sim);
    const double f = R.stiffness_ratio.ratio / micro.contact_stiffness_ratio;
    micro.contact_stiffness_ratio *= f;
    micro.bond_stiffness_ratio *= f;
  } else {
    R.stiffness_ratio.reason = "no lateral strain in the data: the base scene's stiffness ratio kept";
    R.stiffness_ratio.ratio = R.stiffness_ratio.base_ratio = micro.contact_stiffness_ratio;
  }

  // 4. baseline library, re-centred once at the fitted factors when they change the strain
  //    scale s/a by more than 5 % (the surrogate is exact for a = s and drifts with s/a as
  //    contacts close that were open, tests/test_diagnosis.cpp); the rate-mapping check
  const auto all_causes_list = all_causes();
  const Cause* none = all_causes_list.front().get();
  ResponseLibrary library;
  const CandidateModel baseline_model{none, {}, &library, &refs};
  std::vector<SimulationRequest> requests;
  for (int pass = 0; pass < 2; ++pass) {
    requests.clear();
    for (size_t g = 0; g < sp.geometries.size(); ++g)
      for (const auto& p : sp.packing[g]) requests.push_back({p, run_scene(p, micro)});
    const std::vector<SimulatedCurve> runs =
        sim.run(requests, pass == 0 ? "baseline library" : "baseline library, re-centred");
    library = ResponseLibrary{};
    for (size_t g = 0; g < sp.geometries.size(); ++g) {
      std::vector<LabCurve> seeds;
      for (int k = 0; k < o.seeds; ++k)
        seeds.push_back(runs[g * static_cast<size_t>(o.seeds) + static_cast<size_t>(k)].curve);
      library.add(sp.geometries[g], "none", {0.0}, seeds);
    }
    if (pass == 1) break;
    const std::vector<double> th = fit_candidate(baseline_model, tests, R.split.calibration);
    if (std::abs(th[1] - th[0]) <= std::log(1.05)) break;
    micro = scaled_parameters(micro, std::exp(th[0]), std::exp(th[1]));
    R.centre_modulus = std::exp(th[0]);
    R.centre_strength = std::exp(th[1]);
  }
  {
    const size_t median_run = sp.index(sp.median) * static_cast<size_t>(o.seeds);
    SimulationRequest slow = requests[median_run];
    slow.run.loading.platen_speed *= 0.5;
    const LabCurve slow_curve = sim.run({slow}, "rate-mapping check").front().curve;
    R.rate_mapping_error = curve_rmse(library.seeds(sp.median)[0], slow_curve);
    R.rate_mapping_error_relative = R.rate_mapping_error / curve_features(slow_curve).peak;
  }
  R.tests.resize(tests.size());
  say("baseline: fitting the modulus and strength factors\n");
  R.baseline.cause = "none";
  R.baseline.extension = none->extension();
  R.baseline.identifiable = R.baseline.signature = {true, ""};
  R.baseline.simulable = R.baseline.fitted = true;
  R.baseline.score = score_candidate(baseline_model, tests, R.split, o.seeds);
  const std::vector<double>& theta_b = R.baseline.score.theta;
  R.baseline_params = scaled_parameters(micro, std::exp(theta_b[0]), std::exp(theta_b[1]));

  // 5. discrepancies, noise, seed spread
  std::vector<FeatureComparison> comparisons;
  std::vector<double> noises, spreads;
  for (size_t k = 0; k < tests.size(); ++k) {
    TestReport& t = R.tests[k];
    t.id = data.tests[k].id;
    t.input = tests[k];
    comparisons.push_back(compare_features(tests[k], baseline_model, theta_b, o.seeds, k));
    t.features = comparisons.back();
    if (tests[k].curve) {
      t.noise = smooth_curve(*tests[k].curve).noise;
      noises.push_back(t.noise);
    }
  }
  for (const auto& g : sp.geometries) {
    std::vector<LabCurve> seeds;
    for (const auto& c : library.seeds(g))
      seeds.push_back(similar_curve(c, std::exp(theta_b[0]), std::exp(theta_b[1])));
    spreads.push_back(seed_stress_spread(seeds));
  }
  R.noise = rms(noises);
  R.seed_spread = rms(spreads);
  // Every prediction (baseline or extended) is the mean of K packings, so its packing scatter
  // is the seed spread / sqrt(K); the measurement noise is in every measured point.
  R.noise_floor = std::hypot(R.noise, R.seed_spread / std::sqrt(static_cast<double>(o.seeds)));
  R.discrepancies = analyse_discrepancies(comparisons, conditions, o.seeds);

  // 6. candidates
  std::vector<const Cause*> to_grid;
  for (const auto& c : all_causes_list) {
    if (c.get() == none) continue;
    CandidateReport r;
    r.cause = c->name();
    r.extension = c->extension();
    r.identifiable = c->identifiable(dc);
    r.signature = c->signature(R.discrepancies);
    r.parameters = c->parameters(R.discrepancies, refs);
    // The keys at the parameters' upper bounds, at every test's conditions as the direct runs set
    // them: the parser's message names the key and what was expected (e.g. a temperature whose
    // WLF shift is beyond |log10 a_T| <= 300).
    std::vector<double> upper;
    for (const auto& q : r.parameters) upper.push_back(q.upper);
    for (size_t k = 0; k < tests.size() && r.simulable_reason.empty(); ++k) {
      try {
        with_scene_keys(requests.front().run, c->scene_keys(upper, conditions[k], refs, 1));
      } catch (const SceneError& e) {
        r.simulable_reason = "at test '" + data.tests[k].id + "': " + e.what();
      }
    }
    r.simulable = r.simulable_reason.empty();
    if (!r.identifiable.yes)
      r.reason = "not identifiable: " + r.identifiable.reason;
    else if (c->shape_cause() && !r.simulable)
      r.reason = "not simulated: the scene refuses the keys of " + r.extension + " " + r.simulable_reason;
    else if (c->shape_cause() && !r.signature.yes)
      r.reason = "not simulated: its signature is not in the data (" + r.signature.reason + ")";
    if (r.reason.empty() && c->shape_cause()) to_grid.push_back(c.get());
    R.candidates.push_back(r);
  }
  if (!to_grid.empty()) {
    std::vector<SimulationRequest> grid_runs;
    std::vector<std::tuple<const Cause*, size_t, std::vector<double>>> index;  // cause, geometry, point
    for (const Cause* c : to_grid)
      for (size_t g = 0; g < sp.geometries.size(); ++g)
        for (const std::vector<double>& v : grid_points(*c, refs)) {
          index.push_back({c, g, v});
          for (int k = 0; k < o.seeds; ++k) {
            const SceneDescription& p = sp.packing[g][static_cast<size_t>(k)];
            grid_runs.push_back(
                {p, with_scene_keys(
                        run_scene(p, micro),
                        c->scene_keys(v, *sp.conditions_of(sp.geometries[g], tests), refs, p.packing.seed))});
          }
        }
    const std::vector<SimulatedCurve> runs = sim.run(grid_runs, "shape-cause grids");
    for (const Cause* c : to_grid) {
      const auto axes = c->grid(refs);
      for (const auto& g : sp.geometries)
        for (double second : axes.size() == 2 ? axes[1] : std::vector<double>{0.0}) {
          std::vector<double> baseline_point = {axes[0].front()};
          if (axes.size() == 2) baseline_point.push_back(second);
          library.add(g, c->name(), baseline_point, library.seeds(g));
        }
    }
    for (size_t n = 0; n < index.size(); ++n) {
      std::vector<LabCurve> seeds;
      for (int k = 0; k < o.seeds; ++k)
        seeds.push_back(runs[n * static_cast<size_t>(o.seeds) + static_cast<size_t>(k)].curve);
      library.add(sp.geometries[std::get<1>(index[n])], std::get<0>(index[n])->name(), std::get<2>(index[n]),
                  seeds);
    }
  }
  say("candidates: fitting and scoring on the held-out tests\n");
  for (size_t n = 0; n < R.candidates.size(); ++n) {
    CandidateReport& r = R.candidates[n];
    const Cause* c = all_causes_list[n + 1].get();
    if (!r.reason.empty()) {
      r.score = R.baseline.score;
      continue;
    }
    r.fitted = true;
    r.score = score_candidate({c, r.parameters, &library, &refs}, tests, R.split, o.seeds);
    r.gain = 1.0 - r.score.heldout_rmse / R.baseline.score.heldout_rmse;
  }
  R.candidates.insert(R.candidates.begin(), R.baseline);  // best score first; causes not fitted last
  std::stable_sort(R.candidates.begin(), R.candidates.end(),
                   [](const CandidateReport& a, const CandidateReport& b) {
                     return a.fitted != b.fitted ? a.fitted : a.fitted && a.score.score < b.score.score;
                   });

  // 7. naming (surrogate scores)
  const CandidateReport* best = nullptr;
  for (const auto& r : R.candidates)
    if (r.cause != "none" && r.fitted && r.signature.yes && (!best || r.score.score < best->score.score))
      best = &r;
  const double before = R.baseline.score.heldout_rmse;
  char why[400];
  if (R.split.kind == "none") {
    R.naming = "one test: nothing can be held out, no cause is named";
  } else if (!best) {
    R.naming = "no identifiable cause shows its signature in the data";
  } else {
    const double after = best->score.heldout_rmse;
    const bool beats = best->score.score < R.baseline.score.score;
    const bool gains = best->gain > o.min_gain && explained_error(before, after) > R.noise_floor;
    std::snprintf(why, sizeof why,
                  "%s: held-out RMSE %.3f -> %.3f MPa (gain %.1f %%, threshold %.0f %%; explained error %.3f "
                  "MPa against the noise floor %.3f MPa); score %.3f against the baseline's %.3f",
                  best->cause.c_str(), before * 1e-6, after * 1e-6, 100.0 * best->gain, 100.0 * o.min_gain,
                  explained_error(before, after) * 1e-6, R.noise_floor * 1e-6, best->score.score * 1e-6,
                  R.baseline.score.score * 1e-6);
    if (beats && gains) R.cause = best->cause;
    R.naming = std::string(beats && gains ? "named " : "not named: ") + why;
  }

  // 8. direct runs of the held-out tests: baseline, and the named cause where simulable
  const Cause* named = nullptr;
  for (const auto& c : all_causes_list)
    if (c->name() == R.cause) named = c.get();
  const CandidateReport* named_report = nullptr;
  for (const auto& r : R.candidates)
    if (r.cause == R.cause) named_report = &r;
  const bool extended_direct = R.cause != "none" && named_report->simulable;
  const auto direct_requests = [&](const Cause* cause, const CandidateReport& report) {
    std::vector<SimulationRequest> q;
    for (size_t k = 0; k < tests.size(); ++k) {
      const int fold = report.score.fold_of[k];
      const std::vector<double>& th =
          fold >= 0 ? report.score.fold_theta[static_cast<size_t>(fold)] : report.score.theta;
      const std::vector<double> p =
          cause ? cause->direct_parameters({th.begin() + 2, th.end()}, std::exp(th[1] - th[0]))
                : std::vector<double>{};
      const size_t g = sp.index(conditions[k].geometry);
      for (int s = 0; s < o.seeds; ++s) {
        const SceneDescription& pk = sp.packing[g][static_cast<size_t>(s)];
        SceneDescription run = run_scene(pk, scaled_parameters(micro, std::exp(th[0]), std::exp(th[1])));
        if (cause) run = with_scene_keys(run, cause->scene_keys(p, conditions[k], refs, pk.packing.seed));
        q.push_back({pk, run});
      }
    }
    return q;
  };
  std::vector<SimulationRequest> direct = direct_requests(nullptr, R.baseline);
  const size_t baseline_direct = direct.size();
  if (extended_direct)
    for (auto& q : direct_requests(named, *named_report)) direct.push_back(q);
  const std::vector<SimulatedCurve> direct_runs = sim.run(direct, "direct runs");
  const auto seed_curves = [&](size_t first) {
    std::vector<LabCurve> c;
    for (int s = 0; s < o.seeds; ++s) c.push_back(direct_runs[first + static_cast<size_t>(s)].curve);
    return seed_mean(c);
  };
  R.extended = named_report ? *named_report : R.baseline;
  const CandidateModel extended_model{named ? named : none, R.extended.parameters, &library, &refs};
  std::vector<double> base_direct_err, ext_direct_err, base_err, ext_err, surrogate_err, peaks;
  for (size_t k = 0; k < tests.size(); ++k) {
    TestReport& t = R.tests[k];
    const bool held_out = R.baseline.score.fold_of[k] >= 0;
    t.role = R.split.kind == "leave_one_out" && held_out ? "held out in turn"
             : held_out                                  ? "validate"
                                                         : "calibrate";
    const auto theta_of = [&](const CandidateScore& s) {
      return s.fold_of[k] >= 0 ? s.fold_theta[static_cast<size_t>(s.fold_of[k])] : s.theta;
    };
    t.baseline = predict(baseline_model, theta_of(R.baseline.score), tests[k]);
    t.extended = predict(extended_model, theta_of(R.extended.score), tests[k]);
    t.baseline_error = test_error(t.baseline, tests[k]);
    t.extended_error = test_error(t.extended, tests[k]);
    t.baseline_direct = seed_curves(k * static_cast<size_t>(o.seeds));
    t.baseline_direct_error = test_error(t.baseline_direct, tests[k]);
    t.surrogate_error = curve_rmse(t.baseline, t.baseline_direct);
    t.balls = direct_runs[k * static_cast<size_t>(o.seeds)].balls;
    const CurveFeatures bf = curve_features(t.baseline_direct);
    t.peak_error = bf.peak / tests[k].peak - 1.0;
    t.modulus_error = bf.modulus / tests[k].modulus - 1.0;
    if (extended_direct) {
      t.extended_direct = seed_curves(baseline_direct + k * static_cast<size_t>(o.seeds));
      t.has_extended_direct = true;
      t.extended_direct_error = test_error(t.extended_direct, tests[k]);
    } else if (R.cause == "none") {
      t.extended_direct = t.baseline_direct;
      t.has_extended_direct = true;
      t.extended_direct_error = t.baseline_direct_error;
    }
    surrogate_err.push_back(t.surrogate_error);
    peaks.push_back(bf.peak);
    if (!held_out) continue;
    base_err.push_back(t.baseline_error);
    ext_err.push_back(t.extended_error);
    base_direct_err.push_back(t.baseline_direct_error);
    ext_direct_err.push_back(t.extended_direct_error);
  }
  R.surrogate_error = rms(surrogate_err);
  R.surrogate_error_relative = R.surrogate_error / rms(peaks);
  if (R.cause == "none" || extended_direct) {
    R.gain_route = "direct simulations of the held-out tests";
    R.extended_route = "direct";
    R.gain_before = rms(base_direct_err);
    R.gain_after = R.cause == "none" ? R.gain_before : rms(ext_direct_err);
  } else {
    R.gain_route = "similarity surrogate (the scene refuses the extension's keys)";
    R.extended_route = "surrogate: the scene refuses the keys of " + R.extended.extension + " " +
                       named_report->simulable_reason +
                       ", so the extended curves are the similarity surrogate's prediction";
    R.gain_before = rms(base_err);
    R.gain_after = rms(ext_err);
  }
  if (R.split.kind == "none") R.gain_before = R.gain_after = R.baseline.score.fit_rmse;
  R.gain_relative = R.gain_before > 0.0 ? 1.0 - R.gain_after / R.gain_before : 0.0;
  if (extended_direct &&
      !(R.gain_relative > o.min_gain && explained_error(R.gain_before, R.gain_after) > R.noise_floor)) {
    std::snprintf(
        why, sizeof why,
        "; the direct simulations did not confirm it (held-out RMSE %.3f -> %.3f MPa, gain %.1f %%): none",
        R.gain_before * 1e-6, R.gain_after * 1e-6, 100.0 * R.gain_relative);
    R.naming += why;
    R.cause = "none";
    R.extended = R.baseline;
    R.extended_route = "direct";
    R.gain_after = R.gain_before;
    R.gain_relative = 0.0;
    for (auto& t : R.tests) {
      t.extended = t.baseline;
      t.extended_error = t.baseline_error;
      t.extended_direct = t.baseline_direct;
      t.extended_direct_error = t.baseline_direct_error;
    }
  }
  R.criterion =
      "score = held-out stress RMSE (cross-validated error: each test predicted by a fit that did not see "
      "it, which penalises parameters that fit noise without a second factor); held-out by " +
      R.split.kind +
      "; the best-scoring cause that is identifiable and shows its signature is named if its score beats "
      "the baseline's, its held-out gain 1 - after/before exceeds " +
      std::to_string(o.min_gain).substr(0, 4) +
      " and the explained error sqrt(before^2 - after^2) exceeds the noise floor sqrt(noise^2 + seed^2 / K) "
      "(K packing seeds per prediction); a directly simulated cause "
      "must be confirmed by its direct held-out runs";
  R.simulations_run = sim.simulations_run();
  R.simulations_cached = sim.cache_hits();
  R.specimens_packed = sim.specimens_packed();
  R.simulation_wall_s = sim.simulation_wall_s();
  R.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return R;
}

}  // namespace gf::diagnosis
