#include "core/bestfit/moving_plan_descent.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <memory>

#include "core/bestfit/fit_objective.h"
#include "core/bestfit/lbfgs_direction.h"
#include "core/bestfit/loads_jacobian.h"

namespace voussoir {
namespace {

// One evaluation of f at u = log w: V(w), z(w) and the targets there.
struct PlanState {
  Eigen::VectorXd log_densities;  // #E (meaningful on Gamma)
  Eigen::MatrixX2d plan;          // #V by 2
  Eigen::VectorXd heights, targets;
  double energy = 0;
  double smallest_area = 0;
};

class PlanProblem {
 public:
  PlanProblem(const std::vector<std::vector<int>>& faces, const Eigen::MatrixX2i& edges,
              const std::vector<bool>& in_form, const std::vector<bool>& supported, const HeightTarget& target,
              FitObjective& objective, const Eigen::MatrixX2d& support_plan, const Eigen::VectorXd& support_heights,
              const Eigen::MatrixX2d& anchor, double plan_weight)
      : faces_(faces), edges_(edges), in_form_(in_form), supported_(supported), target_(target),
        objective_(objective), support_plan_(support_plan), support_heights_(support_heights), anchor_(anchor),
        plan_weight_(plan_weight) {
    find_enclosed_support_groups();
  }

  Eigen::VectorXd densities(const Eigen::VectorXd& log_densities) const {
    Eigen::VectorXd w = Eigen::VectorXd::Zero(log_densities.size());
    for (Eigen::Index e = 0; e < w.size(); ++e)
      if (in_form_[static_cast<size_t>(e)])
        w(e) = std::exp(log_densities(e));
    return w;
  }

  // Factorises K(w) and solves for x, y and z; false when K is singular or the result not finite.
  bool evaluate(const Eigen::VectorXd& log_densities, const Eigen::VectorXd& loads, PlanState& state) {
    const Eigen::Index n = support_plan_.rows();
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    const Eigen::VectorXd w = densities(log_densities);
    state.log_densities = log_densities;
    state.plan.resize(n, 2);
    if (groups_.empty()) {
      if (!objective_.set_force_densities(w, zero, support_plan_.col(0))) return false;
      state.plan.col(0) = objective_.heights();
      if (!objective_.resolve(zero, support_plan_.col(1))) return false;
      state.plan.col(1) = objective_.heights();
    } else if (!solve_plan_with_groups(w, state.plan)) {
      return false;
    }
    if (!objective_.set_force_densities(w, loads, support_heights_)) return false;
    state.heights = objective_.heights();
    if (!state.plan.allFinite() || !state.heights.allFinite()) return false;
    state.targets = target_.heights(state.plan);
    return measure(state);
  }

  // Heights for new loads with the factorisation of the last evaluation (the state's w).
  bool reheight(const Eigen::VectorXd& loads, PlanState& state) {
    if (!objective_.resolve(loads, support_heights_)) return false;
    state.heights = objective_.heights();
    return state.heights.allFinite() && measure(state);
  }

  // Heights again with the loads of the state's own surface (one round of the
  // loads' fixed point, no factorisation): a step is judged by the surface it
  // makes under its own weight, so the loads cannot run away (a steeper
  // surface weighs more and rises further).
  bool reload(const LoadsOfSurface& loads_of, PlanState& state) {
    if (!objective_.resolve(loads_of(state.plan, state.heights), support_heights_)) return false;
    state.heights = objective_.heights();
    if (!state.heights.allFinite()) return false;
    return measure(state);
  }

  // Rounds of reload until the heights change by less than `tolerance` of
  // their largest (at most `rounds`): f of the state under its own weight.
  bool settle(const LoadsOfSurface& loads_of, PlanState& state, int rounds, double tolerance) {
    for (int round = 0; round < rounds; ++round) {
      const Eigen::VectorXd before = state.heights;
      if (!reload(loads_of, state)) return false;
      if ((state.heights - before).cwiseAbs().maxCoeff() <= tolerance * state.heights.cwiseAbs().maxCoeff()) break;
    }
    return true;
  }

