// checkpoint.cpp: the checkpoint's header and its binary state, written and read by one field
// list per struct (Out and In walk the same lists, so what is written is what is read).
#include "tools/io/checkpoint.hpp"

#include <cstring>
#include <fstream>
#include <sstream>
#include <type_traits>

#include "ecs/columns.hpp"
#include "tools/io/atomic_file.hpp"
#include "tools/io/run_identity.hpp"

namespace gf {
namespace {

namespace fs = std::filesystem;

constexpr char kMagic[] = "grainfrac checkpoint\n";

// Appends the bytes of each value: trivially copyable values as they are in memory, strings and
// vectors as a 64-bit count and their elements, a sparse column as its rows and values, tables as
// their column count and columns.
struct Out {
  std::string bytes;
  template <class T>
  requires std::is_trivially_copyable_v<T>
  void operator()(const T& v) { bytes.append(reinterpret_cast<const char*>(&v), sizeof v); }
  void operator()(const std::string& s) {
    (*this)(uint64_t{s.size()});
    bytes.append(s);
  }
  template <class T>
  void operator()(const std::vector<T>& v) {
    (*this)(uint64_t{v.size()});
    if constexpr (std::is_trivially_copyable_v<T>)
      bytes.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
    else
      for (const T& x : v) (*this)(x);
  }
  template <class T>
  void operator()(const SparseColumn<T>& s) {
    (*this)(s.rows);
    (*this)(s.values);
  }
  template <class Table>
  void table(const Table& t) {
    (*this)(uint64_t{column_count<Table>});
    for_each_column(t, *this);
  }
};

// Reads back what Out wrote, checking every length against the bytes left.
struct In {
  std::string_view bytes;
  std::string file;
  size_t at = 0;

