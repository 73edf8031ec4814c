#include "core/bestfit/active_set_descent.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <limits>
#include <memory>
#include <vector>

#include "core/bestfit/fit_objective.h"
#include "core/bestfit/lbfgs_direction.h"
#include "core/bestfit/loads_jacobian.h"
#include "core/bestfit/parallel_projector.h"
#include "core/bestfit/projected_path.h"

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

// Steps bend from bend_from_vertices unsupported vertices on, while the loads
// are held within a step: with them following the heights (Bumps at 20,600
// vertices) the bent descent stalled, d_H 0.022 after 300 steps, f falling
// 0.01 % over 50 of them.
bool bent_steps(const std::vector<bool>& supported, const ActiveSetDescentOptions& options) {
  const auto unsupported = std::count(supported.begin(), supported.end(), false);
  return unsupported >= options.bend_from_vertices &&
         (options.load_faces.empty() || unsupported < options.consistent_loads_from_vertices);
}

// The descent's state and its stages: one step is evaluate (loads,
// factorisation, f), direction (projected gradient, L-BFGS pair or
// Gauss-Newton), line search (bounded by the first edge reaching zero force)
// and accept; around it the active set (hold, release) and the schedule of
// phases (L-BFGS, polish).
class ActiveSetDescent {
 public:
  ActiveSetDescent(const ForceDiagramTopology& topology, const Eigen::MatrixX2d& plan, const Eigen::MatrixX2i& edges,
                   const Eigen::VectorXd& targets, const LoadsOfHeights& loads_of, FitObjective& objective,
                   double initial_energy, Eigen::MatrixX2d& dual, Eigen::VectorXd& heights,
                   const ActiveSetDescentOptions& options)
      : topology_(topology), plan_(plan), edges_(edges), targets_(targets), loads_of_(loads_of),
        objective_(objective), initial_energy_(initial_energy), dual_(dual), heights_(heights), options_(options),
        held_(static_cast<size_t>(edges.rows()), false),
        projector_(std::make_unique<ParallelProjector>(topology, plan, edges, held_)),
        exact_(reciprocal_force_densities(topology, plan, dual, edges)), energy_(initial_energy),
        gain_window_(options.stop.window, options.stop.relative_gain), recent_(gain_window_),
        hausdorff_stop_(options.stop), runaway_(options.stop.runaway_factor),
        use_gauss_newton_(options.gauss_newton || options.start_with_polish),
        keep_pairs_on_hold_(std::count(objective.supported().begin(), objective.supported().end(), false) >=
                            options.keep_pairs_from_vertices),
        bends_per_step_(bent_steps(objective.supported(), options) ? options.max_bends_per_step : 0),
        polish_steps_(options.gauss_newton ? 0 : options.gauss_newton_polish),
        phase_end_(options.start_with_polish ? polish_steps_ : options.first_phase_steps),
        polishing_(options.start_with_polish),
        consistent_loads_(!options.load_faces.empty() &&
                          std::count(objective.supported().begin(), objective.supported().end(), false) >=
                              options.consistent_loads_from_vertices) {
    if (consistent_loads_)
      probes_ = load_probes(static_cast<int>(targets.size()), options.load_faces, objective.supported());
  }

  ActiveSetDescentResult run();

 private:
  enum class Next { Step, Stop };
  struct LineSearch {
    bool accepted = false;
    bool at_bound = false;  // the accepted step ends where path.blocking reaches zero force
    double step = 0;
    double energy = 0;
    Eigen::VectorXd heights, loads;  // with consistent loads: the trial's heights and their loads
    ProjectedPath path;              // the step's path (bends only from bend_from_vertices on)
    int bends = 0;                   // bends of the path passed by the accepted step
  };