  bool measure(PlanState& state) const {
    const Eigen::Index n = state.plan.rows();
    state.energy = 0;
    for (Eigen::Index v = 0; v < n; ++v) {
      if (!supported_[static_cast<size_t>(v)]) state.energy += std::pow(state.heights(v) - state.targets(v), 2);
      if (!supported_[static_cast<size_t>(v)] || moves_[static_cast<size_t>(v)])
        state.energy += plan_weight_ * (state.plan.row(v) - anchor_.row(v)).squaredNorm();
    }
    state.smallest_area = smallest_face_area(state.plan, faces_);
    return std::isfinite(state.energy);
  }

  // grad_u f at the state of the last evaluate (its factorisation is still in
  // the objective). With loads_of the loads follow the surface: dp/dz, dp/dx
  // and dp/dy (loads_jacobian.h) enter the adjoints,
  //     (K - dp/dz)^T lambda_z = 2 r,  K lambda_x = -2 r dH/dx + 2 mu (x - A_x) + (dp/dx)^T lambda_z.
  Eigen::VectorXd gradient(const PlanState& state, double difference_step, const LoadsOfSurface* loads_of,
                           const LoadProbes& probes) const {
    const Eigen::Index n = state.plan.rows();
    Eigen::VectorXd residual = state.heights - state.targets;
    Eigen::MatrixX2d slope = Eigen::MatrixX2d::Zero(n, 2);
    for (int axis = 0; axis < 2; ++axis) {
      Eigen::MatrixX2d ahead = state.plan, behind = state.plan;
      ahead.col(axis).array() += difference_step;
      behind.col(axis).array() -= difference_step;
      slope.col(axis) = (target_.heights(ahead) - target_.heights(behind)) / (2 * difference_step);
    }
    for (Eigen::Index v = 0; v < n; ++v)
      if (supported_[static_cast<size_t>(v)]) residual(v) = 0;
    Eigen::SparseMatrix<double> load_slopes[3];  // dp/dz, dp/dx, dp/dy
    if (loads_of) {
      const Eigen::VectorXd loads = (*loads_of)(state.plan, state.heights);
      load_slopes[0] = loads_jacobian([&](const Eigen::VectorXd& z) { return (*loads_of)(state.plan, z); },
                                      state.heights, loads, probes);
      for (int axis = 0; axis < 2; ++axis) {
        Eigen::MatrixX2d moved = state.plan;
        load_slopes[1 + axis] = loads_jacobian(
            [&](const Eigen::VectorXd& c) {
              moved.col(axis) = c;
              return (*loads_of)(moved, state.heights);
            },
            state.plan.col(axis), loads, probes);
      }
    }
    const Eigen::VectorXd adjoint_z = objective_.adjoint(2 * residual, loads_of ? &load_slopes[0] : nullptr);
    Eigen::MatrixX2d plan_source(n, 2);
    for (int axis = 0; axis < 2; ++axis) {
      plan_source.col(axis) =
          -2 * residual.cwiseProduct(slope.col(axis)) +
          2 * plan_weight_ * (state.plan.col(axis) - anchor_.col(axis));
      if (loads_of) plan_source.col(axis) += load_slopes[1 + axis].transpose() * adjoint_z;
    }
    for (Eigen::Index v = 0; v < n; ++v)
      if (supported_[static_cast<size_t>(v)] && !moves_[static_cast<size_t>(v)]) plan_source.row(v).setZero();
    Eigen::VectorXd adjoint_x, adjoint_y;
    if (groups_.empty()) {
      adjoint_x = objective_.solve(plan_source.col(0));
      adjoint_y = objective_.solve(plan_source.col(1));
    } else {
      // A group moves as one: its sources add up at its representative, whose
      // adjoint every member shares.
      for (Eigen::Index v = 0; v < n; ++v)
        if (representative_[v] != v) plan_source.row(representative_[v]) += plan_source.row(v);
      adjoint_x = plan_objective_->solve(plan_source.col(0));
      adjoint_y = plan_objective_->solve(plan_source.col(1));
      for (Eigen::Index v = 0; v < n; ++v)
        if (representative_[v] != v)
          adjoint_x(v) = adjoint_x(representative_[v]), adjoint_y(v) = adjoint_y(representative_[v]);
    }
    const Eigen::VectorXd w = densities(state.log_densities);
    Eigen::VectorXd g = Eigen::VectorXd::Zero(edges_.rows());
    for (Eigen::Index e = 0; e < edges_.rows(); ++e) {
      if (!in_form_[static_cast<size_t>(e)]) continue;
      const int a = edges_(e, 0), b = edges_(e, 1);
      const double gw = -((adjoint_z(a) - adjoint_z(b)) * (state.heights(a) - state.heights(b)) +
                          (adjoint_x(a) - adjoint_x(b)) * (state.plan(a, 0) - state.plan(b, 0)) +
                          (adjoint_y(a) - adjoint_y(b)) * (state.plan(a, 1) - state.plan(b, 1)));
      g(e) = gw * w(e);
    }
    return g;
  }