  void need(uint64_t n, uint64_t size = 1) {
    if (n > (bytes.size() - at) / size)
      throw CheckpointError(file + ": truncated (the file ends inside the state)");
  }
  template <class T>
  requires std::is_trivially_copyable_v<T>
  void operator()(T& v) {
    need(sizeof v);
    std::memcpy(&v, bytes.data() + at, sizeof v);
    at += sizeof v;
  }
  void operator()(std::string& s) {
    uint64_t n = 0;
    (*this)(n);
    need(n);
    s.assign(bytes.data() + at, n);
    at += n;
  }
  template <class T>
  void operator()(std::vector<T>& v) {
    uint64_t n = 0;
    (*this)(n);
    if constexpr (std::is_trivially_copyable_v<T>) {
      need(n, sizeof(T));
      v.resize(n);
      if (n != 0) std::memcpy(v.data(), bytes.data() + at, n * sizeof(T));  // an empty v's data() may be null
      at += n * sizeof(T);
    } else {
      need(n, sizeof(uint64_t));  // every element takes at least its own count
      v.resize(n);
      for (T& x : v) (*this)(x);
    }
  }
  template <class T>
  void operator()(SparseColumn<T>& s) {
    (*this)(s.rows);
    (*this)(s.values);
  }
  template <class Table>
  void table(Table& t) {
    uint64_t columns = 0;
    (*this)(columns);
    if (columns != column_count<Table>)
      throw CheckpointError(file + ": a table of " + std::to_string(columns) +
                            " columns, this grainfrac's has " + std::to_string(column_count<Table>));
    for_each_column(t, *this);
    if (!lengths_agree(t)) throw CheckpointError(file + ": damaged (a table's columns do not agree)");
  }
};

// The field lists. Each names every member (a structured binding: a member added to the struct
// fails to compile here until it is listed); A is Out (const structs) or In.
template <class A, class N>
void neighbour_fields(A& a, N& n) {
  auto& [skin, position_at_build, wall_point_at_build, contact_bond, lone_bonds, valid, builds,
         max_displacement] = n;
  a(skin), a(position_at_build), a(wall_point_at_build), a(contact_bond), a(lone_bonds), a(valid), a(builds);
  a(max_displacement);
}

template <class A, class S>
void store_fields(A& a, S& s) {
  a.table(s);  // the slot columns
  auto& [force, torque1, torque2, offset, entry, pair_begin, lone_bond_begin, wall_begin] = s;
  (void)force, (void)torque1, (void)torque2;
  a(offset), a(entry), a(pair_begin), a(lone_bond_begin), a(wall_begin);
}

template <class A, class W>
void world_fields(A& a, W& w) {
  auto& [particles, contacts, wall_contacts, bonds, walls, joints, materials, integration, clock, neighbours,
         monitor, store, cracks, bonds_broken_this_step, next_id] = w;
  a.table(particles), a.table(contacts), a.table(wall_contacts), a.table(bonds), a.table(walls),
      a.table(joints);
  a(materials), a(integration), a(clock);
  neighbour_fields(a, neighbours);
  a(monitor);
  store_fields(a, store);
  a(cracks), a(bonds_broken_this_step), a(next_id);
}

template <class A, class G>
void genesis_fields(A& a, G& g) {
  auto& [balls_placed, balls_carved, floaters_found, floaters_removed, balls, bonds, porosity_ball_volume,
         porosity_mean_radius, coordination, bonds_per_ball, locked_in_stress, installed_stress, radius_scale,
         residual_stress, unbalanced_ratio, settle_steps, steps, settled, settle_end, phases] = g;
  a(balls_placed), a(balls_carved), a(floaters_found), a(floaters_removed), a(balls), a(bonds);
  a(porosity_ball_volume), a(porosity_mean_radius), a(coordination), a(bonds_per_ball), a(locked_in_stress);
  a(installed_stress), a(radius_scale), a(residual_stress), a(unbalanced_ratio), a(settle_steps), a(steps);
  a(settled), a(settle_end), a(phases);
}

template <class A, class S>
void specimen_fields(A& a, S& s) {
  auto& [kind, area, volume, analytic_young, analytic_young_gauge, genesis, joints] = s;
  a(kind), a(area), a(volume), a(analytic_young), a(analytic_young_gauge);
  genesis_fields(a, genesis);
  a(joints);
}

template <class A, class T>
void test_fields(A& a, T& t) {
  auto& [result, top, bottom, start_step, band, gauge, tensile, shear, cracks_seen, past_peak] = t;
  auto& [history, peak_stress, strain_at_peak, initial_height, area, stop_reason] = result;
  a(history), a(peak_stress), a(strain_at_peak), a(initial_height), a(area), a(stop_reason);
  a(top), a(bottom), a(start_step);
  auto& [band_balls, r0, cx, cy] = band;
  a(band_balls), a(r0), a(cx), a(cy);
  auto& [gauge_balls, z0, z0_mean, z0_spread] = gauge;
  a(gauge_balls), a(z0), a(z0_mean), a(z0_spread);
  a(tensile), a(shear), a(cracks_seen), a(past_peak);
}

// The case's progress; the peak snapshot is given apart (CaseProgress holds it only if the scene
// writes VTK snapshots: then an empty one stands in).
template <class A, class P, class K>
void progress_fields(A& a, P& p, K& peak) {
  auto& [specimen, world, test, optional_peak, start_profile, genesis_s, test_s] = p;
  (void)optional_peak;
  auto& [profile_z, profile_bonds_per_ball, profile_balls] = start_profile;
  a(profile_z), a(profile_bonds_per_ball), a(profile_balls);
  specimen_fields(a, specimen);
  world_fields(a, world);
  test_fields(a, test);
  auto& [peak_world, peak_cracks, peak_stress] = peak;
  a.table(peak_world.particles), a.table(peak_world.bonds), a(peak_cracks), a(peak_stress);
  a(genesis_s), a(test_s);
}

// "key value\n" lines and "key N\n" + N bytes + "\n" blocks of the header.
std::string header_text(const CheckpointHeader& h) {
  std::ostringstream t;
  t << kMagic << "format " << h.format << "\nversion " << h.version << "\nscene_hash " << h.scene_hash
    << "\nsource " << h.source.size() << '\n'
    << h.source << "\nscene " << h.scene_text.size() << '\n'
    << h.scene_text << "\nstate\n";
  return t.str();
}

std::string read_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw CheckpointError(file.string() + ": no checkpoint there (the run wrote none yet, or it finished)");
  std::ostringstream all;
  all << in.rdbuf();
  return all.str();
}

// Parses the header; leaves `at` at the first byte of the state.
CheckpointHeader parse_header(std::string_view bytes, const std::string& file, size_t& at) {
  const auto fail = [&](const std::string& why) { return CheckpointError(file + ": " + why); };
  if (bytes.substr(0, sizeof kMagic - 1) != kMagic) throw fail("not a grainfrac checkpoint");
  at = sizeof kMagic - 1;
  const auto line = [&](const std::string& key) {
    const size_t end = bytes.find('\n', at);
    if (end == std::string_view::npos || bytes.substr(at, key.size() + 1) != key + " ")
      throw fail("damaged header (expected '" + key + "')");
    std::string value(bytes.substr(at + key.size() + 1, end - at - key.size() - 1));
    at = end + 1;
    return value;
  };
  const auto block = [&](const std::string& key) {
    const size_t n = std::stoull(line(key));
    if (n > bytes.size() - at || bytes.substr(at + n, 1) != "\n") throw fail("damaged header (" + key + ")");
    std::string value(bytes.substr(at, n));
    at += n + 1;
    return value;
  };
  CheckpointHeader h;
  try {
    h.format = std::stoi(line("format"));
    if (h.format != kCheckpointFormat)
      throw fail("checkpoint format " + std::to_string(h.format) + ", this grainfrac reads format " +
                 std::to_string(kCheckpointFormat));
    h.version = line("version");
    h.scene_hash = line("scene_hash");
    h.source = block("source");
    h.scene_text = block("scene");
  } catch (const std::logic_error& e) {  // stoi/stoull on a damaged number
    if (dynamic_cast<const CheckpointError*>(&e)) throw;
    throw fail("damaged header");
  }
  if (bytes.substr(at, 6) != "state\n") throw fail("damaged header (expected 'state')");
  at += 6;
  return h;
}

}  // namespace