  void forget_pairs();
  void restart();
  void hold_edge(int e);
  void project_pairs(const Eigen::MatrixX2d& u);
  Eigen::MatrixX2d project_direction(const Eigen::MatrixX2d& direction) const;
  void accept_bends(const LineSearch& search);
  Eigen::VectorXd held_edge_multipliers(const Eigen::VectorXd& density_gradient, double& largest) const;
  bool release(const Eigen::VectorXd& density_gradient);
  bool release_all_negative(const Eigen::VectorXd& density_gradient);
  bool start_polish(int iteration);
  bool evaluate_state(std::string& failure);
  void record_pair(const Eigen::MatrixX2d& gradient);
  LineSearch line_search(const Eigen::MatrixX2d& direction, const Eigen::MatrixX2d& gradient, double slope,
                         const StepBound& bound);
  static constexpr int kSettleRounds = 50;
  static constexpr double kSettleTolerance = 1e-8;
  bool settle_here(Eigen::VectorXd& loads);
  bool own_loads_energy(LineSearch& search);
  Eigen::VectorXd gradient_over_densities() const;
  Next stop_or_switch(const Eigen::VectorXd& density_gradient, int iteration, StopReason reason);
  Next take_step(int iteration, std::string& failure);
  bool ran_away();
  bool final_state_ran_away();
  void return_lowest_state();
  ActiveSetDescentResult finish(bool success, const std::string& message);

  const ForceDiagramTopology& topology_;
  const Eigen::MatrixX2d& plan_;
  const Eigen::MatrixX2i& edges_;
  const Eigen::VectorXd& targets_;
  const LoadsOfHeights& loads_of_;
  FitObjective& objective_;
  const double initial_energy_;
  Eigen::MatrixX2d& dual_;
  Eigen::VectorXd& heights_;
  const ActiveSetDescentOptions& options_;
  const std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  ActiveSetDescentResult result_;
  // The bound w >= 0 is kept by an active set: an edge whose force reaches
  // zero keeps it (its row joins the projector) until its Lagrange multiplier
  // says that more force would lower f.
  std::vector<bool> held_;
  std::unique_ptr<ParallelProjector> projector_;
  FieldHistory s_history_, y_history_;
  Eigen::MatrixX2d previous_gradient_;
  Eigen::VectorXd exact_, loads_;
  double energy_;
  int releases_ = 0;
  int periodic_release_at_ = -1;  // the step of the last periodic release test
  bool step_pending_ = false;  // s_history_.back() still waits for its y
  // The stop tests of a phase (descent_stop.h), over steps at one active
  // set (every change of it starts the window again); `recent_` spans the
  // phases, for the report.
  GainWindow gain_window_, recent_;
  HausdorffStop hausdorff_stop_;
  // The state of the lowest f under its own loads, returned when the loads run away.
  RunawayStop runaway_;
  Eigen::MatrixX2d best_dual_;
  Eigen::VectorXd best_heights_;
  std::vector<bool> best_held_;
  bool factorised_at_state_ = false;  // the objective holds the factorisation of exact_
  bool evaluated_at_state_ = false;   // loads_ and energy_ are already those of the state
  bool use_gauss_newton_;
  const bool keep_pairs_on_hold_;
  const int bends_per_step_;  // edges a step may hold on its way (projected_path.h)
  const int polish_steps_;
  int phase_end_, cycles_ = 0;
  bool polishing_;
  const bool consistent_loads_;
  LoadProbes probes_;
  bool step_limit_ = false;  // a phase ran out of its budget
  // Set by the test that ends the last phase; a schedule that ends with no
  // step taken in it (a polish of 0 steps after the Ceres descent) keeps the
  // earlier stage's reason (the caller's).
  StopReason reason_ = StopReason::ConvergedGain;
};

ActiveSetDescentResult ActiveSetDescent::finish(bool success, const std::string& message) {
  result_.success = success;
  if (!success) result_.stop_reason = result_.cancelled ? StopReason::Cancelled : StopReason::Failed;
  result_.message = message;
  result_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  return result_;
}

void ActiveSetDescent::forget_pairs() {
  s_history_.clear(), y_history_.clear();
  previous_gradient_.resize(0, 2);
  step_pending_ = false;
  gain_window_.clear();
}

// A released edge changes the subspace: rebuild the projector and drop the
// L-BFGS pairs.
void ActiveSetDescent::restart() {
  projector_ = std::make_unique<ParallelProjector>(topology_, plan_, edges_, held_);
  ++result_.active_set_changes;
  forget_pairs();
}