 private:
  const std::vector<std::vector<int>>& faces_;
  const Eigen::MatrixX2i& edges_;
  const std::vector<bool>& in_form_;
  const std::vector<bool>& supported_;
  const HeightTarget& target_;
  FitObjective& objective_;
  Eigen::MatrixX2d support_plan_;
  Eigen::VectorXd support_heights_;
  Eigen::MatrixX2d anchor_;
  double plan_weight_;
  // Supported vertices joined by supported edges and enclosed by faces (a
  // pillar, a supported curve or hole inside the domain): Gamma*'s cycle around
  // such a group closes only if the group takes no net horizontal reaction, so
  // in plan it translates rigidly with the diagram until its reactions balance.
  std::vector<std::vector<int>> groups_;
  std::vector<Eigen::Index> representative_;  // #V: first vertex of its group, else itself
  std::vector<bool> moves_;                   // #V: a supported vertex of a group
  std::unique_ptr<FitObjective> plan_objective_;  // the plan's K, each group one unknown

  void find_enclosed_support_groups() {
    const int n = static_cast<int>(supported_.size());
    representative_.resize(static_cast<size_t>(n));
    for (int v = 0; v < n; ++v) representative_[v] = v;
    moves_.assign(static_cast<size_t>(n), false);
    std::vector<bool> on_boundary(static_cast<size_t>(n), false);
    std::map<std::pair<int, int>, int> uses;
    for (const auto& face : faces_)
      for (size_t k = 0; k < face.size(); ++k) {
        const int a = face[k], b = face[(k + 1) % face.size()];
        ++uses[{std::min(a, b), std::max(a, b)}];
      }
    for (const auto& [edge, count] : uses)
      if (count == 1) on_boundary[edge.first] = on_boundary[edge.second] = true;

    std::vector<int> parent(static_cast<size_t>(n));
    for (int v = 0; v < n; ++v) parent[v] = v;
    auto root = [&](int x) {
      while (parent[x] != x) x = parent[x] = parent[parent[x]];
      return x;
    };
    for (Eigen::Index e = 0; e < edges_.rows(); ++e)
      if (supported_[edges_(e, 0)] && supported_[edges_(e, 1)]) parent[root(edges_(e, 0))] = root(edges_(e, 1));
    std::map<int, std::vector<int>> members;
    std::vector<bool> touches_boundary(static_cast<size_t>(n), false);
    for (int v = 0; v < n; ++v)
      if (supported_[v]) {
        members[root(v)].push_back(v);
        if (on_boundary[v]) touches_boundary[root(v)] = true;
      }
    for (auto& [group_root, group] : members)
      if (!touches_boundary[group_root]) groups_.push_back(group);
    if (groups_.empty()) return;
    std::vector<bool> plan_supported = supported_;
    for (const auto& group : groups_) {
      for (int v : group) representative_[v] = group.front(), moves_[v] = true;
      plan_supported[group.front()] = false;
    }
    Eigen::MatrixX2i mapped = edges_;
    for (Eigen::Index e = 0; e < edges_.rows(); ++e)
      for (int c = 0; c < 2; ++c) mapped(e, c) = static_cast<int>(representative_[edges_(e, c)]);
    plan_objective_ = std::make_unique<FitObjective>(n, mapped, plan_supported);
  }

