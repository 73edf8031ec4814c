// When best-fit's descent stops (core/bestfit/descent_stop.h): the gain
// window's arithmetic, every stop reason reached on a small dome, and the
// report that says so (the command's stderr line: tests/cli/test_cli_bestfit.cpp).

#include "core/bestfit/descent_stop.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/bestfit/scene_bestfit.h"
#include "core/input_error.h"
#include "core/scene_io.h"
#include "tests/support/bumps_problem.h"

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
  EXPECT_FALSE(window.rose());            // 95 -> 90
  EXPECT_TRUE(window.record(85));         // 80 -> 85 rose: no gain at all
  EXPECT_TRUE(window.rose());
  EXPECT_DOUBLE_EQ(window.gain(), -0.0625);
  window.clear();
  EXPECT_FALSE(window.rose());
  EXPECT_FALSE(window.record(1));
  EXPECT_EQ(window.gain(), -1);
  GainWindow off(0, 0.5);
  for (int k = 0; k < 10; ++k) EXPECT_FALSE(off.record(1));
}

TEST(RunawayStop, RanAwayOnlyAboveTheFactorTimesTheLowest) {
  RunawayStop stop(10);
  EXPECT_EQ(stop.lowest_step(), -1);
  EXPECT_EQ(stop.record(0, 50), RunawayStop::Seen::Lowest);  // the start
  EXPECT_EQ(stop.record(1, 2), RunawayStop::Seen::Lowest);
  EXPECT_EQ(stop.record(2, 20), RunawayStop::Seen::Higher);   // exactly 10 x: not yet
  EXPECT_EQ(stop.record(3, 20.001), RunawayStop::Seen::RanAway);
  EXPECT_EQ(stop.record(4, std::nan("")), RunawayStop::Seen::RanAway);  // not finite
  EXPECT_EQ(stop.lowest_step(), 1);
  EXPECT_EQ(stop.lowest(), 2);
  EXPECT_EQ(stop.last_step(), 4);
  RunawayStop off(0);
  EXPECT_EQ(off.record(0, 1), RunawayStop::Seen::Lowest);
  EXPECT_EQ(off.record(1, 1e300), RunawayStop::Seen::Higher);
}

// A descent whose start is far from its own loads rises first: until a
// lowest f is `factor` below the start's, only f not finite stops it.
TEST(RunawayStop, OnlyFromAStateFactorTimesBelowTheStart) {
  RunawayStop stop(10);
  EXPECT_EQ(stop.record(0, 0.2), RunawayStop::Seen::Lowest);
  EXPECT_EQ(stop.record(1, 45), RunawayStop::Seen::Higher);
  EXPECT_EQ(stop.record(10, 159), RunawayStop::Seen::Higher);
  EXPECT_EQ(stop.record(40, 0.034), RunawayStop::Seen::Lowest);
  EXPECT_EQ(stop.record(41, 0.35), RunawayStop::Seen::Higher);  // 0.034 is not 10 x below 0.2
  EXPECT_EQ(stop.record(60, 0.02), RunawayStop::Seen::Lowest);  // exactly 10 x below: armed
  EXPECT_EQ(stop.record(61, 0.2001), RunawayStop::Seen::RanAway);
  EXPECT_EQ(stop.lowest_step(), 60);
  RunawayStop dip(10);  // the oculus at spacing 0.067: 0.67 -> 0.47 -> 7.8
  EXPECT_EQ(dip.record(0, 0.67), RunawayStop::Seen::Lowest);
  EXPECT_EQ(dip.record(9, 0.47), RunawayStop::Seen::Lowest);
  EXPECT_EQ(dip.record(17, 7.8), RunawayStop::Seen::Higher);
  EXPECT_EQ(dip.record(18, std::nan("")), RunawayStop::Seen::RanAway);
}