// Holds edge e at zero force: a rank-one downdate of the projector (no
// refactorisation), a rebuild after max_projector_updates of them or when
// the downdate is refused (the row implied, or nearly, by the others). The
// L-BFGS pairs are dropped (on small meshes keeping them fitted the stairs
// and the teaser worse), or from keep_pairs_from_vertices on projected into the
// smaller subspace: on fine meshes an edge is held every few steps, and
// dropping the pairs each time made L-BFGS a steepest descent. There a
// rebuild after max_projector_updates downdates keeps them too: it spans the
// same subspace as the downdates.
void ActiveSetDescent::hold_edge(int e) {
  held_[e] = true;
  if (keep_pairs_on_hold_) {
    if (!projector_->hold(e, false)) {
      restart();
      return;
    }
    ++result_.active_set_changes;
    project_pairs(projector_->last_downdate());
    if (projector_->num_updates() >= options_.max_projector_updates)
      projector_ = std::make_unique<ParallelProjector>(topology_, plan_, edges_, held_);
    return;
  }
  if (projector_->num_updates() >= options_.max_projector_updates || !projector_->hold(e)) {
    restart();
    return;
  }
  ++result_.active_set_changes;
  forget_pairs();
}

// The L-BFGS pairs projected into the subspace left by downdate u (u removed);
// a pair whose curvature s.y is no longer positive is dropped.
void ActiveSetDescent::project_pairs(const Eigen::MatrixX2d& u) {
  for (FieldHistory* history : {&s_history_, &y_history_})
    for (Eigen::MatrixX2d& pair : *history) pair -= field_dot(u, pair) * u;
  if (previous_gradient_.size()) previous_gradient_ -= field_dot(u, previous_gradient_) * u;
  FieldHistory s_kept, y_kept;
  for (size_t k = 0; k < s_history_.size(); ++k) {
    const bool complete = k < y_history_.size();
    if (complete && !(field_dot(s_history_[k], y_history_[k]) > 1e-12 * s_history_[k].norm() * y_history_[k].norm()))
      continue;
    s_kept.push_back(s_history_[k]);
    if (complete) y_kept.push_back(y_history_[k]);
  }
  s_history_.swap(s_kept), y_history_.swap(y_kept);
  gain_window_.clear();
}

// An L-BFGS direction is made of the projected gradient and projected pairs:
// with bent steps (fine meshes) it is projected only when its rows say it
// left the subspace; Gamma*'s periodic re-projection stays whole.
Eigen::MatrixX2d ActiveSetDescent::project_direction(const Eigen::MatrixX2d& direction) const {
  return bends_per_step_ > 0 ? projector_->project_if_outside(direction) : projector_->project(direction);
}

// The edges an accepted step held on its way (its path's bends passed; the
// projector already holds them) join the active set; the pairs follow them
// into the smaller subspace. A rebuild after max_projector_updates, as in hold_edge.
void ActiveSetDescent::accept_bends(const LineSearch& search) {
  for (int k = 0; k < search.bends; ++k) {
    held_[static_cast<size_t>(search.path.bend_edges[static_cast<size_t>(k)])] = true;
    ++result_.active_set_changes;
    if (keep_pairs_on_hold_)
      project_pairs(projector_->downdate(search.path.first_downdate + k));
  }
  if (search.bends > 0 && !keep_pairs_on_hold_) forget_pairs();
  if (search.bends > 0 && projector_->num_updates() >= options_.max_projector_updates)
    projector_ = std::make_unique<ParallelProjector>(topology_, plan_, edges_, held_);
}

// The held edges' Lagrange multipliers in the parallel subspace (#E, 0 off
// the held edges) and the largest |multiplier|. The release test is the sign
// of an edge's multiplier (Pi_0 g = Pi g + sum_e lambda_e Pi_0 c_e, c_e the
// gradient of w_e over V*, Pi_0 the projector without held edges), not of
// its own partial derivative: inside the subspace w_e moves with other
// edges, and freeing every edge with a negative partial derivative freed
// many that the next direction drove straight back to zero. The multipliers
// come from one projector with every held edge factorised in
// (ParallelProjector::held_multipliers): a least-squares fit over the held
// edges by a dense QR cost O(#D #held^2) and took the whole step on fine
// meshes, where thousands of edges are held.
Eigen::VectorXd ActiveSetDescent::held_edge_multipliers(const Eigen::VectorXd& density_gradient,
                                                       double& largest) const {
  const ParallelProjector all_held(topology_, plan_, edges_, held_);
  const Eigen::VectorXd multipliers =
      all_held.held_multipliers(all_held.densities_transpose_times(density_gradient));
  largest = 0;
  for (Eigen::Index e = 0; e < multipliers.size(); ++e)
    if (held_[e]) largest = std::max(largest, std::abs(multipliers(e)));
  return multipliers;
}

