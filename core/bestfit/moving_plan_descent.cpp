#include "core/bestfit/moving_plan_descent.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>

#include "core/bestfit/fit_objective.h"
#include "core/bestfit/lbfgs_direction.h"

namespace voussoir {
namespace {

double plan_diagonal(const Eigen::MatrixX2d& plan) {
  return (plan.colwise().maxCoeff() - plan.colwise().minCoeff()).norm();
}

// A search direction and its slope d . grad f.
struct SearchDirection {
  Eigen::VectorXd direction;
  double slope = 0;
  bool steepest = false;  // -grad f (no L-BFGS pair)
};

// L-BFGS on grad_u f, 10 pairs (lbfgs_direction.h). A step's pair waits for
// the gradient at its end; a pair without positive curvature is dropped.
class LbfgsMemory {
 public:
  static constexpr size_t kPairs = 10;

  SearchDirection direction(const Eigen::VectorXd& gradient) {
    if (pending_) {
      const Eigen::VectorXd y = gradient - previous_gradient_;
      if (s_.back().dot(y) > 1e-12 * s_.back().norm() * y.norm()) {
        y_.push_back(y);
        if (s_.size() > kPairs) s_.pop_front(), y_.pop_front();
      } else {
        s_.pop_back();
      }
    }
    pending_ = false;
    previous_gradient_ = gradient;
    SearchDirection search;
    search.direction = lbfgs_direction(gradient, s_, y_);
    search.slope = search.direction.dot(gradient);
    if (!(search.slope < 0)) {  // the pairs give no descent direction: steepest descent
      s_.clear(), y_.clear();
      search.direction = -gradient;
      search.slope = -gradient.squaredNorm();
    }
    search.steepest = s_.empty();
    return search;
  }
  void accepted(const Eigen::VectorXd& step) {
    s_.push_back(step);
    pending_ = true;
  }
  // Drops the memory: the next step is steepest descent.
  void forget() {
    s_.clear(), y_.clear();
    pending_ = false;
  }