TEST(StopReason, NamesAndConvergence) {
  EXPECT_STREQ(stop_reason_name(StopReason::LoadsRanAway), "loads_ran_away");
  EXPECT_FALSE(is_converged(StopReason::LoadsRanAway));
  EXPECT_STREQ(stop_reason_name(StopReason::ConvergedGain), "converged_gain");
  EXPECT_STREQ(stop_reason_name(StopReason::StepLimit), "step_limit");
  EXPECT_STREQ(stop_reason_name(StopReason::Cancelled), "cancelled");
  EXPECT_STREQ(stop_reason_name(StopReason::RoseOverWindow), "rose_over_window");
  for (StopReason reason : {StopReason::ConvergedGain, StopReason::ConvergedHausdorff, StopReason::Stationary,
                            StopReason::Fitted})
    EXPECT_TRUE(is_converged(reason)) << stop_reason_name(reason);
  for (StopReason reason : {StopReason::StepLimit, StopReason::RoseOverWindow, StopReason::Cancelled, StopReason::Failed})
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

// stop_runaway_factor 1: the first state whose f under its own loads is
// above the lowest so far ends the descent, as loads that run away would
// (factor 10), and the fit is that lowest state: written, in equilibrium
// with its loads, and reported as such.
TEST(DescentStop, LoadsRanAwayReturnsTheLowestState) {
  Scene scene = dome(R"(, "max_iterations": 1000, "gauss_newton_polish": 0, "stop_window": 0, "stop_runaway_factor": 1)");
  const BestFitResult result = solve_scene_bestfit(scene, "dome.json");
  ASSERT_TRUE(result.success) << result.message;
  ASSERT_EQ(result.stop_reason, StopReason::LoadsRanAway) << "f never rose on the dome: " << result.iterations;
  EXPECT_FALSE(scene.report["converged"].get<bool>());
  EXPECT_EQ(scene.report["stop_reason"].get<std::string>(), "loads_ran_away");
  EXPECT_LT(result.iterations, result.active_set.runaway_step);
  EXPECT_EQ(scene.report["runaway_step"].get<int>(), result.active_set.runaway_step);
  EXPECT_GT(result.active_set.runaway_energy, result.active_set.best_energy);
  EXPECT_LE(result.max_relative_residual, 1e-6);
  EXPECT_NE(step_limit_summary(result).find("the loads ran away at descent step"), std::string::npos);
  EXPECT_GT(result.descent_steps, result.iterations);
  EXPECT_EQ(scene.report["descent_steps"].get<int>(), result.descent_steps);

  // The state written is the lowest one, of step `iterations`: the surface of
  // the same descent stopped at that step with the runaway test off.
  Scene stopped = dome(R"(, "max_iterations": )" + std::to_string(result.iterations) +
                       R"(, "gauss_newton_polish": 0, "stop_window": 0, "stop_runaway_factor": 0)");
  const BestFitResult there = solve_scene_bestfit(stopped, "dome.json");
  ASSERT_TRUE(there.success) << there.message;
  EXPECT_EQ(there.stop_reason, StopReason::StepLimit);
  EXPECT_EQ(there.iterations, result.iterations);
  EXPECT_EQ(there.descent_steps, result.iterations);
  EXPECT_FALSE(stopped.report.contains("descent_steps"));
  EXPECT_LE((there.vertices - result.vertices).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LE((there.force_densities - result.force_densities).cwiseAbs().maxCoeff(),
            1e-12 * result.force_densities.cwiseAbs().maxCoeff());

  // The default factor (10) never stops this dome: the keys are absent.
  Scene plain = dome(R"(, "max_iterations": 1000, "gauss_newton_polish": 0, "stop_window": 0)");
  const BestFitResult kept = solve_scene_bestfit(plain, "dome.json");
  ASSERT_TRUE(kept.success) << kept.message;
  EXPECT_NE(kept.stop_reason, StopReason::LoadsRanAway);
  EXPECT_FALSE(plain.report.contains("runaway_step"));
  EXPECT_EQ(kept.active_set.runaway_step, -1);

  // A factor in (0, 1) would stop at once on any state: bad input.
  Scene bad = dome(R"(, "stop_runaway_factor": 0.5)");
  EXPECT_THROW(solve_scene_bestfit(bad, "dome.json"), InputError);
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

// The last pass refused on the moving-plan descent's final state and on its
// newest checkpoints (as when their loads do not settle): it falls back,
// newest first, to the first checkpoint it accepts, and the report describes
// that state: its step, checkpoint_fallback, not converged, no window gain.
BestFitOptions fallback_options(int last_admitted, std::vector<int>& tried) {
  BestFitOptions options;
  options.method = DescentMethod::MovingPlan;
  options.max_iterations = 40;
  options.moving_plan.checkpoint_every = 5;
  options.last_pass_admits = [last_admitted, &tried](int step) {
    tried.push_back(step);
    return step <= last_admitted;
  };
  return options;
}

// What the last pass tries: the final state, then the kept checkpoints below
// it (every 5 steps, the newest 8), newest first, down to `lowest`.
std::vector<int> expected_tries(int final_step, int lowest) {
  std::vector<int> steps{final_step};
  for (int step = (final_step - 1) / 5 * 5; step >= lowest && steps.size() < 9; step -= 5) steps.push_back(step);
  return steps;
}

// Panozzo Fig. 6's saddle (examples/bestfit/saddle_open_edges.json: two
// supported sides, two open) on a lattice of the square at `spacing`, fitted
// by the moving-plan descent, whose accepted steps can raise f under their
// own loads.
BestFitResult moving_plan_saddle(double spacing, int max_iterations, std::vector<int>* tried, Scene* written = nullptr) {
  Scene scene = parse_scene(R"json({"vertices": [], "bestfit": {
      "target": {"formula": "0.6*(1 - y^2) + 0.3*x^2"},
      "domain": {"rectangle": [-1, -1, 1, 1], "spacing": )json" + std::to_string(spacing) + R"json(},
      "supports": {"segments": [[[-1, -1], [1, -1]], [[-1, 1], [1, 1]]], "tolerance": 1e-6},
      "method": "moving-plan", "max_iterations": )json" + std::to_string(max_iterations) + "}}",
                            "saddle.json");
  SceneBestFitOverrides overrides;
  if (tried) overrides.last_pass_admits = [tried](int step) {
      tried->push_back(step);
      return true;
    };
  const BestFitResult result = solve_scene_bestfit(scene, "saddle.json", overrides);
  if (written) *written = scene;
  return result;
}