// At a stall: frees the held edge whose force would lower f most, up to
// max_releases a phase; then, with release_all_at_stall, up to max_releases
// times more every held edge whose force would lower f at once: one at a
// time leaves an oculus's ring held at zero force, all at once from the first
// stall fits the Stairs worse (docs/bestfit.md, "Held edges released at a
// stall"). False when there is none.
bool ActiveSetDescent::release(const Eigen::VectorXd& density_gradient) {
  if (releases_ >= options_.max_releases) {
    if (!options_.release_all_at_stall || releases_ >= 2 * options_.max_releases ||
        !release_all_negative(density_gradient))
      return false;
    ++releases_;
    return true;
  }
  if (std::none_of(held_.begin(), held_.end(), [](bool held) { return held; })) return false;
  double largest = 0;
  const Eigen::VectorXd multipliers = held_edge_multipliers(density_gradient, largest);
  int most = -1;
  for (Eigen::Index e = 0; e < multipliers.size(); ++e)
    if (held_[e] && (most < 0 || multipliers(e) < multipliers(most))) most = static_cast<int>(e);
  if (!(multipliers(most) < -1e-8 * largest)) return false;
  held_[most] = false;
  ++releases_;
  restart();
  return true;
}

// Frees every held edge whose multiplier says more force would lower f (every
// release_every steps, and at a stall); false when none.
bool ActiveSetDescent::release_all_negative(const Eigen::VectorXd& density_gradient) {
  if (std::none_of(held_.begin(), held_.end(), [](bool held) { return held; })) return false;
  double largest = 0;
  const Eigen::VectorXd multipliers = held_edge_multipliers(density_gradient, largest);
  int released = 0;
  for (Eigen::Index e = 0; e < multipliers.size(); ++e)
    if (held_[e] && multipliers(e) < -1e-8 * largest) held_[e] = false, ++released;
  if (released == 0) return false;
  restart();
  result_.active_set_changes += released - 1;
  return true;
}

// Switches L-BFGS -> Gauss-Newton polish -> L-BFGS ... (at most
// polish_cycles polishes); false when the descent should stop.
bool ActiveSetDescent::start_polish(int iteration) {
  if (polish_steps_ <= 0 || cycles_ >= options_.polish_cycles) return false;
  if (!polishing_) {
    use_gauss_newton_ = polishing_ = true;
    phase_end_ = iteration + polish_steps_;
  } else {
    use_gauss_newton_ = polishing_ = false;
    phase_end_ = iteration + options_.lbfgs_steps_between_polishes;
    ++cycles_;
    if (cycles_ >= options_.polish_cycles) return false;
  }
  releases_ = 0;
  forget_pairs();
  return true;
}

// Loads from the current surface, K(w) factorised (after an accepted step
// only the loads changed, so a solve suffices) and f. False with a failure
// message when K is singular.
bool ActiveSetDescent::evaluate_state(std::string& failure) {
  if (evaluated_at_state_) {
    evaluated_at_state_ = false;
    return true;
  }
  loads_ = loads_of_(heights_);
  Eigen::VectorXd densities = exact_;
  floor_force_densities(densities, topology_);
  const bool solved = factorised_at_state_ ? objective_.resolve(loads_, targets_)
                                           : objective_.set_force_densities(densities, loads_, targets_);
  if (!solved) {
    failure = "the equilibrium matrix became singular during the descent";
    return false;
  }
  factorised_at_state_ = true;
  if (consistent_loads_) {
    settle_here(loads_);  // unsettled (a start far from its loads): the last round's state
    heights_ = objective_.heights();
  }
  energy_ = objective_.energy(targets_);
  return true;
}

