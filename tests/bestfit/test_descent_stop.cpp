// When best-fit's descent stops (core/bestfit/descent_stop.h): the gain
// window's arithmetic, every stop reason reached on a small dome, and the
// report that says so (the command's stderr line: tests/cli/test_cli_bestfit.cpp).

#include "core/bestfit/descent_stop.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/bestfit/scene_bestfit.h"
#include "core/input_error.h"
#include "core/scene_io.h"

namespace voussoir {
namespace {

TEST(GainWindow, ConvergedOnlyWhenTheWindowGainedLessThanTheTolerance) {
  GainWindow window(2, 0.1);
  EXPECT_FALSE(window.record(100));
  EXPECT_FALSE(window.record(95));
  EXPECT_EQ(window.gain(), -1);           // fewer than window + 1 values
  EXPECT_FALSE(window.record(80));        // 100 -> 80: 20 % over 2 steps
  EXPECT_DOUBLE_EQ(window.gain(), 0.2);
  EXPECT_TRUE(window.record(90));         // 95 -> 90: 5.26 % < 10 %
  EXPECT_TRUE(window.record(85));         // 80 -> 85 rose: no gain at all
  window.clear();
  EXPECT_FALSE(window.record(1));
  EXPECT_EQ(window.gain(), -1);
  GainWindow off(0, 0.5);
  for (int k = 0; k < 10; ++k) EXPECT_FALSE(off.record(1));
}

TEST(StopReason, NamesAndConvergence) {
  EXPECT_STREQ(stop_reason_name(StopReason::ConvergedGain), "converged_gain");
  EXPECT_STREQ(stop_reason_name(StopReason::StepLimit), "step_limit");
  EXPECT_STREQ(stop_reason_name(StopReason::Cancelled), "cancelled");
  for (StopReason reason : {StopReason::ConvergedGain, StopReason::ConvergedHausdorff, StopReason::Stationary,
                            StopReason::Fitted})
    EXPECT_TRUE(is_converged(reason)) << stop_reason_name(reason);
  for (StopReason reason : {StopReason::StepLimit, StopReason::Cancelled, StopReason::Failed})
    EXPECT_FALSE(is_converged(reason)) << stop_reason_name(reason);
}

// A dome on a generated lattice; `options` are more fields of the block.
Scene dome(const std::string& options) {
  return parse_scene(R"json({"vertices": [], "bestfit": {
      "target": {"formula": "0.5*(1 - x^2)*(1 - y^2)*(0.8 + 0.2*x)"},
      "domain": {"rectangle": [-1, -1, 1, 1], "spacing": 0.25},
      "supports": {"boundary": "all"})json" + options + "}}",
                     "dome.json");
}

TEST(DescentStop, StepLimitIsReportedAsNotConverged) {
  Scene scene = dome(R"(, "max_iterations": 3, "gauss_newton_polish": 0)");
  const BestFitResult result = solve_scene_bestfit(scene, "dome.json");
  ASSERT_TRUE(result.success) << result.message;
  EXPECT_EQ(result.iterations, 3);
  EXPECT_EQ(result.stop_reason, StopReason::StepLimit);
  EXPECT_FALSE(scene.report["converged"].get<bool>());
  EXPECT_EQ(scene.report["stop_reason"].get<std::string>(), "step_limit");
  EXPECT_NE(step_limit_summary(result).find("step limit after 3 descent steps"), std::string::npos);
}

TEST(DescentStop, GainWindowEndsTheDescentBeforeItsBudget) {
  // Window 5, tolerance 90 %: the first 5 steps at one active set that do not
  // divide f by 10 end the L-BFGS phase; no polish follows.
  Scene scene = dome(R"(, "max_iterations": 1000, "gauss_newton_polish": 0, "stop_window": 5, "stop_gain": 0.9)");
  const BestFitResult result = solve_scene_bestfit(scene, "dome.json");
  ASSERT_TRUE(result.success) << result.message;
  EXPECT_EQ(result.stop_reason, StopReason::ConvergedGain);
  EXPECT_TRUE(scene.report["converged"].get<bool>());
  EXPECT_EQ(scene.report["stop_reason"].get<std::string>(), "converged_gain");
  EXPECT_GE(result.iterations, 5);
  EXPECT_LT(result.iterations, 1000);
  EXPECT_GE(result.window_gain, 0.0);
  EXPECT_LT(result.window_gain, 0.9);
  EXPECT_EQ(step_limit_summary(result), "");
}

