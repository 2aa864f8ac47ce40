// specimen_memory.cpp: the machine's memory (MemTotal, the cgroup limit, MemAvailable) against
// the specimen's estimated size (scenes/specimen_memory.hpp).
#include "scenes/specimen_memory.hpp"

#include <cstdio>
#include <fstream>

#include "scenes/specimen_builder.hpp"

namespace gf {
namespace {

struct MachineMemory {
  double total = 0.0, available = 0.0;  // bytes; 0: unknown
};

double meminfo_bytes(const std::string& key) {
  std::ifstream in("/proc/meminfo");
  std::string name, unit;
  double kib = 0.0;
  while (in >> name >> kib) {
    std::getline(in, unit);
    if (name == key + ":") return kib * 1024.0;
  }
  return 0.0;
}

double cgroup_limit_bytes() {  // cgroup v2, then v1; 0 when unlimited or absent
  for (const char* file : {"/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory/memory.limit_in_bytes"}) {
    std::ifstream in(file);
    double limit = 0.0;
    if (in >> limit && limit > 0.0 && limit < 1e18) return limit;  // v1 "unlimited" is ~9.2e18
  }
  return 0.0;
}

MachineMemory machine_memory() {
  MachineMemory m{meminfo_bytes("MemTotal"), meminfo_bytes("MemAvailable")};
  const double limit = cgroup_limit_bytes();
  if (limit > 0.0 && (m.total == 0.0 || limit < m.total)) m.total = limit;
  if (m.available > m.total) m.available = m.total;
  return m;
}

std::string gigabytes(double bytes) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.3g GB", bytes * 1e-9);
  return buf;
}

}  // namespace

SpecimenMemory judge_specimen_memory(const SceneDescription& scene) {
  const SpecimenSize z = estimate_specimen_size(scene);
  const MachineMemory m = machine_memory();
  const char* key = scene.grain.shape == "lattice" ? "grain.lattice_nx" : "packing.radius_min_mm";
  char balls[48];
  std::snprintf(balls, sizeof balls, "%.4g", z.balls);
  const std::string need = std::string("the specimen would have about ") + balls + " balls and need about " +
                           gigabytes(z.bytes) + " (" + std::to_string(static_cast<long>(z.bytes_per_ball)) +
                           " B per ball)";
  SpecimenMemory r;
  const bool too_big = m.total > 0.0 && z.bytes > m.total;
  if (too_big || !z.addressable)
    r.refusal = std::string(key) + ": " + need + ", more than " +
                (too_big ? "this machine's " + gigabytes(m.total) + " of memory"
                         : std::string("the tables' 32-bit row indices address")) +
                " (expected a specimen that fits: fewer or larger balls, or a smaller grain)";
  else if (m.available > 0.0 && z.bytes > m.available)
    r.warning = need + ", more than the " + gigabytes(m.available) + " available now";
  return r;
}

}  // namespace gf
