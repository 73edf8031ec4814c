#include "core/bestfit/ceres_descent.h"

#include <ceres/gradient_problem.h>
#include <ceres/gradient_problem_solver.h>
#include <ceres/iteration_callback.h>
#include <glog/logging.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <mutex>
#include <vector>

#include "core/bestfit/active_set_descent.h"
#include "core/bestfit/fit_objective.h"
#include "core/bestfit/parallel_projector.h"

namespace voussoir {
namespace {

// F(x) of the header; x = V* / scale, flattened column-major (Eigen's layout).
class ReciprocalFitFunction final : public ceres::FirstOrderFunction {
 public:
  ReciprocalFitFunction(const ForceDiagramTopology& topology, const std::vector<bool>& fixed,
                        const ParallelProjector& projector,
                        FitObjective& objective, const Eigen::VectorXd& targets, int num_dual, double scale,
                        double initial_energy, double largest_density)
      : topology_(topology),
        fixed_(fixed),
        projector_(projector),
        objective_(objective),
        targets_(targets),
        num_dual_(num_dual),
        scale_(scale),
        initial_energy_(initial_energy),
        largest_density_(largest_density) {}

  void set_round(const Eigen::VectorXd& loads, double barrier, double penalty) {
    loads_ = loads;
    barrier_ = barrier;
    penalty_ = penalty;
  }
  int evaluations() const { return evaluations_; }

  bool Evaluate(const double* parameters, double* cost, double* gradient) const override {
    ++evaluations_;
    const Eigen::Map<const Eigen::MatrixX2d> scaled(parameters, num_dual_, 2);
    const Eigen::MatrixX2d dual = projector_.project(scale_ * scaled, 1, false);
    // Outside compression (some w_e <= 0) the evaluation fails: the line
    // search backs off, so every accepted iterate has w > 0.
    // Fixed edges (the same w in every reciprocal diagram, ~0) are floored as
    // by floor_force_densities (active_set_descent.h), so K stays positive definite.
    Eigen::VectorXd densities = projector_.densities_times(dual);  // exactly reciprocal: w = B Pi V*
    // Penalty rounds (barrier_ == 0): f at w itself, tension included, plus
    // (mu/2) sum (min(0, w_e) / w_max)^2, smooth (C^1) for the line search.
    double barrier = 0, violation = 0;
    for (Eigen::Index e = 0; e < densities.size(); ++e)
      if (fixed_[e]) {
        densities(e) = std::max(densities(e), kDensityFloor * largest_density_);
      } else if (topology_.in_form[e] && barrier_ > 0) {
        if (!(densities(e) > 0)) return false;
        barrier -= std::log(densities(e) / largest_density_);
      } else if (topology_.in_form[e] && densities(e) < 0) {
        violation += std::pow(densities(e) / largest_density_, 2);
      }
    if (!densities.allFinite() || !objective_.set_force_densities(densities, loads_, targets_)) return false;
    const double energy = objective_.energy(targets_);
    cost[0] = energy / initial_energy_ + barrier_ * barrier + 0.5 * penalty_ * violation;
    if (!std::isfinite(cost[0])) return false;
    if (gradient) {
      Eigen::VectorXd density_gradient = objective_.gradient(targets_) / initial_energy_;
      for (Eigen::Index e = 0; e < densities.size(); ++e)
        if (!topology_.in_form[e] || fixed_[e])
          density_gradient(e) = 0;
        else if (barrier_ > 0)
          density_gradient(e) -= barrier_ / densities(e);
        else if (densities(e) < 0)
          density_gradient(e) += penalty_ * densities(e) / (largest_density_ * largest_density_);
      const Eigen::MatrixX2d field =
          scale_ * projector_.project(projector_.densities_transpose_times(density_gradient), 1, false);
      Eigen::Map<Eigen::MatrixX2d>(gradient, num_dual_, 2) = field;
      if (!field.allFinite()) return false;
    }
    return true;
  }
  int NumParameters() const override { return 2 * num_dual_; }

