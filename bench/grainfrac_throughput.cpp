// grainfrac_throughput.cpp: whole-run throughput of a bonded specimen under platen loading
// (UCS protocol, paper's platen speed). For each specimen and thread count it prints
// particle-steps/s, interaction updates/s (candidate contacts + intact bonds + wall contacts),
// ms/step and the time per system, and the memory per ball (exact bytes of the world's
// component columns, and the process's peak resident set VmHWM above its start).
// Each case runs in its own child process so that VmHWM is that case's own peak. With
// --interleaved all cases run in one process, round-robin by chunks, and it prints the speed-up
// over the first thread count and the cost per ball-step relative to the first case, each ratio
// taken under the same machine load.
//
// usage: grainfrac_throughput [--case NAME]... [--threads T]... [--steps S] [--interleaved]
//   cases: yade (the Yade peer specimen, file order), yade-sorted (same, Morton-sorted rows),
//          fcc11k, fcc11k-random, fcc100k, fcc100k-random (jittered FCC, sorted / random rows),
//          fcc500 (the same lattice with 500 balls, 0.8 MB of tables: it stays in the core's L2 cache, so
//          its cost per row is the kernels' compute cost without memory traffic), fcc1m (the same
//          lattice with 1,000,188 balls, sorted: the million-ball block, whose row gives the cost
//          per ball-step as Mps/s and the memory per ball, B/ball and HWM/b)
#include <sys/wait.h>
#include <unistd.h>

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <hwy/targets.h>

#include "bench/bench_specimens.hpp"
#include "bench/pair_memory_floor.hpp"
#include "ecs/columns.hpp"
#include "kernels/pair_lanes.hpp"

