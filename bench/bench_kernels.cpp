// bench_kernels.cpp: Google Benchmark timings of the step's kernels on a realistic bonded
// packing (the Yade peer specimen, 10,887 balls, ~9.8 candidate contacts and ~9.5 bonds per ball,
// rows Morton-sorted; a jittered FCC lattice of 10,976 balls if that file is absent), loaded by a
// small uniaxial strain (about half of the contacts touching) and random velocities and spins so
// that every branch of the laws runs. Arg = thread count (1, 2).
//
// Beside each kernel it prints the hand-counted flops and bytes per item, and two machine
// references measured here (BM_Triad: memory bandwidth; BM_PeakMulAdd: mul+add throughput
// without FMA, as the determinism flags compile it), so that ns/item reads against the roofline:
// bound = max(bytes / bandwidth, flops / peak).
#include <benchmark/benchmark.h>

#include <memory>
#include <random>
#include <vector>

#include <tbb/global_control.h>

#include "bench/bench_specimens.hpp"
#include "kernels/broadphase.hpp"

namespace {

// Hand counts of the two laws as separate kernels (the pair kernel, kernels/pair_forces.cpp,
// shares a bonded pair's geometry between them, so they overstate it a little): flops
// count +, -, * and comparisons as one; sqrt and div are listed apart (each one instruction of
// ~15-25 cycles; the spin's sine and cosine are a polynomial, counted in the flops). Bytes: per-item columns
// read + written, the three force-store slots (72 B), and the particle data (x, v, w, R: 80 B per ball)
// amortised over the items that share a ball in a sorted packing (~10 per ball). A bond that shares its
// contact row keeps its normal history there (kernels/bond_normal.hpp), so its 24-byte normal is not moved
// twice.
constexpr double kContactFlops = 208, kContactBytes = 89 + 56 + 72 + 16;         // + sqrt, 2 div
constexpr double kBondFlops = 313, kBondBytes = 8 + 1 + 80 + 64 + 64 + 72 + 17;  // + 3 sqrt, 3 div
constexpr double kGatherFlops = 6, kGatherBytes = 4 + 48;  // per incidence: entry + force + torque

double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// The benchmark world, built once: specimen, 2e-4 axial strain (affine), random motion, 20 steps.
gf::World& loaded_specimen() {
  static std::unique_ptr<gf::World> world = [] {
    auto w = std::make_unique<gf::World>();
    if (!gf::bench::yade_paper_specimen(*w, gf::bench::yade_paper_path(), true))
      gf::bench::lattice_specimen(*w, 14, 14, 14, 1, true);
    auto& P = w->particles;
    std::mt19937_64 rng(5);
    for (size_t p = 0; p < P.size(); ++p) {
      P.position[p].z *= 1.0 - 2e-4;
      P.position[p].x *= 1.0 + 0.5e-4;
      P.position[p].y *= 1.0 + 0.5e-4;
      P.velocity[p] = {1e-3 * (unit(rng) - 0.5), 1e-3 * (unit(rng) - 0.5), 1e-3 * (unit(rng) - 0.5)};
      P.spin[p] = {2.0 * (unit(rng) - 0.5), 2.0 * (unit(rng) - 0.5), 2.0 * (unit(rng) - 0.5)};
    }
    w->neighbours.valid = false;
    for (int k = 0; k < 20; ++k) gf::step(*w);
    return w;
  }();
  return *world;
}

void roofline_counters(benchmark::State& state, double items, double flops, double bytes) {
  state.counters["items/s"] = benchmark::Counter(items, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["ns/item"] = benchmark::Counter(
      items * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["flop/item"] = flops;
  state.counters["B/item"] = bytes;
}

// Items = contact rows + bonds (each is one law evaluation); ns/pair = per contact row.
void BM_PairKernel(benchmark::State& state) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, state.range(0));
  gf::World& w = loaded_specimen();
  size_t touching = 0;
  for (double f : w.contacts.normal_force) touching += f > 0.0;
  const auto saved = w.bonds;  // a bond that breaks would stop being timed: restore each batch
  for ([[maybe_unused]] auto _ : state) {
    gf::compute_pair_forces(w);
    if (!w.bonds_broken_this_step.empty()) {
      state.PauseTiming();
      w.bonds = saved;
      state.ResumeTiming();
    }
  }
  const double contacts = static_cast<double>(w.contacts.size());
  const double bonds = static_cast<double>(w.bonds.size());
  roofline_counters(state, contacts + bonds,
                    (kContactFlops * contacts + kBondFlops * bonds) / (contacts + bonds),
                    (kContactBytes * contacts + kBondBytes * bonds) / (contacts + bonds));
  state.counters["ns/pair"] = benchmark::Counter(
      contacts * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["contacts/ball"] = 2.0 * contacts / w.particles.size();
  state.counters["bonds/ball"] = 2.0 * bonds / w.particles.size();
  state.counters["touching"] = static_cast<double>(touching) / contacts;
}

void BM_Gather(benchmark::State& state) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, state.range(0));
  gf::World& w = loaded_specimen();
  for ([[maybe_unused]] auto _ : state) gf::gather_forces(w);
  roofline_counters(state, static_cast<double>(w.store.entry.size()), kGatherFlops, kGatherBytes);
}

