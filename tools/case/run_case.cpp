// run_case.cpp: the stages of run_case.hpp: output folder, specimen (or checkpoint), compression
// with checkpoints, measurement, files, commit.
#include "tools/case/run_case.hpp"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "scenes/scene_file.hpp"
#include "scenes/specimen_builder.hpp"
#include "tools/io/checkpoint.hpp"
#include "tools/io/output_files.hpp"
#include "tools/io/plots.hpp"
#include "tools/io/progress.hpp"
#include "tools/io/run_folder.hpp"
#include "tools/io/run_identity.hpp"
#include "tools/io/vtk_writer.hpp"
#include "tools/lab/compression_protocol.hpp"
#include "tools/lab/height_profile.hpp"

namespace gf {
namespace {

using WallClock = std::chrono::steady_clock;
constexpr int kProfileSlices = 24;  // about one mean ball diameter each at the paper's size
// Fewer history rows in the elastic fit's window than kFewFitRows make E depend on where the
// rows fall (the half-size paper grain at 5.7e-2 m/s: 5 rows at history_every_steps = 100,
// 49 at 10, E 520.7 against 507.5 MPa and the peak 14.96 against 15.09 MPa); a warning
// suggests the interval that gives kWantedFitRows.
constexpr size_t kFewFitRows = 10, kWantedFitRows = 20;
double seconds_since(WallClock::time_point t) {
  return std::chrono::duration<double>(WallClock::now() - t).count();
}

// The specimen, with one progress line per genesis stage.
Specimen build_with_progress(World& world, const SceneDescription& scene, bool progress) {
  std::optional<ProgressLine> line;
  std::string current;
  Specimen sp = build_specimen(world, scene, [&](const char* stage, double f) {
    if (!progress) return;
    if (current != stage) {
      if (line) line->finish();
      current = stage;
      line.emplace(std::string("genesis: ") + stage);
    }
    line->update(f, 0.0, 0);
  });
  if (line) line->finish();
  return sp;
}

// What a lab measures and what only a simulation can, from the specimen, the protocol's result
// and the crushed world (wall times are the caller's).
CaseSummary measure(const SceneDescription& scene, const Specimen& sp, const World& world,
                    const CompressionResult& r, std::span<const Vec3> balls) {
  CaseSummary s;
  s.version = GRAINFRAC_VERSION;
  s.scene_hash = scene_hash(scene);
  s.scene = {.name = scene.name, .source = scene.source_file, .seed = scene.packing.seed};
  s.specimen = {.shape = sp.kind,
                .area = sp.area,
                .volume = sp.volume,
                .analytic_young = sp.analytic_young,
                .analytic_young_gauge = sp.analytic_young_gauge,
                .genesis = sp.genesis};
  for (size_t k = 0; k < sp.joints.size(); ++k)
    s.joints.push_back({.name = scene.joints[k].name,
                        .crossing_bonds = sp.joints[k].crossing,
                        .activated = sp.joints[k].activated});
  s.test = {.platen_speed = scene.loading.platen_speed,
            .density_scaling = scene.loading.density_scaling,
            .area = r.area,
            .initial_height = r.initial_height,
            .stop_reason = r.stop_reason,
            .steps = world.clock.step,
            .dt = world.clock.dt};
  CaseSummary::Results& res = s.results;
  res.elastic = fit_elastic(r.history);
  res.peak_stress = r.peak_stress;
  res.strain_at_peak = r.strain_at_peak;
  if (!r.history.empty()) {
    res.tensile_breaks = r.history.back().tensile_breaks;
    res.shear_breaks = r.history.back().shear_breaks;
  }
  s.phases = detect_fracture_phases(r.history);
  res.breaks_at_peak = s.phases.breaks_at_peak;
  res.cracks = world.cracks.size();
  s.mechanism = classify_mechanism(world.cracks, balls, specimen_frame(balls));
  return s;
}

// Bonds per ball at the start of loading and cracks per ball at the end, along the height
// (tools/lab/height_profile.hpp): where the end layers are looser and where the cracks gather.
PlotFiles plot_height_profile(const std::filesystem::path& dir, const HeightProfile& start,
                              const World& end) {
  PlotSpec spec;
  spec.stem = "height_profile";
  spec.title = "bonds per ball at the start and cracks per ball at the end, along the height";
  spec.xlabel = "height above the bottom platen (mm)";
  spec.ylabel = "intact bonds per ball";
  spec.y2label = "cracks per ball";
  std::vector<double> z_mm;
  for (double z : start.z) z_mm.push_back(1e3 * z);
  spec.series.push_back({.title = "bonds per ball (start)", .x = z_mm, .y = start.bonds_per_ball});
  spec.series.push_back(
      {.title = "cracks per ball (end)", .x = z_mm, .y = cracks_per_ball(end, start), .right_axis = true});
  return plot_xy(dir, spec);
}

// history.csv, cracks.csv, scene.toml, the "peak" and "end" VTK snapshots and the plots (the
// "start" snapshot is written before the compression); summary.json comes last.
void write_case_files(const std::filesystem::path& dir, const SceneDescription& scene, const World& world,
                      const CompressionResult& r, const PeakSnapshot* peak, std::span<const Vec3> balls,
                      const HeightProfile& start, CaseSummary& s) {
  write_history_csv(dir / "history.csv", r.history);
  write_cracks_csv(dir / "cracks.csv", world.cracks);
  write_text(dir / "scene.toml", write_scene(scene));
  if (peak) {
    write_vtk_snapshot(dir, "peak", peak->world,
                       std::span<const CrackRecord>(world.cracks.data(), peak->cracks));
    write_vtk_snapshot(dir, "end", world, world.cracks);
  }
  if (scene.output.plots) {
    std::vector<PlotFiles> made{plot_stress_strain_cracks(dir, r.history, &s.phases)};
    for (auto& p : plot_crack_views(dir, world.cracks, balls)) made.push_back(p);
    made.push_back(plot_height_profile(dir, start, world));
    for (const auto& p : made)
      s.plots.push_back({.png = p.png.filename().string(), .rendered = p.rendered, .message = p.message});
  }
}

// The checkpoints of one case: where, what header, when the next is due.
class Checkpoints {
 public:
  Checkpoints(const std::filesystem::path& staging, const SceneDescription& scene, double every_s)
      : file_(checkpoint_file(staging)), every_s_(every_s), last_(WallClock::now()) {
    header_.version = GRAINFRAC_VERSION;
    header_.scene_hash = scene_hash(scene);
    header_.source = scene.source_file;
    header_.scene_text = write_scene(scene);
  }
  bool periodic() const { return every_s_ > 0.0; }
  bool due() const { return periodic() && seconds_since(last_) >= every_s_; }
  // Saves the progress, with the wall time of this process's compression so far added.
  void write(CaseProgress& p, double test_s_before, WallClock::time_point test_start) {
    p.test_s = test_s_before + seconds_since(test_start);
    write_checkpoint(file_, header_, p);
    last_ = WallClock::now();
  }
  void remove() const { std::filesystem::remove(file_); }
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
  CheckpointHeader header_;
  double every_s_;
  WallClock::time_point last_;
};

// A fresh case up to the first step of its compression (with the "start" VTK snapshot).
CaseProgress start_case(const SceneDescription& scene, const std::filesystem::path& staging, bool progress) {
  CaseProgress p;
  const auto t0 = WallClock::now();
  p.specimen = build_with_progress(p.world, scene, progress);
  p.genesis_s = seconds_since(t0);
  p.start_profile = bond_profile(p.world, kProfileSlices);
  if (scene.output.vtk) {
    write_vtk_snapshot(staging, "start", p.world, p.world.cracks);
    p.peak.emplace();
  }
  p.test = start_compression(p.world, scene.loading, scene_compression_run(scene, p.specimen));
  return p;
}

// The checkpoint of a resumed case, if it is of this scene and program.
CaseProgress resume_case(const SceneDescription& scene, const Checkpoints& checkpoints) {
  CheckpointHeader h;
  CaseProgress p = read_checkpoint(checkpoints.file(), &h);
  const std::string hash = scene_hash(scene);
  if (h.scene_hash != hash)
    throw CheckpointError(checkpoints.file().string() + ": the checkpoint is of another scene (hash " +
                          h.scene_hash + "), not of this one (hash " + hash + ")");
  return p;
}

// The compression to its stop, with its progress line, the peak snapshot and the checkpoints.
void compress(CaseProgress& p, const SceneDescription& scene, const RunCaseOptions& o,
              Checkpoints& checkpoints) {
  const CompressionRun run = scene_compression_run(scene, p.specimen);
  const double test_s_before = p.test_s;
  const auto t1 = WallClock::now();
  ProgressLine line("compression");
  const auto on_row = [&](double f, const HistoryRow& row) {
    if (o.progress) line.update(f, row.axial_stress, row.tensile_breaks + row.shear_breaks);
    if (p.peak && row.axial_stress > p.peak->stress) {
      p.peak->stress = row.axial_stress;
      p.peak->world = World{};
      p.peak->world.particles = p.world.particles;
      p.peak->world.bonds = p.world.bonds;
      p.peak->cracks = p.world.cracks.size();
    }
  };
  for (uint64_t k = 1; advance_compression(p.world, scene.loading, run, p.test, on_row); ++k) {
    const int signal = o.interrupt ? o.interrupt->load(std::memory_order_relaxed) : 0;
    if (signal != 0) {
      if (o.progress) line.finish();
      checkpoints.write(p, test_s_before, t1);
      throw CaseInterrupted("interrupted by signal " + std::to_string(signal) + " at step " +
                                std::to_string(p.world.clock.step) + "; checkpoint " +
                                checkpoints.file().string(),
                            signal);
    }
    if (k % 64 == 0 && checkpoints.due()) checkpoints.write(p, test_s_before, t1);
  }
  if (o.progress) line.finish();
  p.test_s = test_s_before + seconds_since(t1);
}

}  // namespace

CaseResult run_case(const SceneDescription& scene, const RunCaseOptions& o) {
  const auto t0 = WallClock::now();
  const std::filesystem::path dir = o.folder.empty() ? std::filesystem::path(scene.output.folder) : o.folder;
  RunFolder out(dir, o.resume ? RunFolder::Start::Resume : RunFolder::Start::Fresh);
  Checkpoints checkpoints(out.staging(), scene, o.checkpoint_every_s);
  CaseProgress p;
  if (o.resume) {
    p = resume_case(scene, checkpoints);
  } else {
    p = start_case(scene, out.staging(), o.progress);
    if (checkpoints.periodic()) checkpoints.write(p, 0.0, WallClock::now());
  }
  compress(p, scene, o, checkpoints);

  const CompressionResult& r = p.test.result;
  const std::vector<Vec3> balls = p.world.particles.position;
  CaseResult c{measure(scene, p.specimen, p.world, r, balls), out.target()};
  const ElasticFit& fit = c.summary.results.elastic;
  if (!fit.valid())
    std::fprintf(stderr, "grainfrac: warning: %s (seed %llu): no Young's modulus or Poisson's ratio: %s\n",
                 scene.name.c_str(), static_cast<unsigned long long>(scene.packing.seed),
                 fit.failure.c_str());
  else if (fit.points < kFewFitRows)
    std::fprintf(
        stderr,
        "grainfrac: warning: %s (seed %llu): E and nu from only %zu history rows between 20 and 50 %% "
        "of the peak; the peak and the post-peak stop are read at history rows too. [output] "
        "history_every_steps = %llu; about %llu would give %zu rows\n",
        scene.name.c_str(), static_cast<unsigned long long>(scene.packing.seed), fit.points,
        static_cast<unsigned long long>(scene.output.history_every),
        static_cast<unsigned long long>(
            std::max<uint64_t>(1, scene.output.history_every * fit.points / kWantedFitRows)),
        kWantedFitRows);
  write_case_files(out.staging(), scene, p.world, r, p.peak ? &*p.peak : nullptr, balls, p.start_profile,
                   c.summary);
  c.summary.wall_time = {.genesis = p.genesis_s, .test = p.test_s, .total = p.genesis_s + p.test_s};
  if (!o.resume) c.summary.wall_time.total = seconds_since(t0);
  write_case_summary(out.staging(), c.summary);
  checkpoints.remove();
  out.commit();
  return c;
}

}  // namespace gf