 private:
  std::deque<Eigen::VectorXd> s_, y_;
  Eigen::VectorXd previous_gradient_;
  bool pending_ = false;  // s_.back() waits for its y
};

// Backtracking from the first trial step (first_step for steepest descent, 1
// for L-BFGS, never more than max_log_step in any log w), at most 40
// halvings. Following the loads: Armijo on f under the trial's own weight.
// Else Armijo with the loads held (what the gradient describes), and no rise
// under the step's own loads (the gradient does not see the loads move),
// against `reloaded`, the same round of the loads at the current state. A
// trial that folds a face is rejected. Returns the accepted step (its state in
// `trial`), or 0.
double line_search(MovingPlanProblem& problem, const LoadsOfSurface& loads_of, const PlanState& state,
                   const Eigen::VectorXd& loads, const PlanState& reloaded, const SearchDirection& search,
                   bool follow_loads, const MovingPlanDescentOptions& options, PlanState& trial,
                   int& folded_trials) {
  const double energy = state.energy;
  const double largest = search.direction.cwiseAbs().maxCoeff();
  double step = search.steepest ? options.first_step / largest : 1.0;
  step = std::min(step, options.max_log_step / largest);
  for (int halving = 0; halving < 40; ++halving, step /= 2) {
    if (!problem.evaluate(state.log_densities + step * search.direction, loads, trial)) continue;
    const double held_loads_energy = trial.energy;
    if (follow_loads ? !problem.settle(loads_of, trial, options.load_rounds, 1e-12) : !problem.reload(loads_of, trial))
      continue;
    if (!(trial.smallest_area > 0 || trial.smallest_area >= state.smallest_area)) {
      ++folded_trials;
      continue;
    }
    const bool accepted = follow_loads ? trial.energy <= energy + 1e-4 * step * search.slope
                                       : held_loads_energy <= energy + 1e-4 * step * search.slope &&
                                             trial.energy < reloaded.energy;
    if (accepted) return step;
  }
  return 0;
}

// The newest `keep` states every `every` accepted steps (and the start).
void record_checkpoint(const MovingPlanProblem& problem, const PlanState& at, int step, int every, int keep,
                       std::vector<MovingPlanCheckpoint>& checkpoints) {
  if (every <= 0 || keep <= 0 || step % every) return;
  if (!checkpoints.empty() && checkpoints.back().step == step) return;
  if (static_cast<int>(checkpoints.size()) == keep) checkpoints.erase(checkpoints.begin());
  checkpoints.push_back({step, problem.densities(at.log_densities), at.plan, at.heights});
}

// The last steps' figures and the stop tests after an accepted step; true
// when the descent ends here (result.stop_reason set).
bool accept_step(double decrease, bool steepest, const PlanState& state, const MovingPlanDescentOptions& options,
                 GainWindow& gain_window, HausdorffStop& hausdorff_stop, LbfgsMemory& memory,
                 MovingPlanDescentResult& result) {
  ++result.iterations;
  result.energy = state.energy;
  const bool window_stalled = gain_window.record(state.energy);
  if (options.observe) options.observe(result.iterations, state.energy, state.plan, state.heights);
  if (hausdorff_stop.record(result.iterations, state.plan, state.heights)) {
    result.stop_reason = StopReason::ConvergedHausdorff;
    return true;
  }
  if (window_stalled) {
    // f higher than `window` steps back has not levelled off: it rose (the
    // line search holds the loads; its steps can raise f under their own).
    result.stop_reason = gain_window.rose() ? StopReason::RoseOverWindow : StopReason::ConvergedGain;
    return true;
  }
  if (decrease < options.relative_tolerance * state.energy) {
    if (steepest) {
      result.stop_reason = StopReason::Stationary;
      return true;
    }
    memory.forget();
    ++result.restarts;
  }
  return false;
}

// The line search holds the loads, so accepted steps can raise f once their
// own loads are applied (Panozzo Fig. 6's saddle with every heuristic: 5.2 ->
// 7.0): when `best`, the state of lowest f under its own loads (after
// `best_step` steps), is lower than the final state's by more than 1e-6 of
// it, it becomes the output, and the checkpoints after it are dropped.
void return_best_if_lower(MovingPlanProblem& problem, const LoadsOfSurface& loads_of, const PlanState& best,
                          int best_step, PlanState& state, MovingPlanDescentResult& result) {
  if (best_step < 0 || best_step >= result.iterations) return;
  // evaluate, not reheight: the last factorisation may be a rejected trial's.
  PlanState final_reloaded;
  if (!problem.evaluate(state.log_densities, loads_of(state.plan, state.heights), final_reloaded)) return;
  if (!(best.energy < (1 - 1e-6) * final_reloaded.energy)) return;
  state = best;
  result.energy = best.energy;
  result.best_step = best_step;
  while (!result.checkpoints.empty() && result.checkpoints.back().step >= best_step) result.checkpoints.pop_back();
}

}  // namespace

MovingPlanDescentResult moving_plan_descent(const std::vector<std::vector<int>>& faces, const Eigen::MatrixX2i& edges,
                                            const std::vector<bool>& in_form, const std::vector<bool>& supported,
                                            const HeightTarget& target, const LoadsOfSurface& loads_of,
                                            FitObjective& objective, const Eigen::MatrixX2d& anchor,
                                            Eigen::VectorXd& densities, Eigen::MatrixX2d& plan,
                                            Eigen::VectorXd& heights, const MovingPlanDescentOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  MovingPlanDescentResult result;
  auto finish = [&](bool success, const std::string& message) {
    result.success = success;
    if (!success) result.stop_reason = result.cancelled ? StopReason::Cancelled : StopReason::Failed;
    result.message = message;
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
  };
  const Eigen::MatrixX2d start_plan = plan;
  MovingPlanProblem problem(faces, edges, in_form, supported, target, objective, plan, heights,
                            anchor.rows() == plan.rows() ? anchor : plan, options.plan_weight);
  const double difference_step = options.difference_step * std::max(plan_diagonal(plan), 1e-300);
  Eigen::VectorXd log_densities = Eigen::VectorXd::Zero(densities.size());
  for (Eigen::Index e = 0; e < densities.size(); ++e)
    if (in_form[static_cast<size_t>(e)]) {
      if (!(densities(e) > 0)) return finish(false, "the moving-plan descent needs every force density of Gamma > 0");
      log_densities(e) = std::log(densities(e));
    }
  PlanState state;
  Eigen::VectorXd loads = loads_of(plan, heights);
  if (!problem.evaluate(log_densities, loads, state))
    return finish(false, "the equilibrium matrix is singular at the start of the moving-plan descent");
  result.initial_energy = result.energy = state.energy;
  // A failure inside the loop leaves the last accepted state in plan and heights (its figures are reported).
  auto fail_at_state = [&] {
    plan = state.plan;
    heights = state.heights;
    return finish(false, "the equilibrium matrix became singular during the moving-plan descent");
  };
  LbfgsMemory memory;
  GainWindow gain_window(options.stop.window, options.stop.relative_gain);
  HausdorffStop hausdorff_stop(options.stop);
  const bool follow = options.follow_loads;
  PlanState best;  // the lowest f under its own loads (return_best_if_lower)
  int best_step = -1;
  result.stop_reason = StopReason::StepLimit;
  for (int iteration = 0; iteration < options.max_iterations; ++iteration) {
    if (!report_progress(options.progress, double(iteration) / options.max_iterations, "descent, plan moving")) {
      result.cancelled = true;
      return finish(false, cancelled_message());
    }
    // Loads of the current surface, then f and its gradient with them. The
    // objective holds the factorisation of the state's w (the last evaluation
    // was the accepted trial) and the plan does not depend on the loads: a
    // solve for z suffices.
    loads = loads_of(state.plan, state.heights);
    if (!problem.reheight(loads, state)) return fail_at_state();
    if (follow && !problem.settle(loads_of, state, options.load_rounds, 1e-12)) return fail_at_state();
    record_checkpoint(problem, state, result.iterations, options.checkpoint_every, options.checkpoints,
                      result.checkpoints);
    if (best_step < 0 || state.energy < best.energy) {
      best = state;
      best_step = result.iterations;
    }
    if (!(state.energy > options.absolute_tolerance * result.initial_energy)) {
      result.stop_reason = StopReason::Fitted;
      break;
    }
    // What one more round of the loads makes of this state: the trials are
    // judged against it, so a fixed point of the loads that has not settled
    // yet does not block every step.
    PlanState reloaded = state;
    if (!problem.reload(loads_of, reloaded)) return fail_at_state();
    const SearchDirection search =
        memory.direction(problem.gradient(state, difference_step, follow ? &loads_of : nullptr));
    if (!(search.slope < 0)) {
      result.stop_reason = StopReason::Stationary;
      break;
    }
    PlanState trial;
    const double step =
        line_search(problem, loads_of, state, loads, reloaded, search, follow, options, trial, result.folded_trials);
    if (step == 0 && !search.steepest) {  // stale pairs: try steepest descent from here
      memory.forget();
      ++result.restarts;
      // The objective holds the last rejected trial's factorisation: the next
      // round's heights and gradient need the state's own.
      if (!problem.evaluate(state.log_densities, loads, state)) return fail_at_state();
      continue;
    }
    if (step == 0) {  // no decrease along steepest descent either: a local minimum
      result.stop_reason = StopReason::Stationary;
      break;
    }
    memory.accepted(step * search.direction);
    state = trial;
    if (accept_step(reloaded.energy - trial.energy, search.steepest, state, options, gain_window, hausdorff_stop,
                    memory, result))
      break;
  }
  result.window_gain = gain_window.gain();
  if (!result.checkpoints.empty() && result.checkpoints.back().step == result.iterations)
    result.checkpoints.pop_back();  // the final state is the output
  return_best_if_lower(problem, loads_of, best, best_step, state, result);
  densities = problem.densities(state.log_densities);
  plan = state.plan;
  heights = state.heights;
  for (Eigen::Index v = 0; v < plan.rows(); ++v)
    result.largest_plan_move = std::max(result.largest_plan_move, (plan.row(v) - start_plan.row(v)).norm());
  return finish(true, "");
}

}  // namespace voussoir
