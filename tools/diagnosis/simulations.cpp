// simulations.cpp: packed-once specimens, concurrent runs, cache, progress.
#include "tools/diagnosis/simulations.hpp"

#include <atomic>
#include <chrono>
#include <exception>
#include <functional>
#include <thread>

#include "scenes/extension_laws.hpp"
#include "scenes/scene_file.hpp"
#include "scenes/specimen_builder.hpp"
#include "scenes/strength_scatter.hpp"
#include "tools/calibration/calibration_model.hpp"
#include "tools/io/progress.hpp"
#include "tools/jobs/jobs.hpp"
#include "tools/lab/compression_protocol.hpp"

namespace gf::diagnosis {

struct Simulator::Packed {
  std::once_flag built;
  World world;
  Specimen specimen;
};

// Raise when the way a run is made or recorded changes, so that older cache files are misses
// (2: the run scene's extensions applied; 3: entries of tools/io/result_cache.hpp).
constexpr int kRunProcedure = 3;

void apply_run_materials(World& w, const SceneDescription& packing, const SceneDescription& run) {
  const Materials m = extended_materials(run, scene_grain_shape(run.grain).height());
  for (auto& f : w.walls.friction) f = m.wall.friction;  // the contact rows keep their own
  for (auto& f : w.wall_contacts.friction) f = m.wall.friction;
  w.materials.wall.friction = m.wall.friction;
  assign_micro_parameters(w, micro_parameters_of(packing.materials), micro_parameters_of(m));
  w.materials.bond.rate = m.bond.rate;
  w.materials.bond.scatter = m.bond.scatter;
  w.materials.wall.seating_closure = m.wall.seating_closure;
  w.materials.wall.seating_softness = m.wall.seating_softness;
  if (m.bond.scatter.distribution == StrengthScatter::None) return;
  BondTable& B = w.bonds;
  give_own_strengths(B, w.materials.bond);
  for (size_t b = 0; b < B.size(); ++b) {
    const StrengthFactors f =
        strength_factors(m.bond.scatter, w.particles.id[B.i[b]], w.particles.id[B.j[b]]);
    B.tensile_strength[b] *= f.tensile;
    B.cohesion[b] *= f.cohesion;
  }
}

std::string simulation_key(const SimulationRequest& r) {
  return "grainfrac " GRAINFRAC_VERSION " diagnosis run, procedure " + std::to_string(kRunProcedure) +
         "\n# packing scene\n" + write_scene(r.packing) + "# run scene\n" + write_scene(r.run);
}

Simulator::Simulator(RunCache cache, int jobs) : cache_(std::move(cache)), jobs_(std::max(1, jobs)) {}
Simulator::~Simulator() = default;

std::shared_ptr<Simulator::Packed> Simulator::packed_specimen(const SceneDescription& packing) {
  std::shared_ptr<Packed> p;
  {
    std::lock_guard<std::mutex> guard(lock_);
    auto& slot = specimens_[write_scene(packing)];
    if (!slot) slot = std::make_shared<Packed>();
    p = slot;
  }
  std::call_once(p->built, [&] {
    p->specimen = build_specimen(p->world, packing);
    std::lock_guard<std::mutex> guard(lock_);
    ++packed_;
  });
  return p;
}

SimulatedCurve Simulator::simulate(const SimulationRequest& r, const std::function<void(double)>& progress) {
  const std::shared_ptr<Packed> p = packed_specimen(r.packing);
  const auto t0 = std::chrono::steady_clock::now();
  World w = p->world;
  apply_run_materials(w, r.packing, r.run);
  const CompressionResult u =
      run_scene_compression(w, r.run, p->specimen, [&](double f, const HistoryRow&) { progress(f); });
  SimulatedCurve c;
  std::vector<HistoryRow> rows(1);  // the relaxed specimen: no strain, no stress, no breaks
  rows.insert(rows.end(), u.history.begin(), u.history.end());
  c.curve = lab_curve_of(rows);
  c.balls = w.particles.size();
  c.bonds = p->world.bonds.size();
  c.stop_reason = u.stop_reason;
  c.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return c;
}

// The runs `todo` spread over the ranks of an MPI launch (tools/jobs/jobs.hpp): each rank runs
// the ones it is given, stores them in the cache (a folder every rank sees) and sends each curve
// as its cache text, which every rank reads back bit for bit; so every rank holds every curve
// and goes on with the same diagnosis. Rank 0 shows the progress, one step per finished run.
void Simulator::run_over_ranks(const std::vector<SimulationRequest>& requests,
                               const std::vector<std::string>& keys, const std::vector<size_t>& todo,
                               const std::string& stage, std::vector<SimulatedCurve>& out) {
  ProgressLine line(stage);
  const auto progress = [&](const JobEvent&, size_t done, size_t total) {
    line.update(static_cast<double>(done) / static_cast<double>(total),
                std::to_string(done) + " of " + std::to_string(total) + " done");
  };
  const std::vector<std::string> texts = gather_job_results(
      todo.size(),
      [&](size_t slot) {
        const size_t k = todo[slot];
        const SimulatedCurve c = simulate(requests[k], [](double) {});
        cache_.store(keys[k], c);
        return RunCache::text(keys[k], c);
      },
      static_cast<unsigned>(jobs_), progress);
  line.finish();
  for (size_t slot = 0; slot < todo.size(); ++slot) {
    const size_t k = todo[slot];
    std::optional<SimulatedCurve> c = RunCache::parse(keys[k], texts[slot]);
    if (!c) throw std::runtime_error("diagnosis: a run came back unreadable from its rank (" + stage + ")");
    ++ran_;
    wall_s_ += c->wall_s;
    out[k] = std::move(*c);
  }
}

std::vector<SimulatedCurve> Simulator::run(const std::vector<SimulationRequest>& requests,
                                           const std::string& stage) {
  std::vector<SimulatedCurve> out(requests.size());
  std::vector<std::string> keys(requests.size());
  std::vector<size_t> todo;
  for (size_t k = 0; k < requests.size(); ++k) {
    keys[k] = simulation_key(requests[k]);
    if (auto hit = cache_.load(keys[k])) {
      out[k] = std::move(*hit);
      ++hits_;
    } else {
      bool duplicate = false;  // the same run twice in one batch runs once
      for (size_t j : todo) duplicate = duplicate || keys[j] == keys[k];
      if (!duplicate) todo.push_back(k);
    }
  }
  if (!todo.empty() && rank_place().size > 1) {
    run_over_ranks(requests, keys, todo, stage, out);
  } else if (!todo.empty()) {
    ProgressLine line(stage);
    std::vector<double> fraction(todo.size(), 0.0);
    std::atomic<size_t> next{0};
    std::mutex progress_lock;
    std::exception_ptr failure;
    const auto report = [&](size_t slot, double f) {
      std::lock_guard<std::mutex> guard(progress_lock);
      fraction[slot] = f;
      double done = 0.0;
      size_t finished = 0;
      for (double x : fraction) {
        done += x;
        finished += x >= 1.0;
      }
      line.update(done / static_cast<double>(fraction.size()),
                  std::to_string(finished) + " of " + std::to_string(fraction.size()) + " done");
    };
    const auto worker = [&] {
      for (size_t slot; (slot = next++) < todo.size();) {
        try {
          const size_t k = todo[slot];
          SimulatedCurve c = simulate(requests[k], [&](double f) { report(slot, std::min(f, 0.99)); });
          cache_.store(keys[k], c);
          report(slot, 1.0);
          std::lock_guard<std::mutex> guard(lock_);
          ++ran_;
          wall_s_ += c.wall_s;
          out[k] = std::move(c);
        } catch (...) {
          std::lock_guard<std::mutex> guard(progress_lock);
          if (!failure) failure = std::current_exception();
          next = todo.size();
        }
      }
    };
    std::vector<std::thread> threads;
    for (int j = 0; j < std::min<int>(jobs_, static_cast<int>(todo.size())); ++j)
      threads.emplace_back(worker);
    for (auto& t : threads) t.join();
    line.finish();
    if (failure) std::rethrow_exception(failure);
  }
  for (size_t k = 0; k < requests.size(); ++k)  // duplicates within the batch
    if (out[k].curve.strain.empty())
      for (size_t j = 0; j < k; ++j)
        if (keys[j] == keys[k]) {
          out[k] = out[j];
          break;
        }
  return out;
}

}  // namespace gf::diagnosis
