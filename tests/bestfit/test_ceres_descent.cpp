// The Ceres best-fit descent (core/bestfit/ceres_descent.h) runs silently:
// Ceres' glog warnings never reach stderr, in-process or from the command line.

#include "core/bestfit/ceres_descent.h"

#include <ceres/gradient_problem.h>
#include <ceres/gradient_problem_solver.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <regex>
#include <string>

#include "core/bestfit/scene_bestfit.h"
#include "core/scene_io.h"
#include "tests/support/run_voussoir.h"

namespace voussoir {
namespace {

// A glog line ("W1213 02:04:44.020468  3276 polynomial.cc:203] ...") or
// glog's banner for an uninitialised logger.
bool has_glog_output(const std::string& text) {
  static const std::regex glog_line(R"((^|\n)[IWEF]\d{4,8} \d\d:\d\d:\d\d\.\d+ +\d+ [^ \]]+:\d+\])");
  return std::regex_search(text, glog_line) || text.find("before InitGoogleLogging") != std::string::npos;
}

// f(x) = -x0 - x1: linear along every search line, so the Wolfe line search's
// cubic interpolation has a constant derivative and Ceres' polynomial.cc warns
// through glog whatever logging_type says.
struct LinearFunction final : ceres::FirstOrderFunction {
  int NumParameters() const override { return 2; }
  bool Evaluate(const double* x, double* cost, double* gradient) const override {
    *cost = -x[0] - x[1];
    if (gradient) gradient[0] = gradient[1] = -1;
    return true;
  }
};

TEST(CeresDescent, BestFitLeavesCeresWarningsOffStderr) {
  if (std::getenv("GLOG_minloglevel") || std::getenv("GLOG_v")) GTEST_SKIP() << "glog messages requested";
  Scene scene = read_scene(std::string(VOUSSOIR_SOURCE_DIR) + "/examples/bestfit/spiral.json");
  SceneBestFitOverrides overrides;
  overrides.method = "ceres";
  testing::internal::CaptureStderr();
  const BestFitResult result = solve_scene_bestfit(scene, "spiral.json", overrides);
  // The warnings SILENT does not cover, in the same process after the descent.
  double x[2] = {1, 1};
  ceres::GradientProblemSolver::Options options;
  options.logging_type = ceres::SILENT;
  options.max_num_iterations = 5;
  ceres::GradientProblemSolver::Summary summary;
  ceres::Solve(options, ceres::GradientProblem(new LinearFunction), x, &summary);
  const std::string captured = testing::internal::GetCapturedStderr();
  ASSERT_TRUE(result.success) << result.message;
  EXPECT_FALSE(has_glog_output(captured)) << captured;
  EXPECT_GT(summary.iterations.size(), 1u);  // the line search ran (and interpolated)
}

TEST(CeresDescent, CommandLineCeresRunPrintsNoGlogLines) {
  const std::string scene = std::string(VOUSSOIR_SOURCE_DIR) + "/examples/bestfit/spiral.json";
  const std::string output = testing::TempDir() + "ceres_descent_spiral.json";
  const test_support::CommandRun run =
      test_support::run_voussoir("bestfit '" + scene + "' -o '" + output + "' --method ceres");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_FALSE(has_glog_output(run.output)) << run.output;
  std::remove(output.c_str());
}

}  // namespace
}  // namespace voussoir