// The L-BFGS pair of the last accepted step, kept when its curvature is positive.
void ActiveSetDescent::record_pair(const Eigen::MatrixX2d& gradient) {
  if (step_pending_ && previous_gradient_.size()) {
    const Eigen::MatrixX2d y = gradient - previous_gradient_;
    const double sy = field_dot(s_history_.back(), y);
    if (sy > 1e-12 * s_history_.back().norm() * y.norm()) {
      y_history_.push_back(y);
    } else {
      s_history_.pop_back();
    }
    if (s_history_.size() > static_cast<size_t>(options_.lbfgs_memory)) s_history_.pop_front(), y_history_.pop_front();
  } else if (step_pending_) {
    s_history_.pop_back();
  }
  step_pending_ = false;
  previous_gradient_ = gradient;
}

// Armijo backtracking along the step's path (at most 40 halvings); the first
// trial is 1 (0.2 / the largest relative change of a w for a first L-BFGS
// step). The path bends at free edges reaching zero force (at most
// bends_per_step_ of them, projected_path.h) and is cut at the next one; a
// shorter trial undoes the bends it does not reach.
ActiveSetDescent::LineSearch ActiveSetDescent::line_search(const Eigen::MatrixX2d& direction,
                                                          const Eigen::MatrixX2d& gradient, double slope,
                                                          const StepBound& bound) {
  LineSearch search;
  search.energy = energy_;
  const double first_trial =
      (s_history_.empty() && !use_gauss_newton_) ? 0.2 / std::max(bound.relative_change, 1e-300) : 1.0;
  search.path = projected_path(*projector_, topology_, held_, exact_, direction, gradient, slope, first_trial,
                               bends_per_step_, options_.max_projector_updates);
  double trial_step = search.path.end;
  search.at_bound = search.path.blocking >= 0;
  if (trial_step > 0)
    for (int halving = 0; halving < 40 && !search.accepted; ++halving, trial_step /= 2) {
      if (halving > 0) search.at_bound = false;
      const double mean_slope = search.path.mean_slope(trial_step);
      if (!(mean_slope < 0)) continue;
      Eigen::VectorXd trial_densities = exact_ + search.path.density_change(trial_step);
      floor_force_densities(trial_densities, topology_);
      if (!objective_.set_force_densities(trial_densities, loads_, targets_)) continue;
      search.energy = objective_.energy(targets_);
      if (consistent_loads_ && !own_loads_energy(search)) continue;
      search.accepted = search.energy <= energy_ + 1e-4 * trial_step * mean_slope;
    }
  search.step = trial_step * 2;  // undo the loop's last halving
  search.bends = search.accepted ? search.path.segments_before(search.step) - 1 : 0;
  projector_->keep_downdates(search.path.first_downdate + search.bends);
  return search;
}

// The loads iterated to the surface they produce at the factorised w, from
// the objective's last solve (one solve a round): f is then the f of the
// surface that carries its own weight, whose gradient includes dp/dz. With
// the loads of the current surface held instead, f fell each step while the
// loads of the new surfaces made it grow. False when they do not settle
// within kSettleRounds.
bool ActiveSetDescent::settle_here(Eigen::VectorXd& loads) {
  for (int round = 0; round < kSettleRounds; ++round) {
    const Eigen::VectorXd previous = objective_.heights();
    loads = loads_of_(previous);
    if (!objective_.resolve(loads, targets_)) return false;
    const double change = (objective_.heights() - previous).norm();
    if (!std::isfinite(change)) return false;
    if (change <= kSettleTolerance * objective_.heights().norm()) return true;
  }
  return false;
}

// A trial's f once its loads have settled; its heights and loads are kept
// for the next state.
bool ActiveSetDescent::own_loads_energy(LineSearch& search) {
  if (!settle_here(search.loads)) return false;
  search.heights = objective_.heights();
  search.energy = objective_.energy(targets_);
  return std::isfinite(search.energy);
}

// The gradient of f over w: with the loads following the heights (dp/dz at
// the state's surface) or held.
Eigen::VectorXd ActiveSetDescent::gradient_over_densities() const {
  if (!consistent_loads_) return objective_.gradient(targets_);
  const Eigen::SparseMatrix<double> jacobian = loads_jacobian(loads_of_, heights_, loads_of_(heights_), probes_);
  return objective_.gradient(targets_, &jacobian);
}

