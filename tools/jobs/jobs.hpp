// jobs.hpp: running N independent jobs (the cases of a study, the simulations of a search) in
// this process or over the ranks of an MPI launch, with the same job function either way.
//
// A job is a function of its index 0..N-1 that either runs (returns ran), finds its work done
// before (returns skipped) or throws (its message is recorded; the other jobs go on). Jobs
// write their results to disk themselves (study cases), or leave a small result in `output`
// (a few numbers, or a calibration run's curve: gather_job_results); nothing else travels
// between ranks.
//
// In one process (built without MPI, or not launched by mpirun/srun) the jobs run in a oneTBB
// arena, `slots` at a time (jobs_local.cpp). Under MPI (tools/jobs/mpi/ranks_mpi.cpp) rank 0
// hands out the next index to whichever rank asks (dynamic assignment: case times differ by
// 3x) and works too; every rank keeps `slots` jobs running, each job using the rank's threads.
// The outcome of every job reaches rank 0, the coordinator, which alone calls `progress` and
// gets the full report; each rank writes its own log, LOG_FOLDER/rank_<r>.log.
//
// Determinism: which rank runs a job changes nothing in it, so the results on disk are the same
// for any rank count; the report lists the jobs in index order, not completion order.
#pragma once
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace gf {

enum class JobResult { ran, skipped, failed };

using Job = std::function<JobResult(size_t, std::string& output)>;  // throws std::exception on failure

struct JobEvent {
  size_t job = 0;
  JobResult result = JobResult::ran;
  std::string error;   // failed: the exception's message
  int rank = 0;        // who ran it
  double seconds = 0;  // its wall time
  std::string output;  // what the job left in `output`
};

// Called on the coordinator after each job, one call at a time: the event, jobs finished so
// far (any outcome) and the total.
using JobProgress = std::function<void(const JobEvent&, size_t, size_t)>;

struct JobsOptions {
  unsigned slots = 0;                // jobs at a time per rank (0: one per core)
  std::filesystem::path log_folder;  // rank logs under MPI (empty: none)
  JobProgress progress;
};

struct JobsReport {
  bool coordinator = true;       // false on ranks other than 0: `events` is empty there
  std::vector<JobEvent> events;  // one per job, in index order (coordinator only)
};

// The place of this process in its launch: rank 0 of 1 unless it is one of several MPI ranks.
struct RankPlace {
  int rank = 0, size = 1;
};
RankPlace rank_place();

// Starts MPI for the life of the object when the process is one rank of an MPI launch (the
// launcher's environment says so), else does nothing; built without MPI it never does.
class RankSession {
 public:
  RankSession(int& argc, char**& argv);
  ~RankSession();
  RankSession(const RankSession&) = delete;
  RankSession& operator=(const RankSession&) = delete;
};

// Runs jobs 0..count-1 here or over the ranks (see above). Every rank must call it with the
// same count.
JobsReport run_jobs(size_t count, const Job& job, const JobsOptions& options);

// Runs jobs 0..count-1 in this process only (jobs_local.cpp).
JobsReport run_jobs_here(size_t count, const Job& job, const JobsOptions& options);

// For jobs that compute a small result instead of writing files: runs result(k) for k in
// 0..count-1 as run_jobs does (`slots` at a time per rank) and returns every result, in index
// order, on every rank. If a job throws, every rank throws its message. `progress`, if given, is
// called on the coordinator as in JobsOptions.
std::vector<std::string> gather_job_results(size_t count, const std::function<std::string(size_t)>& result,
                                            unsigned slots, const JobProgress& progress = {});

// Rank 0's `bytes` on every rank (one process: `bytes`).
std::string share_from_coordinator(std::string bytes);

// Runs one job, turning an exception into a failed event (the message kept).
JobEvent run_one_job(const Job& job, size_t index, int rank);

}  // namespace gf
