// run_case.cpp: the stages of run_case.hpp and the summary.
#include "tools/lib/run_case.hpp"

#include <chrono>
#include <fstream>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenes/scene_file.hpp"
#include "scenes/specimen_builder.hpp"
#include "tools/lib/output.hpp"
#include "tools/lib/plots.hpp"
#include "tools/lib/progress.hpp"
#include "tools/lib/uniaxial_test.hpp"
#include "tools/lib/vtk_writer.hpp"

namespace gf {
namespace {

using WallClock = std::chrono::steady_clock;
double seconds_since(WallClock::time_point t) {
  return std::chrono::duration<double>(WallClock::now() - t).count();
}

// What a VTK snapshot needs of the world: balls and bonds.
World snapshot_of(const World& w) {
  World s;
  s.particles = w.particles;
  s.bonds = w.bonds;
  return s;
}

std::vector<Vec3> centres(const World& w) { return w.particles.position; }

nlohmann::json phase_json(const PhaseMark& m) {
  return {{"found", m.found}, {"axial_strain", m.strain}, {"stress_Pa", m.stress},
          {"stress_ratio", m.stress_ratio}};
}

nlohmann::json summary_json(const SceneDescription& scene, const Specimen& sp, const World& world,
                            const UniaxialSettings& test, const UniaxialResult& r,
                            const CaseResult& c) {
  nlohmann::json j;
  j["version"] = GRAINFRAC_VERSION;
  j["scene"] = {{"name", scene.name}, {"source", scene.source_file}, {"seed", scene.packing.seed},
                {"file", "scene.toml"}};
  const GenesisReport& g = sp.genesis;
  j["specimen"] = {{"shape", sp.kind}, {"balls", g.balls}, {"bonds", g.bonds},
                   {"area_m2", sp.area}, {"volume_m3", sp.volume},
                   {"balls_placed", g.balls_placed}, {"balls_carved", g.balls_carved},
                   {"floaters_found", g.floaters_found}, {"floaters_removed", g.floaters_removed},
                   {"porosity_ball_volume", g.porosity_ball_volume},
                   {"porosity_mean_radius", g.porosity_mean_radius},
                   {"coordination", g.coordination}, {"bonds_per_ball", g.bonds_per_ball},
                   {"locked_in_stress_Pa", g.locked_in_stress},
                   {"installed_stress_Pa", g.installed_stress},
                   {"radius_scale", g.radius_scale},
                   {"residual_stress_Pa", g.residual_stress},
                   {"unbalanced_ratio", g.unbalanced_ratio}, {"settled", g.settled}, {"settle_end", g.settle_end},
                   {"genesis_steps", g.steps}};
  if (sp.analytic_young > 0.0) j["specimen"]["analytic_young_modulus_Pa"] = sp.analytic_young;
  if (sp.analytic_young_gauge > 0.0)
    j["specimen"]["analytic_young_modulus_gauge_Pa"] = sp.analytic_young_gauge;
  nlohmann::json joints = nlohmann::json::array();
  for (size_t k = 0; k < sp.joints.size(); ++k)
    joints.push_back({{"name", scene.joints[k].name}, {"crossing_bonds", sp.joints[k].crossing},
                      {"activated", sp.joints[k].activated}});
  j["joints"] = joints;
  j["test"] = {{"platen_speed_m_per_s", test.platen_speed}, {"area_m2", r.area},
               {"initial_height_m", r.initial_height}, {"stop_reason", r.stop_reason},
               {"steps", world.clock.step}, {"dt_s", world.clock.dt},
               {"density_scaling", test.density_scaling},
               {"lateral_strain", "mean (r - r0)/r0 of the outer-quarter ring, middle third"},
               {"axial_strain", "platen separation"},
               {"gauge_axial_strain", "least-squares -du/dz0 over the balls of the middle third"}};
  j["results"] = {{"young_modulus_Pa", c.young}, {"poisson_ratio", c.poisson},
                  {"young_fit_r2", c.fit_r2},
                  {"young_modulus_gauge_Pa", c.young_gauge}, {"poisson_ratio_gauge", c.poisson_gauge},
                  {"fit_window", "least squares, 20-50 % of peak, pre-peak"},
                  {"peak_stress_Pa", c.peak_stress}, {"strain_at_peak", c.strain_at_peak},
                  {"tensile_breaks", c.tensile_breaks}, {"shear_breaks", c.shear_breaks},
                  {"breaks_at_peak", c.breaks_at_peak}, {"cracks", world.cracks.size()}};
  const FracturePhases& f = c.phases;
  j["phases"] = {{"initiation", phase_json(f.initiation)}, {"stable", phase_json(f.stable)},
                 {"unstable", phase_json(f.unstable)}, {"end_stress_ratio", f.end_stress_ratio}};
  const Mechanism& m = c.mechanism;
  j["mechanism"] = {{"name", m.name}, {"reason", m.reason},
                    {"tensile_fraction", m.tensile_fraction},
                    {"middle_fraction", m.middle_fraction},
                    {"plane_found", m.plane.found},
                    {"plane_angle_to_axis_deg", m.plane.angle_to_axis_deg},
                    {"plane_concentration", m.plane.concentration}};
  j["wall_time_s"] = {{"genesis", c.wall_genesis_s}, {"test", c.wall_test_s},
                      {"total", c.wall_total_s}};
  return j;
}

}  // namespace

CaseResult run_case(const SceneDescription& scene, const RunCaseOptions& o) {
  const auto t0 = WallClock::now();
  CaseResult c;
  c.name = scene.name;
  c.seed = scene.packing.seed;
  World world;
  Specimen sp;
  {
    std::optional<ProgressLine> line;  // one line per genesis stage
    std::string current;
    sp = build_specimen(world, scene, [&](const char* stage, double f) {
      if (!o.progress) return;
      if (current != stage) {
        if (line) line->finish();
        current = stage;
        line.emplace(std::string("genesis: ") + stage);
      }
      line->update(f, 0.0, 0);
    });
    if (line) line->finish();
  }
  c.genesis = sp.genesis;
  c.wall_genesis_s = seconds_since(t0);
  c.balls = world.particles.size();
  c.bonds = world.bonds.size();
  c.area = sp.area;

  const auto t1 = WallClock::now();
  UniaxialSettings test;
  test.platen_speed = scene.loading.platen_speed;
  test.area = sp.area;
  test.max_strain = scene.loading.max_strain;
  test.post_peak_fraction = scene.loading.post_peak_fraction;
  test.sample_every = scene.output.history_every;
  test.density_scaling = scene.loading.density_scaling;
  test.max_steps = o.max_steps;
  const bool files = o.write_files;
  const std::filesystem::path dir = o.folder.empty() ? std::filesystem::path(scene.output.folder) : o.folder;
  const bool vtk = files && scene.output.vtk;
  if (vtk) write_vtk_snapshot(dir, "start", world, world.cracks);
  World at_peak;
  size_t cracks_at_peak = 0;
  double best = -1.0;
  ProgressLine line("compression");
  const UniaxialResult r = run_uniaxial(world, test, [&](double f, const HistoryRow& row) {
    if (o.progress) line.update(f, row.axial_stress, row.tensile_breaks + row.shear_breaks);
    if (vtk && row.axial_stress > best) {
      best = row.axial_stress;
      at_peak = snapshot_of(world);
      cracks_at_peak = world.cracks.size();
    }
  });
  if (o.progress) line.finish();
  c.wall_test_s = seconds_since(t1);
  const ElasticFit fit = fit_elastic(r.history);
  c.young = fit.young;
  c.poisson = fit.poisson;
  c.young_gauge = fit.young_gauge;
  c.poisson_gauge = fit.poisson_gauge;
  c.fit_r2 = fit.r2;
  c.peak_stress = r.peak_stress;
  c.strain_at_peak = r.strain_at_peak;
  c.stop_reason = r.stop_reason;
  c.steps = world.clock.step;
  if (!r.history.empty()) {
    c.tensile_breaks = r.history.back().tensile_breaks;
    c.shear_breaks = r.history.back().shear_breaks;
  }
  c.phases = detect_fracture_phases(r.history);
  c.breaks_at_peak = c.phases.breaks_at_peak;
  const std::vector<Vec3> balls = centres(world);
  c.mechanism = classify_mechanism(world.cracks, balls, specimen_frame(balls));
  c.wall_total_s = seconds_since(t0);
  if (!files) return c;

  c.folder = dir;
  write_history_csv(dir / "history.csv", r.history);
  write_cracks_csv(dir / "cracks.csv", world.cracks);
  {
    std::ofstream out(dir / "scene.toml");
    out << write_scene(scene);
    if (!out) throw std::runtime_error("cannot write " + (dir / "scene.toml").string());
  }
  if (vtk) {
    write_vtk_snapshot(dir, "peak", at_peak,
                       std::span<const CrackRecord>(world.cracks.data(), cracks_at_peak));
    write_vtk_snapshot(dir, "end", world, world.cracks);
  }
  nlohmann::json plots = nlohmann::json::array();
  if (scene.output.plots) {
    std::vector<PlotFiles> made{plot_stress_strain_cracks(dir, r.history, &c.phases)};
    for (auto& p : plot_crack_views(dir, world.cracks, balls)) made.push_back(p);
    for (const auto& p : made)
      plots.push_back({{"png", p.png.filename().string()}, {"rendered", p.rendered},
                       {"message", p.message}});
  }
  c.wall_total_s = seconds_since(t0);
  nlohmann::json j = summary_json(scene, sp, world, test, r, c);
  j["plots"] = plots;
  write_json(dir / "summary.json", j);
  return c;
}

}  // namespace gf