 private:
  const ForceDiagramTopology& topology_;
  const std::vector<bool>& fixed_;
  const ParallelProjector& projector_;
  FitObjective& objective_;
  const Eigen::VectorXd& targets_;
  const int num_dual_;
  const double scale_, initial_energy_, largest_density_;
  Eigen::VectorXd loads_;
  double barrier_ = 0, penalty_ = 0;
  mutable int evaluations_ = 0;
};

class ProgressReporter final : public ceres::IterationCallback {
 public:
  ProgressReporter(const ProgressCallback& progress, int budget, const int& done, bool& cancelled)
      : progress_(progress), budget_(budget), done_(done), cancelled_(cancelled) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
    const double fraction = std::min(1.0, (done_ + summary.iteration) / std::max(1.0, double(budget_)));
    if (!report_progress(progress_, fraction, "descent")) {
      cancelled_ = true;
      return ceres::SOLVER_ABORT;
    }
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const ProgressCallback& progress_;
  const int budget_;
  const int& done_;
  bool& cancelled_;
};

ceres::LineSearchDirectionType ceres_direction(CeresDirection direction) {
  switch (direction) {
    case CeresDirection::BFGS: return ceres::BFGS;
    case CeresDirection::NonlinearConjugateGradient: return ceres::NONLINEAR_CONJUGATE_GRADIENT;
    case CeresDirection::SteepestDescent: return ceres::STEEPEST_DESCENT;
    case CeresDirection::LBFGS: break;
  }
  return ceres::LBFGS;
}

// Gives the `chosen` edges the force density `value` with the smallest move
// of V* inside the parallel subspace: dV = C y, C = Pi B_N^T,
// (C^T C) y = value - w_N (least squares if the rows are dependent).
// An edge whose column is ~0 has the same force density in every diagram
// reciprocal to Gamma (e.g. the inner edges at a vertex of an open edge that
// is straight in plan: w = 0 there, docs/bestfit.md): it is flagged in
// `fixed` and left out.
void set_densities(const ParallelProjector& projector, const std::vector<int>& chosen, double value,
                   const Eigen::VectorXd& densities, Eigen::MatrixX2d& dual, std::vector<bool>& fixed) {
  const Eigen::Index size = 2 * dual.rows();
  std::vector<Eigen::VectorXd> kept;
  std::vector<double> wanted;
  for (int edge : chosen) {
    if (fixed[edge]) continue;
    Eigen::VectorXd unit = Eigen::VectorXd::Zero(densities.size());
    unit(edge) = 1;
    const Eigen::MatrixX2d row = projector.densities_transpose_times(unit);
    const Eigen::MatrixX2d column = projector.project(row);
    if (!(column.norm() > 1e-9 * row.norm())) {
      fixed[edge] = true;
      continue;
    }
    kept.emplace_back(Eigen::Map<const Eigen::VectorXd>(column.data(), size));
    wanted.push_back(value - densities(edge));
  }
  const Eigen::Index count = static_cast<Eigen::Index>(kept.size());
  if (count == 0) return;
  Eigen::MatrixXd columns(size, count);
  Eigen::VectorXd values(count);
  for (Eigen::Index k = 0; k < count; ++k) {
    columns.col(k) = kept[static_cast<size_t>(k)];
    values(k) = wanted[static_cast<size_t>(k)];
  }
  const Eigen::MatrixXd normal = columns.transpose() * columns;
  const Eigen::VectorXd coefficients = normal.completeOrthogonalDecomposition().solve(values);
  const Eigen::VectorXd change = columns * coefficients;
  dual += Eigen::Map<const Eigen::MatrixX2d>(change.data(), dual.rows(), 2);
}

// Edges that no compressive diagram lets carry force: at an unsupported
// vertex i with exactly two open edges (to a and b) collinear with i in plan
// and every other neighbour strictly on one side of that line, the horizontal
// balance across the line with q >= 0 forces q = 0 on i's other edges
// (straight_open_edges.h). Linearly they could carry force (with tension
// elsewhere), so the barrier needs them held at zero.
std::vector<bool> forced_zero_edges(const ForceDiagramTopology& topology, const Eigen::MatrixX2d& plan,
                                    const Eigen::MatrixX2i& edges) {
  const Eigen::Index num_vertices = plan.rows();
  std::vector<std::vector<int>> open_at(static_cast<size_t>(num_vertices)), inner_at(static_cast<size_t>(num_vertices));
  for (Eigen::Index e = 0; e < edges.rows(); ++e) {
    if (!topology.in_form[e]) continue;
    auto& list = topology.chain_of_edge[e] >= 0 ? open_at : inner_at;
    list[edges(e, 0)].push_back(static_cast<int>(e));
    list[edges(e, 1)].push_back(static_cast<int>(e));
  }
  std::vector<bool> forced(static_cast<size_t>(edges.rows()), false);
  for (Eigen::Index i = 0; i < num_vertices; ++i) {
    if (open_at[i].size() != 2 || inner_at[i].empty()) continue;
    auto other = [&](int e) { return edges(e, 0) == i ? edges(e, 1) : edges(e, 0); };
    const Eigen::Vector2d x = plan.row(i).transpose(), a = plan.row(other(open_at[i][0])).transpose(),
                          b = plan.row(other(open_at[i][1])).transpose();
    auto cross = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); };
    const double span = (b - a).squaredNorm();
    if (std::abs(cross(b - a, x - a)) > 1e-9 * span) continue;
    int sign = 0;
    bool one_side = true;
    for (int e : inner_at[i]) {
      const double side = cross(b - a, plan.row(other(e)).transpose() - a);
      const int s = side > 1e-9 * span ? 1 : side < -1e-9 * span ? -1 : 0;
      if (s == 0 || (sign != 0 && s != sign)) one_side = false;
      sign = s;
    }
    if (one_side)
      for (int e : inner_at[i]) forced[e] = true;
  }
  return forced;
}