// No progress in the current phase: release a held edge or switch phase,
// else stop for `reason`.
ActiveSetDescent::Next ActiveSetDescent::stop_or_switch(const Eigen::VectorXd& density_gradient, int iteration,
                                                        StopReason reason) {
  if (release(density_gradient) || start_polish(iteration)) return Next::Step;
  reason_ = reason;
  return Next::Stop;
}

// The runaway test on the evaluated state's f (its loads refreshed from its
// surface); a new lowest f keeps the state (a copy of Gamma*, z and the held
// edges: cheap beside the step's factorisation). True when the loads ran away.
bool ActiveSetDescent::ran_away() {
  const RunawayStop::Seen seen = runaway_.record(result_.iterations, energy_);
  if (seen == RunawayStop::Seen::Lowest) {
    best_dual_ = dual_;
    best_heights_ = heights_;
    best_held_ = held_;
  }
  if (seen != RunawayStop::Seen::RanAway) return false;
  result_.runaway_step = result_.iterations;
  result_.runaway_energy = energy_;
  return true;
}

// The last accepted step's state has not had its loads refreshed: its f
// under them (one solve, as the next step's evaluation would) may already
// have run away. Only f is taken from that solve (the state's z stays), so a
// run whose loads do not run away ends exactly as before; the stages after
// the descent factorise again.
bool ActiveSetDescent::final_state_ran_away() {
  if (runaway_.last_step() < 0 || runaway_.last_step() == result_.iterations) return false;
  if (consistent_loads_ && evaluated_at_state_) return ran_away();
  const Eigen::VectorXd loads = loads_of_(heights_);
  Eigen::VectorXd densities = exact_;
  floor_force_densities(densities, topology_);
  const bool solved = factorised_at_state_ ? objective_.resolve(loads, targets_)
                                           : objective_.set_force_densities(densities, loads, targets_);
  const double saved = energy_;
  energy_ = solved ? objective_.energy(targets_) : std::numeric_limits<double>::infinity();
  const bool away = ran_away();
  energy_ = saved;
  return away;
}

// Back to the state of the lowest f: Gamma*, z and the held edges of then
// (the final projection below is onto that state's subspace).
void ActiveSetDescent::return_lowest_state() {
  dual_ = best_dual_;
  heights_ = best_heights_;
  held_ = best_held_;
  projector_ = std::make_unique<ParallelProjector>(topology_, plan_, edges_, held_);
  result_.best_step = runaway_.lowest_step();
  result_.best_energy = runaway_.lowest();
  result_.energy = runaway_.lowest();
}