// The descent's final state higher under its own loads than an earlier one:
// that earlier state is written, and the report, the last pass and its hook
// all count its steps (descent_steps: the steps taken).
TEST(DescentStop, BestStateReturnedIsTheOneReported) {
  std::vector<int> tried;
  Scene scene;
  const BestFitResult result = moving_plan_saddle(0.2, 500, &tried, &scene);
  ASSERT_TRUE(result.success) << result.message;
  const int best = result.moving_plan.best_step;
  ASSERT_GE(best, 0) << "the final state was the lowest here: " << result.iterations << " steps";
  EXPECT_EQ(result.iterations, best);
  EXPECT_GT(result.descent_steps, best);
  EXPECT_EQ(tried, std::vector<int>{best});
  EXPECT_EQ(scene.report["iterations"].get<int>(), best);
  EXPECT_EQ(scene.report["best_step"].get<int>(), best);
  EXPECT_EQ(scene.report["descent_steps"].get<int>(), result.descent_steps);
  EXPECT_LE(result.max_relative_residual, 1e-6);
  // The surface of the descent stopped after that many accepted steps (its
  // budget counts the rounds that dropped the L-BFGS memory too): the same to
  // the last pass's settling of the loads, which starts there from heights not
  // yet refreshed (adjacent steps differ by 5e-3).
  for (int budget = best + 1; budget <= best + 20; ++budget) {
    const BestFitResult there = moving_plan_saddle(0.2, budget, nullptr);
    ASSERT_TRUE(there.success) << there.message;
    if (there.iterations < best) continue;
    EXPECT_EQ(there.iterations, best) << budget;
    EXPECT_EQ(there.moving_plan.best_step, -1) << budget;
    EXPECT_LE((there.vertices - result.vertices).cwiseAbs().maxCoeff(), 1e-4) << budget;
    return;
  }
  ADD_FAILURE() << "no budget up to " << best + 20 << " stops at step " << best;
}

