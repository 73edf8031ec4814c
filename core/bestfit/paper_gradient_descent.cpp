#include "core/bestfit/paper_gradient_descent.h"

#include <algorithm>

#include "core/bestfit/active_set_descent.h"
#include "core/bestfit/fit_objective.h"
#include "core/bestfit/height_target.h"
#include "core/bestfit/least_squares_reciprocal.h"

namespace voussoir {
namespace {

// One Armijo backtracking search along -gradient (Panozzo Eq. 20), at most
// 40 halvings from `trial_step`. Returns the accepted step (0: none), with
// the accepted densities and f in the outputs.
double backtrack_along_gradient(const ForceDiagramTopology& topology, FitObjective& objective,
                                const Eigen::VectorXd& densities, const Eigen::VectorXd& gradient,
                                const Eigen::VectorXd& loads, const Eigen::VectorXd& targets, double energy,
                                double trial_step, Eigen::VectorXd& trial_densities, double& trial_energy) {
  const double slope = -gradient.squaredNorm();
  for (int halving = 0; halving < 40; ++halving, trial_step /= 2) {
    trial_densities = densities - trial_step * gradient;
    floor_force_densities(trial_densities, topology);
    if (!objective.set_force_densities(trial_densities, loads, targets)) continue;
    trial_energy = objective.energy(targets);
    if (trial_energy <= energy + 1e-4 * trial_step * slope) return trial_step;
  }
  return 0;
}

}  // namespace

PaperGradientDescentResult paper_gradient_descent(
    const ForceDiagramTopology& topology, const LeastSquaresReciprocal& diagrams, const HeightTarget& target,
    const LoadsOfSurface& loads_of, FitObjective& objective, double initial_energy, Eigen::MatrixX2d& plan,
    Eigen::MatrixX2d& dual, Eigen::VectorXd& densities, Eigen::VectorXd& heights,
    const PaperGradientDescentOptions& options) {
  PaperGradientDescentResult result;
  double step = -1;
  GainWindow gain_window(options.stop.window, options.stop.relative_gain);
  HausdorffStop hausdorff_stop(options.stop);
  result.stop_reason = StopReason::StepLimit;
  for (int iteration = 0; iteration < options.max_iterations; ++iteration) {
    if (!report_progress(options.progress, iteration / double(options.max_iterations), "descent")) {
      result.cancelled = true;
      result.stop_reason = StopReason::Cancelled;
      result.message = cancelled_message();
      return result;
    }
    const Eigen::VectorXd loads = loads_of(plan, heights);
    const Eigen::VectorXd targets = target.heights(plan);
    if (!objective.set_force_densities(densities, loads, targets)) {
      result.message = "the equilibrium matrix became singular during the descent";
      return result;
    }
    const double energy = objective.energy(targets);
    if (!(energy > options.absolute_tolerance * initial_energy)) {
      result.stop_reason = StopReason::Fitted;
      break;
    }
    const Eigen::VectorXd gradient = objective.gradient(targets);
    // The first trial: a tenth of the largest w over the largest partial
    // derivative, then twice the last accepted step.
    const double first_trial =
        step > 0 ? 2 * step : 0.1 * densities.cwiseAbs().maxCoeff() / std::max(gradient.cwiseAbs().maxCoeff(), 1e-300);
    Eigen::VectorXd trial_densities;
    double trial_energy = energy;
    const double accepted = backtrack_along_gradient(topology, objective, densities, gradient, loads, targets, energy,
                                                     first_trial, trial_densities, trial_energy);
    if (!(accepted > 0)) {
      result.stop_reason = StopReason::Stationary;
      break;
    }
    step = accepted;
    densities = trial_densities;
    heights = objective.heights();
    diagrams.iterate(plan, dual, densities);  // Panozzo Eq. 22
    ++result.iterations;
    const double decrease = energy - trial_energy;
    const bool window_stalled = gain_window.record(trial_energy);
    if (hausdorff_stop.record(result.iterations, plan, heights)) {
      result.stop_reason = StopReason::ConvergedHausdorff;
      break;
    }
    if (decrease < options.relative_tolerance * trial_energy || window_stalled) {
      result.stop_reason = StopReason::ConvergedGain;
      break;
    }
  }
  result.window_gain = gain_window.gain();
  result.success = true;
  return result;
}

}  // namespace voussoir