// Ceres logs through glog, which nothing in this program initialises, so
// glog writes straight to stderr. logging_type = SILENT silences the
// minimizer's own reports, but the line search's polynomial interpolation
// warns unconditionally (polynomial.cc: "Trying to extract roots from a
// constant polynomial" when f is linear along the search line). Such
// warnings say nothing that the result (termination, message) does not:
// below ERROR, glog drops them from now on, unless the program set up glog
// itself or the user asked for its messages (GLOG_minloglevel, GLOG_v).
// ERROR and FATAL still print.
void drop_ceres_warnings() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (google::IsGoogleLoggingInitialized() || std::getenv("GLOG_minloglevel") || std::getenv("GLOG_v")) return;
    FLAGS_minloglevel = std::max<int>(FLAGS_minloglevel, google::GLOG_ERROR);
  });
}

// Edges no compressive diagram loads are put at zero force (the smallest
// move) and returned as held; dual ends on the subspace of the projector
// with them held.
std::vector<bool> hold_forced_zero_edges(const ForceDiagramTopology& topology, const Eigen::MatrixX2d& plan,
                                         const Eigen::MatrixX2i& edges, Eigen::MatrixX2d& dual,
                                         CeresDescentResult& result) {
  std::vector<bool> fixed = forced_zero_edges(topology, plan, edges);
  const ParallelProjector parallel(topology, plan, edges);
  for (int pass = 0; pass < 2; ++pass) dual = parallel.project(dual);
  std::vector<int> forced;
  for (Eigen::Index e = 0; e < edges.rows(); ++e)
    if (fixed[e]) forced.push_back(static_cast<int>(e));
  result.forced_zero_edges = static_cast<int>(forced.size());
  if (!forced.empty()) {
    std::vector<bool> none(fixed.size(), false);
    set_densities(parallel, forced, 0.0, parallel.densities_times(dual), dual, none);
  }
  return fixed;
}

// Raises the edges below start_fraction of the largest force density to it
// (the smallest move inside the parallel subspace; a few passes, as the move
// can push another edge down). True when every edge that can change is then
// in compression; result.raised_edges counts the raised ones. Edges found
// to keep their force density in every reciprocal diagram join `fixed`.
bool raise_into_compression(const ForceDiagramTopology& topology, const ParallelProjector& projector,
                            std::vector<bool>& fixed, const CeresDescentOptions& options,
                            Eigen::MatrixX2d& diagram, CeresDescentResult& result) {
  const Eigen::Index num_edges = static_cast<Eigen::Index>(fixed.size());
  const double reference = projector.densities_times(diagram).cwiseAbs().maxCoeff();
  std::vector<bool> chosen(fixed.size(), false);
  for (int pass = 0; pass < 5; ++pass) {
    const Eigen::VectorXd densities = projector.densities_times(diagram);
    bool more = false;
    std::vector<int> list;
    for (Eigen::Index e = 0; e < densities.size(); ++e) {
      if (!topology.in_form[e] || fixed[e]) continue;
      if (densities(e) < 0.999 * options.start_fraction * reference && !chosen[e]) chosen[e] = more = true;
      if (chosen[e]) list.push_back(static_cast<int>(e));
    }
    if (!more) break;
    set_densities(projector, list, options.start_fraction * reference, densities, diagram, fixed);
    for (int refine = 0; refine < 2; ++refine) diagram = projector.project(diagram);
  }
  result.raised_edges = 0;
  for (Eigen::Index e = 0; e < num_edges; ++e) result.raised_edges += chosen[e] && !fixed[e];
  const Eigen::VectorXd densities = projector.densities_times(diagram);
  for (Eigen::Index e = 0; e < densities.size(); ++e)
    if (topology.in_form[e] && !fixed[e] && !(densities(e) > 0)) return false;
  return true;
}

