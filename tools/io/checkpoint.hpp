// checkpoint.hpp: a case's state part way through its compression test, on disk, so that a
// killed run goes on from it (`grainfrac run --resume DIR`) to the bitwise identical result.
// What it holds (CaseProgress): the specimen figures, the whole world (every table, column by
// column as each table declares them, ecs/columns.hpp; the clock, integration settings,
// materials, neighbour state, force store, crack catalogue and the stability monitor's
// counters), the test's own state (history so far, peak, break counts, band and gauge:
// tools/lab/compression_protocol.hpp), the bonds per ball along the height at the start of the
// test and the "peak" snapshot, plus the wall time spent so far.
// Format: a text header ("grainfrac checkpoint", the format version, the program version, the
// scene hash (tools/io/run_identity.hpp), the scene's source and its resolved text), then the
// binary state in this machine's byte order, then a 64-bit FNV-1a checksum of everything before
// it. A checkpoint of another format, version or scene, a truncated one or one whose checksum
// fails is refused with the reason (CheckpointError). Written atomically (temporary name and
// rename, tools/io/atomic_file.hpp), so a kill while writing leaves the previous checkpoint.
// A compile-time count of the members of World and of each struct saved (structured bindings)
// makes a member added later fail to compile here until it is saved too.
#pragma once
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

#include "ecs/world.hpp"
#include "scenes/specimen_builder.hpp"
#include "tools/lab/compression_protocol.hpp"
#include "tools/lab/height_profile.hpp"

namespace gf {

inline constexpr int kCheckpointFormat = 3;  // 2: sparse columns (bond normals, joint planes of rows),
                                             // 3: genesis stages (GenesisReport::phases)

// A checkpoint that cannot be used; what() says why. Bad input: exit code 2.
struct CheckpointError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// The balls and bonds at the highest stress sampled, and the crack count then (the "peak" VTK).
struct PeakSnapshot {
  World world;  // particles and bonds only
  size_t cracks = 0;
  double stress = -1.0;
};

// Everything run_case carries through the compression test.
struct CaseProgress {
  Specimen specimen;
  World world;
  CompressionState test;
  std::optional<PeakSnapshot> peak;      // if the scene writes VTK snapshots
  HeightProfile start_profile;           // bonds per ball along the height at the start of loading
  double genesis_s = 0.0, test_s = 0.0;  // wall time spent so far
};

// The header: what the checkpoint is of.
struct CheckpointHeader {
  int format = kCheckpointFormat;
  std::string version;     // GRAINFRAC_VERSION of the run that wrote it
  std::string scene_hash;  // run_identity.hpp
  std::string source;      // the scene's source file (SceneDescription::source_file)
  std::string scene_text;  // write_scene of the resolved scene
};

// The checkpoint file in a run's staging folder.
std::filesystem::path checkpoint_file(const std::filesystem::path& staging);

void write_checkpoint(const std::filesystem::path& file, const CheckpointHeader& header,
                      const CaseProgress& progress);
// Reads the header only; throws CheckpointError (missing file, not a checkpoint, other format).
CheckpointHeader read_checkpoint_header(const std::filesystem::path& file);
// Reads the whole checkpoint; throws CheckpointError (as above, another version, truncated,
// checksum).
CaseProgress read_checkpoint(const std::filesystem::path& file, CheckpointHeader* header = nullptr);

}  // namespace gf
