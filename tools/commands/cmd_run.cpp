// cmd_run.cpp: `grainfrac run`: build a specimen and crush it between platens, writing the run
// folder (history.csv, cracks.csv, summary.json).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "scenes/box_specimen.hpp"
#include "tools/commands/commands.hpp"
#include "tools/lib/elastic_fit.hpp"
#include "tools/lib/output.hpp"
#include "tools/lib/progress.hpp"
#include "tools/lib/uniaxial_test.hpp"

namespace gf::cli {
namespace {

struct RunOptions {
  std::string out = "runs/box";
  BoxSpecimenSettings box;
  UniaxialSettings test;
};

int run_box(const RunOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  World world;
  build_box_specimen(world, o.box);
  UniaxialSettings test = o.test;
  test.area = (2.0 * o.box.radius * o.box.nx) * (2.0 * o.box.radius * o.box.ny);
  ProgressLine line("compression");
  const UniaxialResult r = run_uniaxial(world, test, [&](double f, const HistoryRow& row) {
    line.update(f, row.axial_stress, row.tensile_breaks + row.shear_breaks);
  });
  line.finish();
  const ElasticFit fit = fit_elastic(r.history);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::filesystem::path dir(o.out);
  write_history_csv(dir / "history.csv", r.history);
  write_cracks_csv(dir / "cracks.csv", world.cracks);
  nlohmann::json j;
  j["version"] = GRAINFRAC_VERSION;
  j["specimen"] = {{"kind", "box lattice"}, {"nx", o.box.nx}, {"ny", o.box.ny}, {"nz", o.box.nz},
                   {"radius_m", o.box.radius}, {"balls", world.particles.size()},
                   {"bonds", world.bonds.size()}};
  j["test"] = {{"platen_speed_m_per_s", test.platen_speed}, {"area_m2", r.area},
               {"initial_height_m", r.initial_height}, {"stop_reason", r.stop_reason},
               {"steps", world.clock.step}, {"dt_s", world.clock.dt}};
  j["results"] = {{"young_modulus_Pa", fit.young}, {"young_fit_r2", fit.r2},
                  {"fit_window", "least squares, 20-50 % of peak, pre-peak"},
                  {"analytic_young_modulus_Pa", box_specimen_modulus(o.box)},
                  {"peak_stress_Pa", r.peak_stress}, {"strain_at_peak", r.strain_at_peak},
                  {"cracks", world.cracks.size()}};
  j["wall_time_s"] = wall;
  write_json(dir / "summary.json", j);
  std::printf("grainfrac run: %zu balls, %zu bonds, %llu steps, E = %.2f MPa (analytic %.2f MPa), "
              "peak %.3f MPa, %zu cracks, %.1f s -> %s\n",
              world.particles.size(), world.bonds.size(),
              static_cast<unsigned long long>(world.clock.step), fit.young * 1e-6,
              box_specimen_modulus(o.box) * 1e-6, r.peak_stress * 1e-6, world.cracks.size(), wall,
              dir.string().c_str());
  return 0;
}

}  // namespace

Runner add_run_command(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  auto* run = app.add_subcommand("run", "build a bonded specimen and compress it between platens");
  run->add_option("-o,--out", o->out, "output folder")->capture_default_str();
  run->add_option("--nx", o->box.nx, "balls along x")->check(CLI::Range(1, 1000))->capture_default_str();
  run->add_option("--ny", o->box.ny, "balls along y")->check(CLI::Range(1, 1000))->capture_default_str();
  run->add_option("--nz", o->box.nz, "balls along z")->check(CLI::Range(2, 1000))->capture_default_str();
  run->add_option("--max-strain", o->test.max_strain, "stop at this axial strain")
      ->check(CLI::Range(1e-6, 0.5))->capture_default_str();
  run->add_option("--platen-speed", o->test.platen_speed, "speed of each platen, m/s")
      ->check(CLI::PositiveNumber)->capture_default_str();
  return [run, o]() { return *run ? run_box(*o) : -1; };
}

}  // namespace gf::cli