// Ceres' line-search options from ours; false with the reason when Ceres
// refuses the combination (e.g. (L)BFGS with an Armijo line search).
bool solver_options_of(const CeresDescentOptions& options, ceres::GradientProblemSolver::Options& solver_options,
                       std::string& invalid) {
  solver_options.line_search_direction_type = ceres_direction(options.direction);
  solver_options.line_search_type = options.wolfe ? ceres::WOLFE : ceres::ARMIJO;
  solver_options.max_lbfgs_rank = std::max(1, options.lbfgs_rank);
  solver_options.use_approximate_eigenvalue_bfgs_scaling = true;
  solver_options.function_tolerance = options.function_tolerance;
  solver_options.gradient_tolerance = 1e-14;
  solver_options.parameter_tolerance = 1e-14;
  solver_options.logging_type = ceres::SILENT;
  solver_options.minimizer_progress_to_stdout = false;
  // The parameters hold the last accepted iterate even when a round ends in a
  // line-search failure (Ceres leaves them untouched on FAILURE otherwise).
  solver_options.update_state_every_iteration = true;
  return solver_options.IsValid(&invalid);
}

// Where the rounds work: the problem, its parameters (V* / scale) and the
// state between rounds.
struct CeresRounds {
  const ForceDiagramTopology& topology;
  const ParallelProjector& projector;
  std::vector<bool>& fixed;
  const Eigen::VectorXd& targets;
  const LoadsOfHeights& loads_of;
  FitObjective& objective;
  const CeresDescentOptions& options;
  ReciprocalFitFunction* function;  // owned by the problem
  const ceres::GradientProblem& problem;
  ceres::GradientProblemSolver::Options& solver_options;
  Eigen::VectorXd& parameters;
  int num_dual;
  double scale;
};

// The outer rounds: penalty (or barrier once strictly compressive) raised,
// loads refreshed from each round's surface. False with result.message on
// a cancel or a failure.
bool run_rounds(CeresRounds& run, bool use_barrier, bool& interior, Eigen::VectorXd& loads,
                Eigen::VectorXd& heights, CeresDescentResult& result) {
  const CeresDescentOptions& options = run.options;
  const int rounds = std::max(1, options.rounds);
  double barrier = options.initial_barrier, penalty = options.initial_penalty;
  for (int round = 0; round < rounds; ++round) {
    const int budget = (options.max_iterations - result.iterations) / (rounds - round);
    if (budget <= 0) break;
    // Not yet strictly compressive: penalty rounds until the edges in tension
    // can be raised into compression, then barrier rounds.
    if (use_barrier && !interior && round > 0) {
      Eigen::MatrixX2d current = run.scale * Eigen::Map<const Eigen::MatrixX2d>(run.parameters.data(), run.num_dual, 2);
      current = run.projector.project(current);
      interior = raise_into_compression(run.topology, run.projector, run.fixed, options, current, result);
      if (interior) Eigen::Map<Eigen::MatrixX2d>(run.parameters.data(), run.num_dual, 2) = current / run.scale;
    }
    if (interior) {
      run.function->set_round(loads, barrier, 0);
      barrier *= options.barrier_reduction;
    } else {
      ++result.penalty_rounds;
      run.function->set_round(loads, 0, penalty);
      penalty *= options.penalty_growth;
    }
    run.solver_options.max_num_iterations = budget;
    ceres::GradientProblemSolver::Summary summary;
    ceres::Solve(run.solver_options, run.problem, run.parameters.data(), &summary);
    ++result.rounds;
    result.iterations += std::max(0, static_cast<int>(summary.iterations.size()) - 1);
    result.termination = summary.message;
    result.step_limit = summary.termination_type == ceres::NO_CONVERGENCE;
    if (result.cancelled) {
      result.message = cancelled_message();
      return false;
    }
    if (!run.parameters.allFinite()) {
      result.message = "the Ceres descent produced a non-finite force diagram (" + summary.message + ")";
      return false;
    }
    // The surface of this round's end gives the next round's loads.
    double cost = 0;
    if (!run.function->Evaluate(run.parameters.data(), &cost, nullptr)) {
      result.message = "the equilibrium matrix became singular during the Ceres descent";
      return false;
    }
    result.energy = run.objective.energy(run.targets);
    heights = run.objective.heights();
    loads = run.loads_of(heights);
  }
  return true;
}

}  // namespace