// A window over which f rose is not convergence: rose_over_window, not
// converged, the negative gain reported and warned of.
TEST(DescentStop, MovingPlanWindowOverWhichFRoseIsItsOwnReason) {
  Scene scene;
  const BestFitResult result = moving_plan_saddle(0.125, 500, nullptr, &scene);
  ASSERT_TRUE(result.success) << result.message;
  ASSERT_LT(result.window_gain, 0) << "f did not rise over the last window here: "
                                   << stop_reason_name(result.stop_reason);
  EXPECT_EQ(result.stop_reason, StopReason::RoseOverWindow);
  EXPECT_FALSE(result.converged);
  EXPECT_EQ(scene.report["stop_reason"].get<std::string>(), "rose_over_window");
  EXPECT_FALSE(scene.report["converged"].get<bool>());
  EXPECT_EQ(scene.report["window_gain"].get<double>(), result.window_gain);
  const std::string warning = step_limit_summary(result);
  std::ostringstream rise;
  rise << "not converged: f rose " << -100 * result.window_gain << " % over the last " << result.window_steps;
  EXPECT_NE(warning.find(rise.str()), std::string::npos) << warning;
  if (result.moving_plan.best_step >= 0)
    EXPECT_NE(warning.find("the fit is the state of step " + std::to_string(result.iterations)), std::string::npos)
        << warning;
}

TEST(DescentStop, CheckpointFallbackReportsTheStateItWrote) {
  const test_support::BumpsProblem bumps(0.2);
  std::vector<int> tried;
  const BestFitResult result = best_fit(bumps.input, fallback_options(12, tried));
  ASSERT_TRUE(result.success) << result.message;
  ASSERT_GE(tried.size(), 2u);
  const int final_step = tried.front();
  ASSERT_GT(final_step, 15) << "the descent stopped before its checkpoints past the admitted step";
  EXPECT_EQ(tried, expected_tries(final_step, 10));
  EXPECT_EQ(result.stop_reason, StopReason::CheckpointFallback);
  EXPECT_FALSE(result.converged);
  EXPECT_EQ(result.moving_plan.fallback_step, 10);
  EXPECT_EQ(result.iterations, 10);
  EXPECT_EQ(result.window_gain, -1);
  EXPECT_LE(result.max_relative_residual, 1e-6);
  const double moved = (result.vertices.leftCols<2>() - bumps.input.plan).rowwise().norm().maxCoeff();
  EXPECT_NEAR(result.moving_plan.largest_plan_move, moved, 1e-9 * (1 + moved));

  // Without the refusal the same descent keeps its final state.
  BestFitOptions plain = fallback_options(1000, tried);
  plain.last_pass_admits = nullptr;
  const BestFitResult kept = best_fit(bumps.input, plain);
  ASSERT_TRUE(kept.success) << kept.message;
  EXPECT_EQ(kept.moving_plan.fallback_step, -1);
  EXPECT_EQ(kept.iterations, final_step);
  EXPECT_NE(kept.stop_reason, StopReason::CheckpointFallback);
}

TEST(DescentStop, CheckpointFallbackRefusedEverywhereReportsTheFinalStatesFailure) {
  const test_support::BumpsProblem bumps(0.2);
  std::vector<int> tried;
  const BestFitResult result = best_fit(bumps.input, fallback_options(-1, tried));
  EXPECT_FALSE(result.success);
  ASSERT_FALSE(tried.empty());
  EXPECT_EQ(tried, expected_tries(tried.front(), 0));  // the start is a checkpoint too
  EXPECT_NE(result.message.find("step " + std::to_string(tried.front())), std::string::npos) << result.message;
  EXPECT_EQ(result.moving_plan.fallback_step, -1);
  EXPECT_EQ(result.stop_reason, StopReason::Failed);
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