fs::path checkpoint_file(const fs::path& staging) { return staging / "checkpoint.gfck"; }

void write_checkpoint(const fs::path& file, const CheckpointHeader& header, const CaseProgress& progress) {
  Out out;
  out.bytes = header_text(header);
  const PeakSnapshot none;
  out(progress.peak.has_value());
  progress_fields(out, progress, progress.peak ? *progress.peak : none);
  out(fnv1a(out.bytes));
  write_file_atomically(file, out.bytes);
}

CheckpointHeader read_checkpoint_header(const fs::path& file) {
  const std::string bytes = read_file(file);
  size_t at = 0;
  return parse_header(bytes, file.string(), at);
}

CaseProgress read_checkpoint(const fs::path& file, CheckpointHeader* header) {
  const std::string bytes = read_file(file);
  size_t at = 0;
  const CheckpointHeader h = parse_header(bytes, file.string(), at);
  if (h.version != GRAINFRAC_VERSION)
    throw CheckpointError(file.string() + ": written by grainfrac " + h.version + ", this is " +
                          GRAINFRAC_VERSION);
  if (bytes.size() < at + sizeof(uint64_t)) throw CheckpointError(file.string() + ": truncated (no state)");
  uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + bytes.size() - sizeof stored, sizeof stored);
  const std::string_view body(bytes.data(), bytes.size() - sizeof stored);
  if (fnv1a(body) != stored) throw CheckpointError(file.string() + ": damaged (its checksum does not match)");
  In in{body, file.string(), at};
  CaseProgress p;
  bool has_peak = false;
  in(has_peak);
  PeakSnapshot peak;
  progress_fields(in, p, peak);
  if (has_peak) p.peak = std::move(peak);
  if (in.at != body.size()) throw CheckpointError(file.string() + ": damaged (bytes left after the state)");
  if (header) *header = h;
  return p;
}

}  // namespace gf