CeresDescentResult ceres_descent(const ForceDiagramTopology& topology, const Eigen::MatrixX2d& plan,
                                 const Eigen::MatrixX2i& edges, const Eigen::VectorXd& targets,
                                 const LoadsOfHeights& loads_of, FitObjective& objective, Eigen::MatrixX2d& dual,
                                 Eigen::VectorXd& heights, const CeresDescentOptions& options) {
  drop_ceres_warnings();
  CeresDescentResult result;
  const int num_dual = static_cast<int>(dual.rows());
  // Edges forced to zero force are put there and held (rows of the projector).
  std::vector<bool> fixed = hold_forced_zero_edges(topology, plan, edges, dual, result);
  const ParallelProjector projector(topology, plan, edges, fixed);
  for (int pass = 0; pass < 3; ++pass) dual = projector.project(dual);
  // initial_barrier = 0: penalty rounds only.
  const bool use_barrier = options.initial_barrier > 0;
  Eigen::MatrixX2d raised = dual;
  bool interior = use_barrier && raise_into_compression(topology, projector, fixed, options, raised, result);
  if (interior) dual = raised;
  const Eigen::VectorXd start_densities = projector.densities_times(dual);
  const double largest_density = start_densities.cwiseAbs().maxCoeff();
  const double scale = dual.cwiseAbs().maxCoeff();
  if (num_dual == 0 || !(largest_density > 0) || !(scale > 0)) {
    result.message = "the force diagram is empty or carries no force";
    return result;
  }
  Eigen::VectorXd loads = loads_of(heights);
  Eigen::VectorXd floored = start_densities;  // fixed edges floored; penalty rounds accept tension
  for (Eigen::Index e = 0; e < floored.size(); ++e)
    if (fixed[e]) floored(e) = std::max(floored(e), kDensityFloor * largest_density);
  if (!objective.set_force_densities(floored, loads, targets)) {
    result.message = "the equilibrium matrix is singular at the start of the descent";
    return result;
  }
  const double initial_energy = std::max(objective.energy(targets), 1e-300);

  // GradientProblem takes ownership of the function; it keeps references only.
  auto* function = new ReciprocalFitFunction(topology, fixed, projector, objective, targets, num_dual, scale,
                                             initial_energy, largest_density);
  const ceres::GradientProblem problem(function);
  ceres::GradientProblemSolver::Options solver_options;
  std::string invalid;
  if (!solver_options_of(options, solver_options, invalid)) {
    result.message = "invalid Ceres options: " + invalid;
    return result;
  }
  ProgressReporter reporter(options.progress, options.max_iterations, result.iterations, result.cancelled);
  solver_options.callbacks.push_back(&reporter);
  Eigen::VectorXd parameters(2 * num_dual);
  Eigen::Map<Eigen::MatrixX2d>(parameters.data(), num_dual, 2) = dual / scale;
  CeresRounds run{topology, projector, fixed,         targets,    loads_of, objective, options,
                  function, problem,   solver_options, parameters, num_dual, scale};
  if (!run_rounds(run, use_barrier, interior, loads, heights, result)) return result;
  result.evaluations = function->evaluations();

  // Exactly back onto the parallel subspace (every accepted iterate had w > 0).
  dual = scale * Eigen::Map<const Eigen::MatrixX2d>(parameters.data(), num_dual, 2);
  for (int pass = 0; pass < 3; ++pass) dual = projector.project(dual);
  // Never strictly compressive (penalty rounds only): the edges still in
  // tension are left to the caller's active-set polish (active_set_descent.h).
  if (!interior) {
    const Eigen::VectorXd densities = projector.densities_times(dual);
    const double largest = densities.cwiseAbs().maxCoeff();
    for (Eigen::Index e = 0; e < densities.size(); ++e)
      result.tension_edges += topology.in_form[e] && !fixed[e] && densities(e) < -1e-14 * largest;
  }
  Eigen::VectorXd densities = projector.densities_times(dual);
  floor_force_densities(densities, topology);
  if (!objective.set_force_densities(densities, loads, targets)) {
    result.message = "the equilibrium matrix is singular at the end of the Ceres descent";
    return result;
  }
  heights = objective.heights();
  result.energy = objective.energy(targets);
  result.success = true;
  return result;
}

}  // namespace voussoir