TEST(DescentStop, HausdorffMeasuredEveryFewStepsEndsTheDescent) {
  // d_H every 4 steps; it stops when d_H fell by less than 99 % since the last
  // measurement, so at a multiple of 4 (the second measurement at the latest).
  Scene scene = dome(R"(, "max_iterations": 1000, "gauss_newton_polish": 0, "stop_window": 0,
      "stop_hausdorff_every": 4, "stop_hausdorff_gain": 0.99)");
  const BestFitResult result = solve_scene_bestfit(scene, "dome.json");
  ASSERT_TRUE(result.success) << result.message;
  EXPECT_EQ(result.stop_reason, StopReason::ConvergedHausdorff);
  EXPECT_EQ(scene.report["stop_reason"].get<std::string>(), "converged_hausdorff");
  EXPECT_EQ(result.iterations % 4, 0);
  EXPECT_LE(result.iterations, 8);
}

TEST(DescentStop, EveryMethodReportsWhyItStopped) {
  for (const char* method : {"lbfgs", "gauss-newton", "moving-plan", "gradient-descent", "ceres"}) {
    Scene scene = dome(std::string(R"(, "max_iterations": 40, "gauss_newton_polish": 0, "method": ")") + method + "\"");
    const BestFitResult result = solve_scene_bestfit(scene, "dome.json");
    ASSERT_TRUE(result.success) << method << ": " << result.message;
    const std::string reason = scene.report["stop_reason"].get<std::string>();
    EXPECT_EQ(scene.report["converged"].get<bool>(), is_converged(result.stop_reason)) << method;
    EXPECT_EQ(reason, stop_reason_name(result.stop_reason)) << method;
    EXPECT_NE(reason, "failed") << method;
    if (reason == "step_limit") EXPECT_GE(result.iterations, 40) << method;
    if (reason != "step_limit") EXPECT_GT(result.iterations, 0) << method;
  }
}

// The moving-plan descent ends on its window, its budget or a steepest-descent
// step that gains nothing (a small gain after an L-BFGS step drops the memory);
// with and without the loads following the surface, the fit stands and the
// last pass needs no checkpoint on this dome.
TEST(DescentStop, MovingPlanEndsOnlyOnASteepestStepOrTheWindow) {
  for (const char* follow : {"false", "true"}) {
    Scene scene = dome(std::string(R"(, "max_iterations": 200, "method": "moving-plan", "follow_loads": )") + follow);
    const BestFitResult result = solve_scene_bestfit(scene, "dome.json");
    ASSERT_TRUE(result.success) << follow << ": " << result.message;
    EXPECT_TRUE(result.stop_reason == StopReason::ConvergedGain || result.stop_reason == StopReason::Stationary ||
                result.stop_reason == StopReason::StepLimit || result.stop_reason == StopReason::Fitted)
        << stop_reason_name(result.stop_reason);
    EXPECT_GT(result.iterations, 0);
    // A gain stop is the window's: f fell by less than 3e-3 over the last 50 steps, never one step's small gain.
    if (result.stop_reason == StopReason::ConvergedGain) {
      EXPECT_GE(result.iterations, DescentStopOptions().window);
      EXPECT_GE(result.window_gain, 0);
      EXPECT_LE(result.window_gain, DescentStopOptions().relative_gain);
    }
    EXPECT_EQ(scene.report["fallback_step"].get<int>(), -1);
    EXPECT_EQ(scene.report["restarts"].get<int>(), result.moving_plan.restarts);
    EXPECT_LE(result.max_relative_residual, 1e-6);
    EXPECT_LT(result.final_energy, result.initial_energy);
  }
}

TEST(DescentStop, CancelledIsItsOwnReason) {
  Scene scene = dome("");
  SceneBestFitOverrides overrides;
  overrides.progress = [](double, const std::string& stage) { return stage != "descent"; };
  try {
    solve_scene_bestfit(scene, "dome.json", overrides);
    ADD_FAILURE() << "a cancelled fit succeeded";
  } catch (const NumericalFailure& failure) {
    EXPECT_NE(std::string(failure.what()).find("descent steps (cancelled)"), std::string::npos) << failure.what();
  }
}

}  // namespace
}  // namespace voussoir
