#include "core/parallel_jobs.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <numeric>
#include <system_error>
#include <thread>

namespace voussoir {

ParallelJobsResult run_parallel_jobs(const std::vector<std::function<void()>>& jobs, const std::vector<double>& costs,
                                     const ParallelJobsOptions& options) {
  std::vector<size_t> order(jobs.size());
  std::iota(order.begin(), order.end(), size_t(0));
  // Longest first (stable: equal costs keep their order), so that the last
  // jobs taken are short and the two threads end close together.
  std::stable_sort(order.begin(), order.end(), [&costs](size_t a, size_t b) { return costs[a] > costs[b]; });
  std::vector<std::exception_ptr> errors(jobs.size());
  std::atomic<size_t> next{0};
  std::atomic<int> helper_jobs{0};
  const auto work = [&](bool helper) {
    for (size_t at; (at = next.fetch_add(1)) < order.size();) {
      try {
        jobs[order[at]]();
      } catch (...) {
        errors[order[at]] = std::current_exception();
      }
      if (helper) helper_jobs.fetch_add(1);
    }
  };
  ParallelJobsResult result;
  const double total = std::accumulate(costs.begin(), costs.end(), 0.0);
  std::thread helper;
  if (jobs.size() > 1 && total >= options.min_cost_for_thread && std::thread::hardware_concurrency() > 1) {
    try {
      helper = std::thread(work, true);
      result.threads = 2;
    } catch (const std::system_error&) {
      // No thread to be had (a process limit): the caller's thread does all.
    }
  }
  work(false);
  if (helper.joinable()) helper.join();
  result.jobs_on_helper = helper_jobs.load();
  for (const std::exception_ptr& error : errors)
    if (error) std::rethrow_exception(error);
  return result;
}

ParallelJobsResult run_parallel_ranges(size_t n, size_t ranges, const std::function<void(size_t, size_t, size_t)>& fn,
                                       const ParallelJobsOptions& options) {
  ranges = ranges < 1 ? 1 : ranges;
  std::vector<std::function<void()>> jobs;
  jobs.reserve(ranges);
  for (size_t k = 0; k < ranges; ++k) jobs.push_back([&fn, k, n, ranges] { fn(k, n * k / ranges, n * (k + 1) / ranges); });
  return run_parallel_jobs(jobs, std::vector<double>(ranges, static_cast<double>(n) / static_cast<double>(ranges)),
                           options);
}

}  // namespace voussoir
