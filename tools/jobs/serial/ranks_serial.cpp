// ranks_serial.cpp: tools/jobs/jobs.hpp in a build without MPI: one process, rank 0 of 1.
#include "tools/jobs/jobs.hpp"

namespace gf {

RankPlace rank_place() { return {}; }

RankSession::RankSession(int&, char**&) {}
// Not `= default`: the MPI build's destructor ends MPI, and the one declaration serves both.
RankSession::~RankSession() {}

std::string share_from_coordinator(std::string bytes) { return bytes; }

JobsReport run_jobs(size_t count, const Job& job, const JobsOptions& options) {
  return run_jobs_here(count, job, options);
}

}  // namespace gf