namespace {

using Clock = std::chrono::steady_clock;

// CPU seconds used by the whole process so far (all threads): robust to other tenants' load.
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// kB value of a /proc/self/status field ("VmHWM", "VmRSS").
long status_kb(const char* field) {
  std::ifstream in("/proc/self/status");
  std::string line;
  const size_t n = std::strlen(field);
  while (std::getline(in, line))
    if (line.compare(0, n, field) == 0 && line[n] == ':') return std::stol(line.substr(n + 1));
  return -1;
}

template <class T>
size_t bytes(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}

// Bytes held by the world's columns, per table.
struct MemoryUse {
  size_t particles, contacts, wall_contacts, bonds, store, neighbours;
  size_t total() const { return particles + contacts + wall_contacts + bonds + store + neighbours; }
};

MemoryUse memory_use(const gf::World& w) {
  const auto& S = w.store;
  const auto& N = w.neighbours;
  return {gf::column_bytes(w.particles),
          gf::column_bytes(w.contacts),
          gf::column_bytes(w.wall_contacts),
          gf::column_bytes(w.bonds),
          gf::column_bytes(S) + bytes(S.offset) + bytes(S.entry),
          bytes(N.position_at_build) + bytes(N.contact_bond) + bytes(N.lone_bonds)};
}

// FNV-1a hash of every ball's position and spin bits: equal hashes = bitwise equal trajectories.
uint64_t state_hash(const gf::World& w) {
  uint64_t h = 1469598103934665603ull;
  auto mix = [&](double v) {
    uint64_t b;
    std::memcpy(&b, &v, sizeof b);
    for (int k = 0; k < 8; ++k) h = (h ^ ((b >> (8 * k)) & 0xff)) * 1099511628211ull;
  };
  for (size_t p = 0; p < w.particles.size(); ++p) {
    const auto& x = w.particles.position[p];
    const auto& o = w.particles.spin[p];
    mix(x.x);
    mix(x.y);
    mix(x.z);
    mix(o.x);
    mix(o.y);
    mix(o.z);
  }
  return h;
}

size_t intact_bonds(const gf::World& w) {
  size_t n = 0;
  for (auto s : w.bonds.state) n += s == gf::BondState::Intact;
  return n;
}

// The specimens by name (bench/bench_specimens.hpp); build returns false if its data file is
// missing.
struct Specimen {
  const char* name;
  bool (*build)(gf::World&);
};
constexpr Specimen kCases[] = {
    {"yade",
     [](gf::World& w) { return gf::bench::yade_paper_specimen(w, gf::bench::yade_paper_path(), false); }},
    {"yade-sorted",
     [](gf::World& w) { return gf::bench::yade_paper_specimen(w, gf::bench::yade_paper_path(), true); }},
    {"fcc500",
     [](gf::World& w) {
       gf::bench::lattice_specimen(w, 5, 5, 5, 1, true);
       return true;
     }},
    {"fcc11k",
     [](gf::World& w) {
       gf::bench::lattice_specimen(w, 14, 14, 14, 1, true);
       return true;
     }},
    {"fcc11k-random",
     [](gf::World& w) {
       gf::bench::lattice_specimen(w, 14, 14, 14, 1, false);
       return true;
     }},
    {"fcc100k",
     [](gf::World& w) {
       gf::bench::lattice_specimen(w, 29, 29, 30, 1, true);
       return true;
     }},
    {"fcc100k-random",
     [](gf::World& w) {
       gf::bench::lattice_specimen(w, 29, 29, 30, 1, false);
       return true;
     }},
    {"fcc1m",
     [](gf::World& w) {
       gf::bench::lattice_specimen(w, 63, 63, 63, 1, true);
       return true;
     }},
};

const Specimen* find_case(const std::string& name) {
  for (const auto& c : kCases)
    if (name == c.name) return &c;
  return nullptr;
}

// Only names that find_case() knows reach here (main checks them first).
bool build_case(const std::string& name, gf::World& w) { return find_case(name)->build(w); }

// CPU seconds of the calling thread; at 1 thread it does all the work, so per-system times
// measured with it do not count the time the thread waited for the CPU.
double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// The timed windows are split into kChunks equal chunks and each figure is that of its fastest
// chunk (its median chunk is printed beside the step time): the build machine is a VM whose
// speed drifts by up to 2x over seconds to minutes, and the fastest chunk is the figure least
// affected by the other tenants.
constexpr int kChunks = 5;

struct Chunk {
  double wall = 0.0, cpu = 0.0;
};

// Steps per chunk for a specimen of n balls: --steps S if given, else about 2e7 ball-steps (at
// least 100 steps), split into kChunks.
uint64_t steps_per_chunk(uint64_t steps_arg, size_t n) {
  const uint64_t steps = steps_arg ? steps_arg : std::max<uint64_t>(100, 20'000'000 / n);
  return std::max<uint64_t>(1, steps / kChunks);
}

// Steps through the systems one by one (as step() does after its first step) in kChunks chunks
// of `per_chunk` steps; t gets each system's thread CPU time per step in the chunk whose systems
// took least in total.
void time_systems(gf::World& w, uint64_t per_chunk, double (&t)[6]) {
  void (*const systems[6])(gf::World&) = {// the order of step()
                                          gf::integrate,
                                          [](gf::World& x) { gf::update_neighbours(x); },
                                          [](gf::World& x) { gf::compute_pair_forces(x); },
                                          gf::record_cracks,
                                          gf::compute_wall_forces,
                                          gf::gather_forces};
  double best_total = 1e300;
  for (int chunk = 0; chunk < kChunks; ++chunk) {
    double c[6] = {0, 0, 0, 0, 0, 0};
    for (uint64_t k = 0; k < per_chunk; ++k)
      for (int s = 0; s < 6; ++s) {
        const double t0 = thread_cpu_seconds();
        systems[s](w);
        c[s] += thread_cpu_seconds() - t0;
      }
    const double total = c[0] + c[1] + c[2] + c[3] + c[4] + c[5];
    if (total < best_total) {
      best_total = total;
      for (int s = 0; s < 6; ++s) t[s] = c[s] / per_chunk;
    }
  }
}

int run_case(const std::string& name, int threads, uint64_t steps_arg) {
  const long rss0 = status_kb("VmRSS");
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  gf::World w;
  if (!build_case(name, w)) {
    std::printf("%-15s  (specimen not available)\n", name.c_str());
    std::fflush(stdout);
    return 0;
  }
  const size_t n = w.particles.size();
  const uint64_t per_chunk = steps_per_chunk(steps_arg, n);
  for (int k = 0; k < 50; ++k) gf::step(w);  // warm-up (includes the first neighbour build)
  const uint64_t builds0 = w.neighbours.builds;
  std::vector<Chunk> chunks(kChunks);
  for (auto& chunk : chunks) {
    const auto t0 = Clock::now();
    const double cpu0 = cpu_seconds();
    for (uint64_t k = 0; k < per_chunk; ++k) gf::step(w);
    chunk = {seconds_since(t0) / per_chunk, (cpu_seconds() - cpu0) / per_chunk};
  }
  std::sort(chunks.begin(), chunks.end(), [](const Chunk& x, const Chunk& y) { return x.wall < y.wall; });
  const double per_step = chunks.front().wall, per_step_cpu = chunks.front().cpu;
  const double median = chunks[kChunks / 2].wall;
  const size_t interactions = w.contacts.size() + intact_bonds(w) + w.wall_contacts.size();
  double t[6] = {0, 0, 0, 0, 0, 0};
  if (threads == 1)
    time_systems(w, per_chunk, t);  // per-system CPU time: meaningful at 1 thread
  else
    for (uint64_t k = 0; k < kChunks * per_chunk; ++k) gf::step(w);  // same trajectory length
  // The peak before the floor pass, whose own copies of the history and slot columns are the
  // benchmark's, not the engine's.
  const long hwm = status_kb("VmHWM");
  double floor = 1e300;  // the pair system's memory floor, thread CPU time per pass (1 thread)
  if (threads == 1) {
    gf::bench::PairMemoryFloor pass(w);
    double sink = pass.pass(w);
    for (int chunk = 0; chunk < kChunks; ++chunk) {
      const double t0 = thread_cpu_seconds();
      for (uint64_t k = 0; k < per_chunk; ++k) sink += pass.pass(w);
      floor = std::min(floor, (thread_cpu_seconds() - t0) / per_chunk);
    }
    if (sink == 42.0) std::printf("#\n");  // keeps the passes from being optimised away
  } else {
    floor = 0.0;
  }
  std::printf(
      "%-15s %2d %7zu %7zu %7zu %6.2f %6.2f %8.3f %8.3f %8.3f %8.2f %8.2f %8.1f %6.1f %6.1f | %5.1f %5.1f "
      "%6.1f %6.1f %5.1f %5.1f %5.1f | %3llu %016llx\n",
      name.c_str(), threads, n, w.contacts.size(), intact_bonds(w), 2.0 * w.contacts.size() / n,
      2.0 * intact_bonds(w) / n, per_step * 1e3, median * 1e3, per_step_cpu * 1e3, n / per_step / 1e6,
      n / per_step_cpu / 1e6, interactions / per_step / 1e6, static_cast<double>(memory_use(w).total()) / n,
      1024.0 * (hwm - rss0) / n, t[0] * 1e6, t[1] * 1e6, t[2] * 1e6, floor * 1e6, t[3] * 1e6, t[4] * 1e6,
      t[5] * 1e6, static_cast<unsigned long long>(w.neighbours.builds - builds0),
      static_cast<unsigned long long>(state_hash(w)));
  const MemoryUse m = memory_use(w);
  const double per = 1.0 / static_cast<double>(n);
  std::printf(
      "#   %s B/ball by table: particles %.0f, contacts %.0f, bonds %.0f, wall contacts %.0f, "
      "force store and CSR %.0f, neighbour state %.0f\n",
      name.c_str(), m.particles * per, m.contacts * per, m.bonds * per, m.wall_contacts * per, m.store * per,
      m.neighbours * per);
  std::fflush(stdout);
  return 0;
}

// --interleaved: every case is built once in this process and stepped in rounds, one chunk per
// (case, thread count) per round, so that the ratios between thread counts and between
// specimen sizes are taken under the same machine load (the VM's speed drifts over seconds to
// minutes, more than the effects measured). The trajectory does not depend on the thread count,
// so one world per case serves every thread count.
int run_interleaved(const std::vector<std::string>& cases, const std::vector<int>& threads,
                    uint64_t steps_arg) {
  struct Case {
    std::string name;
    gf::World world;
    uint64_t per_chunk = 0;
    std::vector<std::vector<double>> chunks;  // [thread count][round]: wall s per step
  };
  std::vector<Case> runs(cases.size());
  for (size_t c = 0; c < cases.size(); ++c) {
    runs[c].name = cases[c];
    if (!build_case(cases[c], runs[c].world)) {
      std::fprintf(stderr, "grainfrac_throughput: specimen %s not available\n", cases[c].c_str());
      return 1;
    }
    runs[c].per_chunk = steps_per_chunk(steps_arg, runs[c].world.particles.size());
    runs[c].chunks.assign(threads.size(), {});
    for (int k = 0; k < 50; ++k) gf::step(runs[c].world);
  }
  std::vector<std::unique_ptr<tbb::task_arena>> arenas;
  for (int t : threads) arenas.push_back(std::make_unique<tbb::task_arena>(t));
  for (int round = 0; round < kChunks; ++round)
    for (auto& r : runs)
      for (size_t t = 0; t < threads.size(); ++t) {
        const auto t0 = Clock::now();
        arenas[t]->execute([&] {
          for (uint64_t k = 0; k < r.per_chunk; ++k) gf::step(r.world);
        });
        r.chunks[t].push_back(seconds_since(t0) / r.per_chunk);
      }
  std::printf(
      "# interleaved: %d rounds, one chunk per case and thread count per round; best and median chunk\n",
      kChunks);
  std::printf("%-15s %2s %7s %9s %9s %9s %12s %14s\n", "case", "th", "balls", "ms/step", "median", "Mps/s",
              "speed-up", "cost vs case 1");
  std::vector<double> first_cost(threads.size());  // s per ball-step of the first case
  for (size_t c = 0; c < runs.size(); ++c)
    for (size_t t = 0; t < threads.size(); ++t) {
      auto v = runs[c].chunks[t];
      std::sort(v.begin(), v.end());
      const double n = static_cast<double>(runs[c].world.particles.size());
      const auto& one = runs[c].chunks[0];
      const double best_first_threads = *std::min_element(one.begin(), one.end());
      const double cost = v.front() / n;
      if (c == 0) first_cost[t] = cost;
      std::printf("%-15s %2d %7.0f %9.3f %9.3f %9.2f %12.2f %14.2f\n", runs[c].name.c_str(), threads[t], n,
                  v.front() * 1e3, v[v.size() / 2] * 1e3, n / v.front() / 1e6, best_first_threads / v.front(),
                  cost / first_cost[t]);
    }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> cases;
  std::vector<int> threads;
  uint64_t steps = 0;
  bool interleaved = false;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--interleaved")
      interleaved = true;
    else if (arg == "--case" && a + 1 < argc)
      cases.push_back(argv[++a]);
    else if (arg == "--threads" && a + 1 < argc)
      threads.push_back(std::atoi(argv[++a]));
    else if (arg == "--steps" && a + 1 < argc)
      steps = std::strtoull(argv[++a], nullptr, 10);
    else {
      std::fprintf(
          stderr,
          "grainfrac_throughput: unknown argument '%s'\n"
          "usage: grainfrac_throughput [--case NAME]... [--threads T]... [--steps S] [--interleaved]\n",
          arg.c_str());
      return 2;
    }
  }
  for (const auto& c : cases)
    if (!find_case(c)) {
      std::fprintf(stderr, "grainfrac_throughput: unknown case '%s' (expected one of:", c.c_str());
      for (const auto& k : kCases) std::fprintf(stderr, " %s", k.name);
      std::fprintf(stderr, ")\n");
      return 2;
    }
  if (cases.empty()) cases = {"yade", "yade-sorted", "fcc11k", "fcc100k"};
  if (threads.empty()) threads = {1, 2};
  for (int t : threads)
    if (t < 1) {
      std::fprintf(stderr, "grainfrac_throughput: --threads expects a positive integer\n");
      return 2;
    }
  std::printf("# simd: %s, %zu double%s per vector (the pair kernel's lanes; compiled:",
              gf::lanes::target_name(), gf::lanes::width(), gf::lanes::width() == 1 ? "" : "s");
  for (int64_t t = gf::lanes::compiled_targets(); t != 0; t &= t - 1)
    std::printf(" %s", hwy::TargetName(t & -t));
  std::printf(")\n");
  if (interleaved) return run_interleaved(cases, threads, steps);
  std::printf(
      "# The timed window is 5 chunks; figures are those of the fastest chunk (median: the median chunk's "
      "ms/step).\n"
      "# ms/step: wall time per step; cpu-ms: process CPU time per step (all threads);\n"
      "# Mps/cpus: million particle-steps per CPU-second (per-core rate); Mps/s: million particle-steps/s; "
      "Mint/s: million interaction\n"
      "# updates/s (candidate contacts + intact bonds + wall contacts); B/ball: bytes of the world's\n"
      "# columns per ball; HWM/ball: peak RSS above start per ball; us per system (thread CPU time,\n"
      "# 1 thread only): integrate, neighbours, pairs (contacts and bonds), pair memory floor (the pair "
      "system's bytes moved\n"
      "# without its arithmetic, bench/pair_memory_floor.hpp), cracks, walls, gather; rb: rebuilds in the "
      "timed window;\n"
      "# state hash: FNV-1a of all positions and spins at the end (equal = bitwise-equal run)\n");
  std::printf(
      "%-15s %2s %7s %7s %7s %6s %6s %8s %8s %8s %8s %8s %8s %6s %6s | %5s %5s %6s %6s %5s %5s %5s | %3s "
      "%s\n",
      "case", "th", "balls", "contact", "bonds", "c/ball", "b/ball", "ms/step", "median", "cpu-ms", "Mps/s",
      "Mps/cpus", "Mint/s", "B/ball", "HWM/b", "integ", "nbr", "pairs", "floor", "crack", "wall", "gathr",
      "rb", "state hash");
  std::fflush(stdout);
  for (const auto& c : cases)
    for (int t : threads) {
      const pid_t pid = fork();  // one process per case: VmHWM is that case's own peak
      if (pid == 0) {
        try {
          _exit(run_case(c, t, steps));
        } catch (const std::exception& e) {
          std::fprintf(stderr, "grainfrac_throughput: %s\n", e.what());
          _exit(1);
        }
      }
      int status = 0;
      waitpid(pid, &status, 0);
      if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        std::fprintf(stderr, "grainfrac_throughput: case %s failed\n", c.c_str());
        return 1;
      }
    }
  return 0;
}