// One step: evaluate, direction, line search, accept, and the tests that
// end or switch a phase.
ActiveSetDescent::Next ActiveSetDescent::take_step(int iteration, std::string& failure) {
  if (!evaluate_state(failure)) return Next::Stop;
  if (ran_away()) {
    reason_ = StopReason::LoadsRanAway;
    return Next::Stop;
  }
  if (!(energy_ > options_.absolute_tolerance * initial_energy_)) {  // fitted to round-off
    reason_ = StopReason::Fitted;
    return Next::Stop;
  }
  const Eigen::VectorXd density_gradient = gradient_over_densities();
  if (options_.release_every > 0 && result_.iterations > 0 && result_.iterations % options_.release_every == 0 &&
      periodic_release_at_ != result_.iterations) {
    periodic_release_at_ = result_.iterations;
    if (release_all_negative(density_gradient)) return Next::Step;
  }
  const Eigen::MatrixX2d gradient = projector_->project(projector_->densities_transpose_times(density_gradient));
  record_pair(gradient);
  Eigen::MatrixX2d direction =
      use_gauss_newton_ ? gauss_newton_direction(objective_, *projector_, gradient, options_.cg_iterations)
                        : project_direction(lbfgs_direction(gradient, s_history_, y_history_));
  double slope = field_dot(direction, gradient);
  if (!(slope < 0)) {
    s_history_.clear(), y_history_.clear();
    direction = -gradient;
    slope = -gradient.squaredNorm();
  }
  // Stationary in the current subspace.
  if (!(slope < 0)) return stop_or_switch(density_gradient, iteration, StopReason::Stationary);
  // The step keeps every force density >= 0 (compression).
  const StepBound bound =
      compressive_step_bound(topology_, held_, exact_, projector_->densities_times(direction));
  const LineSearch search = line_search(direction, gradient, slope, bound);
  if (!search.accepted) {
    factorised_at_state_ = false;  // the last trial's factorisation is in the objective
    if (bound.blocking >= 0 && bound.largest_step <= 0) {  // already at zero force: hold it
      hold_edge(bound.blocking);
      return Next::Step;
    }
    // No decrease along the reciprocal-constrained direction: a local minimum.
    return stop_or_switch(density_gradient, iteration, StopReason::Stationary);
  }
  const Eigen::MatrixX2d move = search.path.displacement(search.step);
  dual_ += move;
  s_history_.push_back(move);
  step_pending_ = true;
  accept_bends(search);
  if ((options_.step_offset + result_.iterations) % 16 == 0)
    dual_ = projector_->project(dual_);  // removes accumulated round-off
  exact_ = reciprocal_force_densities(topology_, plan_, dual_, edges_);
  if (consistent_loads_) {
    heights_ = search.heights;
    loads_ = search.loads;
    evaluated_at_state_ = true;
  } else {
    heights_ = objective_.heights();
  }
  ++result_.iterations;
  const double decrease = energy_ - search.energy;
  energy_ = search.energy;
  recent_.record(energy_);
  const bool window_stalled = !polishing_ && gain_window_.record(energy_);
  const bool hausdorff_stalled = !polishing_ && hausdorff_stop_.record(result_.iterations, plan_, heights_);
  // The polish goes on only while its steps pay (adaptive budget).
  if (polishing_ && decrease < options_.polish_relative_decrease * energy_) {
    if (start_polish(iteration)) return Next::Step;  // back to L-BFGS
    reason_ = StopReason::ConvergedGain;
    return Next::Stop;
  }
  if (search.at_bound) {
    hold_edge(search.path.blocking);
    return Next::Step;
  }
  // An L-BFGS phase (or Gauss-Newton throughout) ends when its steps no longer pay.
  const bool gain_stalled = decrease < options_.relative_tolerance * energy_ || window_stalled;
  if (gain_stalled || hausdorff_stalled)
    return stop_or_switch(density_gradient, iteration,
                          hausdorff_stalled ? StopReason::ConvergedHausdorff : StopReason::ConvergedGain);
  return Next::Step;
}

ActiveSetDescentResult ActiveSetDescent::run() {
  const double expected_steps =
      std::max(1, options_.progress_steps > 0 ? options_.progress_steps
                                              : options_.first_phase_steps + options_.gauss_newton_polish);
  for (int iteration = 0;; ++iteration) {
    if (iteration >= phase_end_) {
      // The first phase and a polish have budgets (a polish of 0 steps is
      // none); the L-BFGS phases between polishes a schedule.
      if (polishing_ ? polish_steps_ > 0 : cycles_ == 0) step_limit_ = true;
      if (!start_polish(iteration)) break;
    }
    if (!report_progress(options_.progress, std::min(1.0, iteration / expected_steps), "descent")) {
      result_.cancelled = true;
      return finish(false, cancelled_message());
    }
    std::string failure;
    if (take_step(iteration, failure) == Next::Stop) {
      if (!failure.empty()) return finish(false, failure);
      break;
    }
  }
  if (reason_ != StopReason::LoadsRanAway && final_state_ran_away()) reason_ = StopReason::LoadsRanAway;
  if (reason_ == StopReason::LoadsRanAway) {
    return_lowest_state();
    step_limit_ = false;
  }
  result_.stop_reason = step_limit_ ? StopReason::StepLimit : reason_;
  result_.window_gain = recent_.gain();
  result_.last_hausdorff = hausdorff_stop_.last();
  // Exactly back onto the parallel subspace (each projection refines the last).
  for (int pass = 0; pass < 3; ++pass) dual_ = projector_->project(dual_);
  result_.force_densities = reciprocal_force_densities(topology_, plan_, dual_, edges_);
  floor_force_densities(result_.force_densities, topology_);
  result_.held_edges = static_cast<int>(std::count(held_.begin(), held_.end(), true));
  if (result_.best_step < 0) result_.energy = energy_;
  return finish(true, "");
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
  return ActiveSetDescent(topology, plan, edges, targets, loads_of, objective, initial_energy, dual, heights, options)
      .run();
}

}  // namespace voussoir