void BM_Integrate(benchmark::State& state) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, state.range(0));
  gf::World& w = loaded_specimen();
  gf::World copy = w;  // integrating moves the balls: work on a copy
  for ([[maybe_unused]] auto _ : state) gf::integrate(copy);
  roofline_counters(state, static_cast<double>(w.particles.size()), 60, 200);
}

// Full neighbour rebuild: cell list, candidate pairs, history merge, wall candidates,
// force-store layout and timestep estimate. Items = balls.
void BM_BroadphaseRebuild(benchmark::State& state) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, state.range(0));
  gf::World& w = loaded_specimen();
  for ([[maybe_unused]] auto _ : state) {
    w.neighbours.valid = false;
    gf::update_neighbours(w);
  }
  state.counters["balls/s"] = benchmark::Counter(static_cast<double>(w.particles.size()),
                                                 benchmark::Counter::kIsIterationInvariantRate);
  state.counters["pairs/s"] = benchmark::Counter(static_cast<double>(w.contacts.size()),
                                                 benchmark::Counter::kIsIterationInvariantRate);
  state.counters["ns/ball"] = benchmark::Counter(
      w.particles.size() * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// Candidate-pair search alone (the cell-list part of the rebuild).
void BM_CandidatePairs(benchmark::State& state) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, state.range(0));
  gf::World& w = loaded_specimen();
  gf::PairList pairs;
  for ([[maybe_unused]] auto _ : state)
    gf::find_candidate_pairs(w.particles.position, w.particles.radius, w.neighbours.skin, pairs);
  state.counters["ns/ball"] = benchmark::Counter(
      w.particles.size() * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// Machine reference: STREAM triad a = b + s c over 3 x 32 MB (24 B per element moved, plus
// 8 B write-allocate not counted, as STREAM does).
void BM_Triad(benchmark::State& state) {
  const size_t n = 4u << 20;
  std::vector<double> a(n, 0.0), b(n, 1.0), c(n, 2.0);
  for ([[maybe_unused]] auto _ : state) {
    for (size_t k = 0; k < n; ++k) a[k] = b[k] + 1.5 * c[k];
    benchmark::DoNotOptimize(a.data());
    benchmark::ClobberMemory();
  }
  state.counters["GB/s"] = benchmark::Counter(24.0 * n * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
}

// Machine reference: independent mul+add chains in registers, compiled as the kernels are
// (no FMA contraction). Reports the achievable flop rate of one core. 128 chains are 16 AVX-512
// registers: enough independent work to cover the latency of a multiply and an add (32 chains,
// 4 registers, measured 37.6 GFLOP/s here: latency-bound, not the peak).
void BM_PeakMulAdd(benchmark::State& state) {
  constexpr int kChains = 128;
  double x[kChains];
  for (int k = 0; k < kChains; ++k) x[k] = 1.0 + k * 1e-3;
  const double m = 0.999999, a = 1e-7;
  const int64_t reps = 1 << 16;
  for ([[maybe_unused]] auto _ : state) {
    for (int64_t r = 0; r < reps; ++r)
      for (int k = 0; k < kChains; ++k) x[k] = x[k] * m + a;
    benchmark::DoNotOptimize(x);
  }
  state.counters["GFLOP/s"] =
      benchmark::Counter(2.0 * kChains * reps * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
}

}  // namespace

BENCHMARK(BM_PairKernel)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Gather)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Integrate)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BroadphaseRebuild)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CandidatePairs)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Triad)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PeakMulAdd)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
