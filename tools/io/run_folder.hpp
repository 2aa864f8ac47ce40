// run_folder.hpp: the folder one run writes, staged so that it never holds a mix of two runs.
// A run writes into DIR.partial, a sibling of DIR (so on the same file system), and commit()
// swaps it in at the end: DIR, if there is one, is renamed to DIR.old-PID, DIR.partial to DIR,
// and the old folder removed. Until then DIR keeps the previous run's files untouched whatever
// happens to this run; a run that fails or is killed leaves its files so far and its checkpoint
// in DIR.partial, where `grainfrac run --resume DIR` finds them.
// DIR may be replaced only if it is absent, empty or a run folder (it holds summary.json or
// scene.toml, and no subfolder): anything else is refused before the run starts
// (std::invalid_argument), so a mistyped -o never deletes a folder of other files.
// One run at a time per DIR: the run holds an flock on the staging folder from start to commit,
// and a second run into the same DIR fails at once (OutputError). Creating the staging folder
// and a probe file in it checks that the output can be written before any work is done.
#pragma once
#include <filesystem>

namespace gf {

// DIR.partial for DIR (a trailing '/' ignored).
std::filesystem::path staging_folder_of(const std::filesystem::path& dir);

class RunFolder {
 public:
  enum class Start {
    Fresh,   // a new run: the staging folder is emptied
    Resume,  // continuing a checkpoint: the staging folder must exist and is kept, but for the
             // temporaries of writes cut off by the kill (NAME.tmp-HOST-PID-N, atomic_file.hpp)
  };
  // Claims DIR (see the header). Throws std::invalid_argument if DIR may not be replaced or
  // (Resume) there is no staging folder, OutputError if the staging folder cannot be made,
  // locked or written.
  RunFolder(const std::filesystem::path& dir, Start start);
  RunFolder(RunFolder&& other) noexcept;
  RunFolder& operator=(RunFolder&&) = delete;
  RunFolder(const RunFolder&) = delete;
  ~RunFolder();  // releases the lock (the staging folder stays if not committed)

  const std::filesystem::path& target() const { return target_; }
  const std::filesystem::path& staging() const { return staging_; }
  // Fresh: whether the staging folder held files of an earlier, unfinished run (now removed).
  bool discarded_unfinished() const { return discarded_; }
  // Replaces DIR by the staging folder (see the header); throws OutputError if it cannot.
  void commit();

 private:
  std::filesystem::path target_, staging_;
  int lock_fd_ = -1;
  bool discarded_ = false;
};

}  // namespace gf
