// atomic_file.hpp: writing a file so that it is either complete or absent. The bytes go to a
// temporary name in the target's own folder (NAME.tmp-HOST-PID-N, N counting per process, so
// concurrent writers never share one, not even processes of two hosts on one shared file
// system); every write, the fsync and the close are checked; then the temporary is renamed over
// the target, which rename(2) does atomically within one file system. On any failure the
// temporary is removed and OutputError names the target and the reason ("No space left on
// device", "File too large"); the target keeps what it held before.
#pragma once
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace gf {

// A file that could not be written (or a folder that could not be made or replaced).
struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// "cannot write FILE: what" with errno's text.
OutputError output_error(const std::filesystem::path& file, const std::string& what, int error_number);

// Writes `bytes` to `file` atomically (see the header); creates the parent folder if needed.
void write_file_atomically(const std::filesystem::path& file, std::string_view bytes);

}  // namespace gf
