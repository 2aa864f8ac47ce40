// row_loops.hpp: the loops of every step over rows (balls, pair blocks). With more than one
// thread they are TBB loops. On one thread (`-t 1`, as a study's, calibration's or diagnosis's
// cases run, or a one-thread arena) the body runs once on the whole range: TBB would still split
// it into tasks and run them one after the other, which cost about 4 % of the step at paper size
// (bench/RESULTS.md section 17). The results are the same either way: each row is written by one
// body, and the reductions are exact (a maximum).
#pragma once

#include <cstddef>

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>
#include <tbb/task_arena.h>

namespace gf {

inline bool one_thread() {
  return tbb::this_task_arena::max_concurrency() == 1 ||
         tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism) == 1;
}

// body(range) over [begin, end), chunks of at least `grain` rows.
template <class Body>
void for_row_chunks(size_t begin, size_t end, size_t grain, const Body& body) {
  const tbb::blocked_range<size_t> rows(begin, end, grain);
  if (one_thread())
    body(rows);
  else
    tbb::parallel_for(rows, body);
}

// join of body(range, identity) over the chunks of [begin, end).
template <class T, class Body, class Join>
T reduce_row_chunks(size_t begin, size_t end, size_t grain, const T& identity, const Body& body,
                    const Join& join) {
  const tbb::blocked_range<size_t> rows(begin, end, grain);
  if (one_thread()) return body(rows, identity);
  return tbb::parallel_reduce(rows, identity, body, join);
}

}  // namespace gf
