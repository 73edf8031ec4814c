// core/parallel_jobs.h: every job runs exactly once, on two threads above the
// cost threshold and on the caller's alone below it, and a job's exception
// reaches the caller after both threads have stopped.

#include "core/parallel_jobs.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>

namespace voussoir {
namespace {

TEST(ParallelJobs, EveryJobRunsOnce) {
  std::vector<std::atomic<int>> runs(50);
  std::vector<std::function<void()>> jobs;
  std::vector<double> costs;
  for (size_t k = 0; k < runs.size(); ++k) {
    jobs.push_back([&runs, k] { runs[k].fetch_add(1); });
    costs.push_back(static_cast<double>(k % 7));
  }
  const ParallelJobsResult result = run_parallel_jobs(jobs, costs, {/*min_cost_for_thread=*/0});
  for (const auto& count : runs) EXPECT_EQ(count.load(), 1);
  EXPECT_EQ(result.threads, std::thread::hardware_concurrency() > 1 ? 2 : 1);
  EXPECT_LE(result.jobs_on_helper, 50);
}

TEST(ParallelJobs, BelowTheThresholdTheCallerRunsAll) {
  const std::thread::id caller = std::this_thread::get_id();
  std::vector<std::thread::id> ran_on(3);
  std::vector<std::function<void()>> jobs;
  for (size_t k = 0; k < ran_on.size(); ++k) jobs.push_back([&ran_on, k] { ran_on[k] = std::this_thread::get_id(); });
  const ParallelJobsResult result = run_parallel_jobs(jobs, {1, 2, 3}, {/*min_cost_for_thread=*/7});
  EXPECT_EQ(result.threads, 1);
  EXPECT_EQ(result.jobs_on_helper, 0);
  for (const std::thread::id id : ran_on) EXPECT_EQ(id, caller);
}

TEST(ParallelJobs, TheFirstJobsExceptionIsRethrownAfterAllRan) {
  std::atomic<int> ran{0};
  std::vector<std::function<void()>> jobs{
      [&] { ran.fetch_add(1); },
      [&] {
        ran.fetch_add(1);
        throw std::runtime_error("second");
      },
      [&] {
        ran.fetch_add(1);
        throw std::logic_error("third");
      },
      [&] { ran.fetch_add(1); }};
  try {
    run_parallel_jobs(jobs, {1, 1, 1, 1});
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& error) {
    EXPECT_STREQ(error.what(), "second");
  }
  EXPECT_EQ(ran.load(), 4);
}

}  // namespace
}  // namespace voussoir
