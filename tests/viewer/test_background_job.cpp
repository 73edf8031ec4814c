// The viewer's worker thread (app/viewer/background_job.h): a job reports
// progress and its stage, Cancel stops it at its next progress report (the
// solver really stops, the window does not wait for it to finish its work),
// and a cancelled job's result is dropped.

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "app/viewer/background_job.h"

using namespace voussoir;
using namespace voussoir::viewer;

namespace {

bool wait_until_done(BackgroundJob& job, double seconds) {
  const auto start = std::chrono::steady_clock::now();
  while (job.running()) {
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > seconds) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

struct Collected {
  JobOutcome outcome = JobOutcome::Failed;
  Scene result;
  std::string message;
};

Collected collect_finished(BackgroundJob& job) {
  Collected collected;
  EXPECT_TRUE(wait_until_done(job, 10)) << "the job did not stop";
  EXPECT_TRUE(job.collect(collected.outcome, collected.result, collected.message));
  return collected;
}

}  // namespace

TEST(BackgroundJob, FinishedJobHandsOverItsResult) {
  BackgroundJob job;
  Scene input;
  input.vertices = Eigen::MatrixX3d::Zero(3, 3);
  job.start("double", input, [](const Scene& in, BackgroundJob::State& state) {
    const ProgressCallback progress = state.callback();
    Scene out = in;
    for (int step = 0; step < 10; ++step) EXPECT_TRUE(progress(step / 10.0, "step"));
    out.vertices.setConstant(2.0);
    return out;
  });
  const Collected done = collect_finished(job);
  EXPECT_EQ(done.outcome, JobOutcome::Succeeded) << done.message;
  ASSERT_EQ(done.result.num_vertices(), 3);
  EXPECT_EQ(done.result.vertices(2, 2), 2.0);
  EXPECT_FALSE(job.active());
}

TEST(BackgroundJob, CancelStopsTheLoopAndDropsTheResult) {
  BackgroundJob job;
  std::atomic<int> iterations{0};
  job.start("endless", Scene{}, [&iterations](const Scene& in, BackgroundJob::State& state) {
    const ProgressCallback progress = state.callback();
    // Would run for ~100 s unless it is told to stop.
    for (int step = 0; step < 100000; ++step) {
      if (!progress(-1, "iterating")) break;
      ++iterations;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    Scene out = in;
    out.vertices = Eigen::MatrixX3d::Ones(1, 3);
    return out;
  });
  while (iterations < 5) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  EXPECT_TRUE(job.running());
  EXPECT_EQ(job.stage(), "iterating");
  job.cancel();
  EXPECT_TRUE(job.cancelling() || !job.running());
  const Collected done = collect_finished(job);
  EXPECT_LT(iterations.load(), 100000);
  EXPECT_EQ(done.outcome, JobOutcome::Cancelled);
  EXPECT_EQ(done.message, "cancelled");
  EXPECT_EQ(done.result.num_vertices(), 0) << "a cancelled job's result must not be handed over";
}

TEST(BackgroundJob, FailureCarriesTheMessage) {
  BackgroundJob job;
  job.start("failing", Scene{}, [](const Scene&, BackgroundJob::State&) -> Scene {
    throw std::runtime_error("no support: the target cannot stand");
  });
  const Collected done = collect_finished(job);
  EXPECT_EQ(done.outcome, JobOutcome::Failed);
  EXPECT_EQ(done.message, "no support: the target cannot stand");
}