  // K'(w) x = f(w): every group one unknown (its representative) carrying its
  // members at their offsets d_i from it; the offsets enter the right-hand side
  // as w_e d_i.
  bool solve_plan_with_groups(const Eigen::VectorXd& w, Eigen::MatrixX2d& plan) {
    const Eigen::Index n = support_plan_.rows();
    Eigen::MatrixX2d offsets_load = Eigen::MatrixX2d::Zero(n, 2);
    for (Eigen::Index e = 0; e < edges_.rows(); ++e) {
      if (w(e) == 0) continue;
      for (int c = 0; c < 2; ++c) {
        const int member = edges_(e, c), other = edges_(e, 1 - c);
        if (!moves_[static_cast<size_t>(member)] || moves_[static_cast<size_t>(other)]) continue;
        const Eigen::RowVector2d offset = support_plan_.row(member) - support_plan_.row(representative_[member]);
        offsets_load.row(other) += w(e) * offset;
        offsets_load.row(representative_[member]) -= w(e) * offset;
      }
    }
    if (!plan_objective_->set_force_densities(w, offsets_load.col(0), support_plan_.col(0))) return false;
    plan.col(0) = plan_objective_->heights();
    if (!plan_objective_->resolve(offsets_load.col(1), support_plan_.col(1))) return false;
    plan.col(1) = plan_objective_->heights();
    for (Eigen::Index v = 0; v < n; ++v)
      if (representative_[v] != v)
        plan.row(v) = plan.row(representative_[v]) + support_plan_.row(v) - support_plan_.row(representative_[v]);
    return true;
  }
};

double plan_diagonal(const Eigen::MatrixX2d& plan) {
  return (plan.colwise().maxCoeff() - plan.colwise().minCoeff()).norm();
}

}  // namespace

double smallest_face_area(const Eigen::MatrixX2d& plan, const std::vector<std::vector<int>>& faces) {
  double smallest = std::numeric_limits<double>::infinity();
  for (const auto& face : faces) {
    double twice = 0;
    for (size_t k = 0; k < face.size(); ++k) {
      const int a = face[k], b = face[(k + 1) % face.size()];
      twice += plan(a, 0) * plan(b, 1) - plan(b, 0) * plan(a, 1);
    }
    smallest = std::min(smallest, 0.5 * twice);
  }
  return smallest;
}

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
  PlanProblem problem(faces, edges, in_form, supported, target, objective, plan, heights,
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
  std::deque<Eigen::VectorXd> s_history, y_history;
  Eigen::VectorXd previous_gradient;
  bool pending = false;  // s_history.back() waits for its y
  // A failure inside the loop leaves the last accepted state in plan and heights (its figures are reported).
  auto fail_at_state = [&](const std::string& message) {
    plan = state.plan;
    heights = state.heights;
    return finish(false, message);
  };
  // Drops the L-BFGS memory: the next step is steepest descent.
  auto forget = [&] {
    s_history.clear(), y_history.clear();
    pending = false;
    ++result.restarts;
  };
  const LoadProbes probes = load_probes(static_cast<int>(plan.rows()), faces, supported);
  GainWindow gain_window(options.stop.window, options.stop.relative_gain);
  HausdorffStop hausdorff_stop(options.stop);
  auto record_checkpoint = [&](const PlanState& at) {
    if (options.checkpoint_every <= 0 || options.checkpoints <= 0 || result.iterations % options.checkpoint_every)
      return;
    if (!result.checkpoints.empty() && result.checkpoints.back().step == result.iterations) return;
    if (static_cast<int>(result.checkpoints.size()) == options.checkpoints)
      result.checkpoints.erase(result.checkpoints.begin());
    result.checkpoints.push_back({result.iterations, problem.densities(at.log_densities), at.plan, at.heights});
  };
  result.stop_reason = StopReason::StepLimit;
  for (int iteration = 0; iteration < options.max_iterations; ++iteration) {
    if (!report_progress(options.progress, double(iteration) / options.max_iterations, "descent, plan moving")) {
      result.cancelled = true;
      return finish(false, cancelled_message());
    }
    // Loads of the current surface, then f and its gradient with them.
    // The objective holds the factorisation of the state's w (the last
    // evaluation was the accepted trial) and the plan does not depend on the
    // loads: a solve for z suffices.
    loads = loads_of(state.plan, state.heights);
    if (!problem.reheight(loads, state))
      return fail_at_state("the equilibrium matrix became singular during the moving-plan descent");
    if (options.follow_loads && !problem.settle(loads_of, state, options.load_rounds, 1e-12))
      return fail_at_state("the equilibrium matrix became singular during the moving-plan descent");
    const double energy = state.energy;
    record_checkpoint(state);
    if (!(energy > options.absolute_tolerance * result.initial_energy)) {
      result.stop_reason = StopReason::Fitted;
      break;
    }
    // What one more round of the loads makes of this state: the trials are
    // judged against it, so a fixed point of the loads that has not settled
    // yet does not block every step.
    PlanState reloaded = state;
    if (!problem.reload(loads_of, reloaded))
      return fail_at_state("the equilibrium matrix became singular during the moving-plan descent");
    const Eigen::VectorXd gradient =
        problem.gradient(state, difference_step, options.follow_loads ? &loads_of : nullptr, probes);
    if (pending) {
      const Eigen::VectorXd y = gradient - previous_gradient;
      if (s_history.back().dot(y) > 1e-12 * s_history.back().norm() * y.norm()) {
        y_history.push_back(y);
        if (s_history.size() > 10) s_history.pop_front(), y_history.pop_front();
      } else {
        s_history.pop_back();
      }
    }
    pending = false;
    previous_gradient = gradient;
    Eigen::VectorXd direction = lbfgs_direction(gradient, s_history, y_history);
    double slope = direction.dot(gradient);
    if (!(slope < 0)) {
      s_history.clear(), y_history.clear();
      pending = false;
      direction = -gradient;
      slope = -gradient.squaredNorm();
    }
    if (!(slope < 0)) {
      result.stop_reason = StopReason::Stationary;
      break;
    }
    const bool steepest = s_history.empty();
    const double largest = direction.cwiseAbs().maxCoeff();
    double step = steepest ? options.first_step / largest : 1.0;
    step = std::min(step, options.max_log_step / largest);
    bool accepted = false;
    PlanState trial;
    for (int halving = 0; halving < 40 && !accepted; ++halving, step /= 2) {
      if (!problem.evaluate(state.log_densities + step * direction, loads, trial)) continue;
      const double held_loads_energy = trial.energy;
      if (options.follow_loads ? !problem.settle(loads_of, trial, options.load_rounds, 1e-12)
                               : !problem.reload(loads_of, trial))
        continue;
      if (!(trial.smallest_area > 0 || trial.smallest_area >= state.smallest_area)) {
        ++result.folded_trials;
        continue;
      }
      // Following the loads: Armijo on f under the trial's own weight. Else
      // Armijo with the loads held (what the gradient describes), and no rise
      // under the step's own loads (the gradient does not see the loads move).
      accepted = options.follow_loads ? trial.energy <= energy + 1e-4 * step * slope
                                      : held_loads_energy <= energy + 1e-4 * step * slope &&
                                            trial.energy < reloaded.energy;
    }
    if (!accepted && !steepest) {  // stale pairs: try steepest descent from here
      forget();
      continue;
    }
    if (!accepted) {  // no decrease along steepest descent either: a local minimum
      result.stop_reason = StopReason::Stationary;
      break;
    }
    step *= 2;  // undo the loop's last halving
    s_history.push_back(step * direction);
    pending = true;
    state = trial;
    ++result.iterations;
    const double decrease = reloaded.energy - trial.energy;
    result.energy = trial.energy;
    const bool window_stalled = gain_window.record(trial.energy);
    if (options.observe) options.observe(result.iterations, trial.energy, state.plan, state.heights);
    if (hausdorff_stop.record(result.iterations, state.plan, state.heights)) {
      result.stop_reason = StopReason::ConvergedHausdorff;
      break;
    }
    if (window_stalled) {
      result.stop_reason = StopReason::ConvergedGain;
      break;
    }
    if (decrease < options.relative_tolerance * trial.energy) {
      if (steepest) {
        result.stop_reason = StopReason::Stationary;
        break;
      }
      forget();
    }
  }
  result.window_gain = gain_window.gain();
  if (!result.checkpoints.empty() && result.checkpoints.back().step == result.iterations)
    result.checkpoints.pop_back();  // the final state is the output
  densities = problem.densities(state.log_densities);
  plan = state.plan;
  heights = state.heights;
  for (Eigen::Index v = 0; v < plan.rows(); ++v)
    result.largest_plan_move = std::max(result.largest_plan_move, (plan.row(v) - start_plan.row(v)).norm());
  return finish(true, "");
}

}  // namespace voussoir
