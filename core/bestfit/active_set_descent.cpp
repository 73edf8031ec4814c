#include "core/bestfit/active_set_descent.h"

#include <Eigen/QR>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <limits>
#include <memory>
#include <vector>

#include "core/bestfit/fit_objective.h"
#include "core/bestfit/lbfgs_direction.h"
#include "core/bestfit/parallel_projector.h"

namespace voussoir {
namespace {

using FieldHistory = std::deque<Eigen::MatrixX2d>;

double field_dot(const Eigen::MatrixX2d& a, const Eigen::MatrixX2d& b) { return (a.array() * b.array()).sum(); }

// Truncated CG on the Gauss-Newton system in the parallel subspace:
// (Pi B^T J^T J B Pi) d = -g / 2; the J products reuse the objective's
// factorisation. Returns Pi d (-g / 2 when CG made no progress).
Eigen::MatrixX2d gauss_newton_direction(const FitObjective& objective, const ParallelProjector& projector,
                                        const Eigen::MatrixX2d& gradient, int cg_iterations) {
  const std::vector<bool>& supported = objective.supported();
  auto normal_times = [&](const Eigen::MatrixX2d& v) {
    Eigen::VectorXd jv = objective.jacobian_times(projector.densities_times(v));
    for (Eigen::Index i = 0; i < jv.size(); ++i)
      if (supported[static_cast<size_t>(i)]) jv(i) = 0;
    return projector.project(projector.densities_transpose_times(objective.jacobian_transpose_times(jv)), 2, false);
  };
  const Eigen::MatrixX2d b = -0.5 * gradient;
  Eigen::MatrixX2d direction = Eigen::MatrixX2d::Zero(b.rows(), 2);
  Eigen::MatrixX2d r = b, p = b;
  double rs = r.squaredNorm();
  const double stop = 1e-4 * rs;
  for (int k = 0; k < cg_iterations && rs > stop; ++k) {
    const Eigen::MatrixX2d ap = normal_times(p);
    const double curvature = field_dot(p, ap);
    if (!(curvature > 0)) break;
    const double alpha = rs / curvature;
    direction += alpha * p;
    r -= alpha * ap;
    const double rs_new = r.squaredNorm();
    p = r + (rs_new / rs) * p;
    rs = rs_new;
  }
  if (direction.squaredNorm() == 0) direction = b;
  return projector.project(direction);
}

// How far a step along density_change may go before an edge that is free
// (in Gamma, not held) reaches zero force, which edge that is (-1: none), and
// the largest relative change of a force density per unit step.
struct StepBound {
  double largest_step = std::numeric_limits<double>::infinity();
  int blocking = -1;
  double relative_change = 0;
};

StepBound compressive_step_bound(const ForceDiagramTopology& topology, const std::vector<bool>& held,
                                 const Eigen::VectorXd& exact, const Eigen::VectorXd& density_change) {
  StepBound bound;
  const double typical = exact.cwiseAbs().maxCoeff();
  for (Eigen::Index e = 0; e < exact.size(); ++e) {
    if (!topology.in_form[e] || held[e]) continue;
    if (density_change(e) < 0 && std::max(exact(e), 0.0) / -density_change(e) < bound.largest_step) {
      bound.largest_step = std::max(exact(e), 0.0) / -density_change(e);
      bound.blocking = static_cast<int>(e);
    }
    bound.relative_change =
        std::max(bound.relative_change, std::abs(density_change(e)) / std::max(exact(e), 1e-3 * typical));
  }
  return bound;
}

}  // namespace

void floor_force_densities(Eigen::VectorXd& densities, const ForceDiagramTopology& topology) {
  const double largest = densities.size() ? densities.cwiseAbs().maxCoeff() : 0.0;
  for (Eigen::Index e = 0; e < densities.size(); ++e)
    densities(e) = topology.in_form[e] ? std::max(densities(e), kDensityFloor * largest) : 0.0;
}

ActiveSetDescentResult active_set_descent(const ForceDiagramTopology& topology, const Eigen::MatrixX2d& plan,
                                          const Eigen::MatrixX2i& edges, const Eigen::VectorXd& targets,
                                          const LoadsOfHeights& loads_of, FitObjective& objective,
                                          double initial_energy, Eigen::MatrixX2d& dual, Eigen::VectorXd& heights,
                                          const ActiveSetDescentOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  ActiveSetDescentResult result;
  auto finish = [&](bool success, const std::string& message) {
    result.success = success;
    if (!success) result.stop_reason = result.cancelled ? StopReason::Cancelled : StopReason::Failed;
    result.message = message;
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
  };
  // The bound w >= 0 is kept by an active set: an edge whose force reaches
  // zero keeps it (its row joins the projector) until its Lagrange multiplier
  // says that more force would lower f.
  std::vector<bool> held(static_cast<size_t>(edges.rows()), false);
  auto projector = std::make_unique<ParallelProjector>(topology, plan, edges, held);
  FieldHistory s_history, y_history;
  Eigen::MatrixX2d previous_gradient;
  Eigen::VectorXd exact = reciprocal_force_densities(topology, plan, dual, edges);
  Eigen::VectorXd densities, loads;
  double energy = initial_energy;
  int releases = 0;
  bool step_pending = false;  // s_history.back() still waits for its y
  // The stop tests of a phase (descent_stop.h), over steps at one active
  // set (every change of it starts the window again); `recent` spans the
  // phases, for the report.
  GainWindow gain_window(options.stop.window, options.stop.relative_gain), recent = gain_window;
  HausdorffStop hausdorff_stop(options.stop);
  auto forget_pairs = [&] {
    s_history.clear(), y_history.clear();
    previous_gradient.resize(0, 2);
    step_pending = false;
    gain_window.clear();
  };
  // A released edge changes the subspace: rebuild the projector and drop
  // the L-BFGS pairs.
  auto restart = [&] {
    projector = std::make_unique<ParallelProjector>(topology, plan, edges, held);
    ++result.active_set_changes;
    forget_pairs();
  };
  // Holds edge e at zero force: a rank-one downdate of the projector (no
  // refactorisation), a rebuild after max_projector_updates of them. The
  // L-BFGS pairs are dropped either way (projected pairs fit worse,
  // docs/bestfit.md "Alternatives measured").
  auto hold_edge = [&](int e) {
    held[e] = true;
    if (projector->num_updates() >= options.max_projector_updates) {
      restart();
      return;
    }
    // A refused downdate (the row implied, or nearly, by the others): refactorise.
    if (!projector->hold(e)) {
      restart();
      return;
    }
    ++result.active_set_changes;
    forget_pairs();
  };
  // Frees the held edge whose force would lower f most; false when there
  // is none. The test is the sign of the edge's Lagrange multiplier in the
  // parallel subspace (Pi_0 g = sum_e lambda_e Pi_0 c_e by least squares,
  // c_e the gradient of w_e over V*, Pi_0 the projector without held edges),
  // not of its own partial derivative: inside the subspace w_e moves with
  // other edges, and freeing every edge with a negative partial derivative
  // freed many that the next direction drove straight back to zero (one
  // wasted iteration each; Stairs (t) spent ~1000 of them).
  std::unique_ptr<ParallelProjector> parallel_only;
  auto release = [&](const Eigen::VectorXd& density_gradient) {
    if (releases >= options.max_releases) return false;
    std::vector<int> held_edges;
    for (Eigen::Index e = 0; e < exact.size(); ++e)
      if (held[e]) held_edges.push_back(static_cast<int>(e));
    if (held_edges.empty()) return false;
    if (!parallel_only) parallel_only = std::make_unique<ParallelProjector>(topology, plan, edges);
    const Eigen::Index size = 2 * dual.rows();
    Eigen::MatrixXd columns(size, static_cast<Eigen::Index>(held_edges.size()));
    for (size_t k = 0; k < held_edges.size(); ++k) {
      Eigen::VectorXd unit = Eigen::VectorXd::Zero(exact.size());
      unit(held_edges[k]) = 1;
      const Eigen::MatrixX2d column = parallel_only->project(parallel_only->densities_transpose_times(unit), 1, false);
      columns.col(static_cast<Eigen::Index>(k)) = Eigen::Map<const Eigen::VectorXd>(column.data(), size);
    }
    const Eigen::MatrixX2d projected =
        parallel_only->project(parallel_only->densities_transpose_times(density_gradient), 1, false);
    const Eigen::VectorXd multipliers =
        columns.colPivHouseholderQr().solve(Eigen::Map<const Eigen::VectorXd>(projected.data(), size));
    Eigen::Index most = 0;
    if (!(multipliers.minCoeff(&most) < -1e-8 * multipliers.cwiseAbs().maxCoeff())) return false;
    held[held_edges[static_cast<size_t>(most)]] = false;
    ++releases;
    restart();
    return true;
  };
  bool factorised_at_state = false;  // the objective holds the factorisation of `exact`
  bool use_gauss_newton = options.gauss_newton || options.start_with_polish;
  const int polish_steps = options.gauss_newton ? 0 : options.gauss_newton_polish;
  int phase_end = options.start_with_polish ? polish_steps : options.first_phase_steps, cycles = 0;
  bool polishing = options.start_with_polish;
  bool step_limit = false;  // a phase ran out of its budget
  // Switches L-BFGS -> Gauss-Newton polish -> L-BFGS ... (at most
  // polish_cycles polishes); false when the descent should stop.
  auto start_polish = [&](int iteration) {
    if (polish_steps <= 0 || cycles >= options.polish_cycles) return false;
    if (!polishing) {
      use_gauss_newton = polishing = true;
      phase_end = iteration + polish_steps;
    } else {
      use_gauss_newton = polishing = false;
      phase_end = iteration + options.lbfgs_steps_between_polishes;
      ++cycles;
      if (cycles >= options.polish_cycles) return false;
    }
    releases = 0;
    forget_pairs();
    return true;
  };
  const double expected_steps = std::max(
      1, options.progress_steps > 0 ? options.progress_steps : options.first_phase_steps + options.gauss_newton_polish);
  // Set by the test that ends the last phase; a schedule that ends with no
  // step taken in it (a polish of 0 steps after the Ceres descent) keeps the
  // earlier stage's reason (the caller's).
  StopReason reason = StopReason::ConvergedGain;
  for (int iteration = 0;; ++iteration) {
    if (iteration >= phase_end) {
      // The first phase and a polish have budgets (a polish of 0 steps is
      // none); the L-BFGS phases between polishes a schedule.
      if (polishing ? polish_steps > 0 : cycles == 0) step_limit = true;
      if (!start_polish(iteration)) break;
    }
    if (!report_progress(options.progress, std::min(1.0, iteration / expected_steps), "descent")) {
      result.cancelled = true;
      return finish(false, cancelled_message());
    }
    loads = loads_of(heights);
    densities = exact;
    floor_force_densities(densities, topology);
    // After an accepted step the factorisation is that of the new w: only
    // the loads changed, so a solve suffices.
    const bool solved = factorised_at_state ? objective.resolve(loads, targets)
                                            : objective.set_force_densities(densities, loads, targets);
    if (!solved) return finish(false, "the equilibrium matrix became singular during the descent");
    factorised_at_state = true;
    energy = objective.energy(targets);
    if (!(energy > options.absolute_tolerance * initial_energy)) {  // fitted to round-off
      reason = StopReason::Fitted;
      break;
    }
    const Eigen::VectorXd density_gradient = objective.gradient(targets);
    const Eigen::MatrixX2d gradient = projector->project(projector->densities_transpose_times(density_gradient));
    if (step_pending && previous_gradient.size()) {
      const Eigen::MatrixX2d y = gradient - previous_gradient;
      const double sy = field_dot(s_history.back(), y);
      if (sy > 1e-12 * s_history.back().norm() * y.norm()) {
        y_history.push_back(y);
      } else {
        s_history.pop_back();
      }
      if (s_history.size() > 10) s_history.pop_front(), y_history.pop_front();
    } else if (step_pending) {
      s_history.pop_back();
    }
    step_pending = false;
    previous_gradient = gradient;
    Eigen::MatrixX2d direction =
        use_gauss_newton ? gauss_newton_direction(objective, *projector, gradient, options.cg_iterations)
                         : projector->project(lbfgs_direction(gradient, s_history, y_history));
    double slope = field_dot(direction, gradient);
    if (!(slope < 0)) {
      s_history.clear(), y_history.clear();
      direction = -gradient;
      slope = -gradient.squaredNorm();
    }
    if (!(slope < 0)) {  // stationary in the current subspace
      if (release(density_gradient) || start_polish(iteration)) continue;
      reason = StopReason::Stationary;
      break;
    }
    // The step keeps every force density >= 0 (compression).
    const Eigen::VectorXd density_change = projector->densities_times(direction);
    const StepBound bound = compressive_step_bound(topology, held, exact, density_change);
    double trial_step =
        (s_history.empty() && !use_gauss_newton) ? 0.2 / std::max(bound.relative_change, 1e-300) : 1.0;
    bool at_bound = false;
    if (trial_step >= bound.largest_step) trial_step = bound.largest_step, at_bound = true;
    bool accepted = false;
    double trial_energy = energy;
    Eigen::VectorXd trial_exact;
    if (trial_step > 0)
      for (int halving = 0; halving < 40 && !accepted; ++halving, trial_step /= 2) {
        if (halving > 0) at_bound = false;
        trial_exact = exact + trial_step * density_change;
        Eigen::VectorXd trial_densities = trial_exact;
        floor_force_densities(trial_densities, topology);
        if (!objective.set_force_densities(trial_densities, loads, targets)) continue;
        trial_energy = objective.energy(targets);
        accepted = trial_energy <= energy + 1e-4 * trial_step * slope;
      }
    if (!accepted) {
      factorised_at_state = false;  // the last trial's factorisation is in the objective
      if (at_bound && bound.blocking >= 0 && bound.largest_step <= 0) {  // already at zero force: hold it
        hold_edge(bound.blocking);
        continue;
      }
      if (release(density_gradient) || start_polish(iteration)) continue;
      reason = StopReason::Stationary;
      break;  // no decrease along the reciprocal-constrained direction: a local minimum
    }
    trial_step *= 2;  // undo the loop's last halving
    dual += trial_step * direction;
    if ((options.step_offset + result.iterations) % 16 == 0)
      dual = projector->project(dual);  // removes accumulated round-off
    s_history.push_back(trial_step * direction);
    step_pending = true;
    exact = reciprocal_force_densities(topology, plan, dual, edges);
    heights = objective.heights();
    ++result.iterations;
    const double decrease = energy - trial_energy;
    energy = trial_energy;
    recent.record(energy);
    const bool window_stalled = !polishing && gain_window.record(energy);
    const bool hausdorff_stalled = !polishing && hausdorff_stop.record(result.iterations, plan, heights);
    // The polish goes on only while its steps pay (adaptive budget).
    if (polishing && decrease < options.polish_relative_decrease * energy) {
      if (start_polish(iteration)) continue;  // back to L-BFGS
      reason = StopReason::ConvergedGain;
      break;
    }
    if (at_bound && bound.blocking >= 0) {
      hold_edge(bound.blocking);
      continue;
    }
    // An L-BFGS phase (or Gauss-Newton throughout) ends when its steps no longer pay.
    const bool gain_stalled = decrease < options.relative_tolerance * energy || window_stalled;
    if ((gain_stalled || hausdorff_stalled) && !release(density_gradient) && !start_polish(iteration)) {
      reason = hausdorff_stalled ? StopReason::ConvergedHausdorff : StopReason::ConvergedGain;
      break;
    }
  }
  result.stop_reason = step_limit ? StopReason::StepLimit : reason;
  result.window_gain = recent.gain();
  result.last_hausdorff = hausdorff_stop.last();
  // Exactly back onto the parallel subspace (each projection refines the last).
  for (int pass = 0; pass < 3; ++pass) dual = projector->project(dual);
  result.force_densities = reciprocal_force_densities(topology, plan, dual, edges);
  floor_force_densities(result.force_densities, topology);
  result.held_edges = static_cast<int>(std::count(held.begin(), held.end(), true));
  result.energy = energy;
  return finish(true, "");
}

}  // namespace voussoir
