#pragma once
// Independent jobs shared between the calling thread and one more: each
// thread takes the next job in order until none is left. Given in order of
// decreasing cost, the two threads' loads come out close (the longest job
// first, the short ones filling in). Used where a command's own output is
// the work: serialising a large scene's members (core/scene_io.cpp), whose
// text is 15 MB at 100k vertices and whose cores are otherwise idle then.

#include <cstddef>
#include <functional>
#include <vector>

namespace voussoir {

struct ParallelJobsOptions {
  // Below this total cost (the sum of the jobs' costs, in the caller's unit)
  // the jobs run on the calling thread alone: starting a thread costs about
  // 50 microseconds.
  double min_cost_for_thread = 0;
};

struct ParallelJobsResult {
  int threads = 1;          // threads that ran jobs (1 or 2)
  int jobs_on_helper = 0;   // jobs the second thread ran
};

// Runs every job once; `costs[k]` is job k's estimated cost. Jobs must not
// touch one another's data. An exception thrown by a job is rethrown here
// after both threads have stopped (the first one thrown, by job order).
ParallelJobsResult run_parallel_jobs(const std::vector<std::function<void()>>& jobs, const std::vector<double>& costs,
                                     const ParallelJobsOptions& options = {});

// fn(k, begin, end) for range k of [0, n) cut into `ranges` equal ranges (at least 1),
// taken in turn by the two threads (run_parallel_jobs, each range's cost its
// length): a thread slowed by other work takes fewer ranges instead of
// finishing last. Ranges must not touch one another's data.
ParallelJobsResult run_parallel_ranges(size_t n, size_t ranges, const std::function<void(size_t, size_t, size_t)>& fn,
                                       const ParallelJobsOptions& options = {});

}  // namespace voussoir
