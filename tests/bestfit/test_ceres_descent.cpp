// The Ceres best-fit descent (core/bestfit/ceres_descent.h) runs silently:
// Ceres' glog warnings never reach stderr (from the command line:
// tests/cli/test_cli_bestfit.cpp).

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
  overrides.method = DescentMethod::CeresLineSearch;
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

}  // namespace
}  // namespace voussoir
