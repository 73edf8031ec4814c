#include "core/bestfit/bestfit.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>
#include <utility>

#include "core/bestfit/active_set_descent.h"
#include "core/bestfit/equilibrium_residual.h"
#include "core/bestfit/fit_objective.h"
#include "core/bestfit/moving_plan_descent.h"
#include "core/bestfit/paper_gradient_descent.h"
#include "core/bestfit/sample_target_surface.h"
#include "core/bestfit/scale_fit.h"
#include "core/bestfit/settle_loads.h"
#include "core/bestfit/start_force_diagram.h"
#include "core/bestfit/straight_open_edges.h"
#include "core/input_error.h"
#include "core/vertical_equilibrium.h"

namespace voussoir {
namespace {

Eigen::MatrixX3d lift(const Eigen::MatrixX2d& plan, const Eigen::VectorXd& heights) {
  Eigen::MatrixX3d vertices(plan.rows(), 3);
  vertices.leftCols<2>() = plan;
  vertices.col(2) = heights;
  return vertices;
}

// The moving-plan descent's start: w >= fraction x the median positive w on
// every edge of Gamma (it works on log w). Returns how many were raised, -1
// when no edge of Gamma is in compression.
int raise_to_median_fraction(Eigen::VectorXd& densities, const std::vector<bool>& in_form, double fraction) {
  std::vector<double> positive;
  for (Eigen::Index e = 0; e < densities.size(); ++e)
    if (in_form[e] && densities(e) > 0) positive.push_back(densities(e));
  if (positive.empty()) return -1;
  std::nth_element(positive.begin(), positive.begin() + positive.size() / 2, positive.end());
  const double floor = fraction * positive[positive.size() / 2];
  int raised = 0;
  for (Eigen::Index e = 0; e < densities.size(); ++e)
    if (in_form[e] && densities(e) < floor) densities(e) = floor, ++raised;
  return raised;
}

// The target surface d_H is measured against.
TriangleMesh target_surface_of(const BestFitInput& input, const BestFitOptions& options) {
  return input.target_surface.triangles.rows() > 0
             ? input.target_surface
             : sample_target_surface(*input.target, input.plan, input.faces, options.target_subdivisions);
}

// d_H from `surface` to the target at the options' sample spacing.
double hausdorff_to_target(const TriangleMesh& surface, const TriangleMesh& target, const BestFitOptions& options) {
  return hausdorff_distance(surface, target, options.hausdorff_spacing, nullptr, options.hausdorff_divisions);
}

// The figures of the state a failure reached: the angle once Gamma* exists,
// d_H and the worst vertex once there are finite heights.
void measure_reached_figures(const BestFitInput& input, const BestFitOptions& options,
                             const std::vector<bool>& supported, const Eigen::MatrixX2d& plan,
                             const Eigen::MatrixX2d& dual, const Eigen::VectorXd& heights, BestFitResult& result) {
  if (dual.rows() == result.topology.num_dual_vertices() && dual.allFinite() && plan.allFinite()) {
    result.reciprocal_max_angle_deg = reciprocal_max_angle_deg(result.topology, plan, dual, input.edges);
    result.angle_measured = true;
  }
  if (heights.size() != plan.rows() || !heights.allFinite() || !plan.allFinite()) return;
  const TriangleMesh target = target_surface_of(input, options);
  const Eigen::MatrixX3d vertices = lift(plan, heights);
  result.hausdorff = hausdorff_to_target(triangle_mesh(vertices, input.faces), target, options);
  result.hausdorff_normalized = result.hausdorff / bounding_box_diagonal(target);
  const Eigen::VectorXd targets = input.target->heights(plan);
  for (Eigen::Index v = 0; v < heights.size(); ++v)
    if (!supported[v] && std::abs(heights(v) - targets(v)) > result.worst_deviation) {
      result.worst_deviation = std::abs(heights(v) - targets(v));
      result.worst_vertex = static_cast<int>(v);
    }
  result.surface_measured = true;
}

// What every stage reads: the input, the options, the supports, Gamma*'s
// topology, the objective's kept factorisation and the loads of a surface.
struct FitStages {
  const BestFitInput& input;
  const BestFitOptions& options;
  std::vector<bool> supported;
  const ForceDiagramTopology& topology;
  DescentMethod method;
  FitObjective objective;
  // Stage 1's diagrams (its options' progress), reused by the paper's descent and the moving plan.
  std::unique_ptr<LeastSquaresReciprocal> diagrams;
  DescentStopOptions stop;  // options.stop with the d_H measurement
  TriangleMesh stop_target;
  int max_steps;  // options.max_iterations, or the mesh's budget

  FitStages(const BestFitInput& in, const BestFitOptions& opts, std::vector<bool> flags,
            const ForceDiagramTopology& topo, DescentMethod resolved)
      : input(in), options(opts), supported(std::move(flags)), topology(topo), method(resolved),
        objective(static_cast<int>(in.plan.rows()), in.edges, supported), stop(opts.stop),
        max_steps(opts.max_iterations >= 0
                      ? opts.max_iterations
                      : mesh_step_budget(static_cast<int>(std::count(supported.begin(), supported.end(), false)))) {}

  Eigen::VectorXd loads(const Eigen::MatrixX2d& plan, const Eigen::VectorXd& heights) const {
    return area_loads(lift(plan, heights), input.faces, options.load_density, options.area_kind,
                      options.area_measure);
  }
  LoadsOfSurface loads_of_surface() const {
    return [this](const Eigen::MatrixX2d& p, const Eigen::VectorXd& z) { return loads(p, z); };
  }
  LoadsOfHeights loads_at(const Eigen::MatrixX2d& plan) const {
    return [this, &plan](const Eigen::VectorXd& z) { return loads(plan, z); };
  }
  // A descent's progress fraction mapped into the eight tenths after the diagrams.
  ProgressCallback descent_progress() const {
    return [this](double fraction, const std::string& stage) {
      return report_progress(options.progress, 0.1 + 0.8 * fraction, stage);
    };
  }
  // The shared descent fields of BestFitOptions set into a method's options.
  template <class DescentOptions>
  DescentOptions with_shared_fields(DescentOptions descent) const {
    descent.relative_tolerance = options.relative_tolerance;
    descent.absolute_tolerance = options.absolute_tolerance;
    descent.stop = stop;
    descent.progress = descent_progress();
    return descent;
  }
};

// The state, as far as it was reached (a failure reports its figures).
struct FitState {
  Eigen::MatrixX2d plan, dual;        // Gamma, Gamma*
  Eigen::VectorXd densities, heights;  // w, z
  Eigen::VectorXd loads, targets;      // F at the last surface, H at the plan
  LeastSquaresReciprocalResult last_diagrams;  // the last pass's diagram iterations
  std::vector<MovingPlanCheckpoint> checkpoints;  // the moving-plan descent's, for the last pass
};

// How a stage ended: done, failed (with the message) or cancelled.
struct StageEnd {
  enum Kind { Done, Failed, Cancelled } kind = Done;
  std::string message;
  static StageEnd failed(std::string text) { return {Failed, std::move(text)}; }
  static StageEnd cancelled() { return {Cancelled, cancelled_message()}; }
};

// Bad input that cannot stand (InputError); returns the support flags.
std::vector<bool> checked_supports(const BestFitInput& input) {
  if (!input.target) throw InputError("bestfit", "target", "is missing", "give a target height field");
  if (input.plan.rows() == 0 || input.faces.empty())
    throw InputError("bestfit", "form diagram", "is empty", "give vertices and faces, or a domain to triangulate");
  if (input.supports.empty())
    throw InputError("bestfit", "supports", "no vertex is supported, so nothing can stand",
                     "support the boundary, boundary segments or interior points");
  std::vector<bool> supported(static_cast<size_t>(input.plan.rows()), false);
  for (int v : input.supports) supported[v] = true;
  return supported;
}

// A part of Gamma with no support cannot stand (InputError).
void check_every_part_supported(const BestFitInput& input, const ForceDiagramTopology& topology,
                                const std::vector<bool>& supported) {
  Eigen::VectorXd unit(input.edges.rows());
  for (Eigen::Index e = 0; e < input.edges.rows(); ++e) unit(e) = topology.in_form[e] ? 1.0 : 0.0;
  const int floating =
      first_unsupported_floating_vertex(static_cast<int>(input.plan.rows()), input.edges, unit, supported);
  if (floating >= 0)
    throw InputError("bestfit", "vertices[" + std::to_string(floating) + "]",
                     "is unsupported and its part of the form diagram holds no support, so it cannot stand",
                     "support a vertex of that part");
}

DescentMethod resolved_method(DescentMethod method, const ForceDiagramTopology& topology,
                              const std::vector<bool>& supported) {
  if (method != DescentMethod::Automatic) return method;
  const auto form_edges = std::count(topology.in_form.begin(), topology.in_form.end(), true);
  const auto free_vertices = std::count(supported.begin(), supported.end(), false);
  return form_edges < kMovingPlanEdgesPerVertex * free_vertices ? DescentMethod::MovingPlan
                                                                : DescentMethod::ReciprocalLBFGS;
}

// Stage 1 (Panozzo Sec. 5.1): least-squares reciprocal diagrams from the
// rotated barycentres, and their force densities (Panozzo Lemma 1).
StageEnd reciprocal_diagrams_stage(FitStages& fit, FitState& state, BestFitResult& result) {
  state.dual = initial_force_diagram(fit.topology, state.plan, fit.input.faces, fit.input.edges);
  // Progress: the diagrams take the first tenth, the descent the next eight, the last pass the rest.
  LeastSquaresReciprocalOptions first_options = fit.options.reciprocal;
  if (fit.options.progress)
    first_options.progress = [&fit](double fraction, const std::string& stage) {
      return fit.options.progress(0.1 * fraction, stage);
    };
  fit.diagrams = std::make_unique<LeastSquaresReciprocal>(fit.topology, fit.input.edges, fit.supported, first_options);
  if (fit.input.start_force_densities.size() > 0) {
    state.dual = start_force_diagram(fit.input.plan, fit.input.faces, fit.input.edges, fit.supported,
                                     fit.input.start_force_densities, fit.topology);
  } else {
    const LeastSquaresReciprocalResult initial = fit.diagrams->run(state.plan, state.dual);
    result.reciprocal_iterations = initial.iterations;
    result.reciprocal_seconds = initial.seconds;
    if (initial.cancelled) return StageEnd::cancelled();
    if (!initial.success) return StageEnd::failed(initial.message);
  }
  state.densities = reciprocal_force_densities(fit.topology, state.plan, state.dual, fit.input.edges);
  if (!(state.densities.maxCoeff() > 0))
    return StageEnd::failed("the reciprocal diagram collapsed: every force density is zero");
  floor_force_densities(state.densities, fit.topology);
  return {};
}

// Stage 2 (Panozzo Eq. 15-17): the exact scale of w and Gamma* for the target.
StageEnd first_scale_stage(FitStages& fit, FitState& state, BestFitResult& result) {
  state.targets = fit.input.target->heights(state.plan);
  state.loads = fit.loads(state.plan, state.targets);
  const ScaleFitResult first_scale = scale_fit(fit.objective, state.densities, state.loads, state.targets);
  if (!first_scale.success) return StageEnd::failed("scale fit failed: " + first_scale.message);
  result.scale = first_scale.scale;
  state.densities /= first_scale.scale;
  state.dual /= first_scale.scale;
  state.heights = first_scale.heights;
  result.initial_energy = first_scale.energy;
  return {};
}

// The stop tests of the descent (descent_stop.h), with d_H measured against
// the target surface when options.stop asks for it.
void prepare_stop_tests(FitStages& fit, BestFitResult& result) {
  result.window_steps = fit.stop.window;
  if (fit.stop.hausdorff_every <= 0) return;
  fit.stop_target = target_surface_of(fit.input, fit.options);
  const double diagonal = bounding_box_diagonal(fit.stop_target);
  fit.stop.distance = [&fit, diagonal](const Eigen::MatrixX2d& p, const Eigen::VectorXd& z) {
    return hausdorff_to_target(triangle_mesh(lift(p, z), fit.input.faces), fit.stop_target, fit.options) / diagonal;
  };
}

// Stage 3, ReciprocalLBFGS / GaussNewton (active_set_descent.h); after the
// Ceres descent its polish: a short L-BFGS phase when the penalty left edges
// in tension (it lets them rise to w >= 0), then the Gauss-Newton polish.
StageEnd active_set_stage(FitStages& fit, FitState& state, BestFitResult& result, bool after_ceres,
                          bool ceres_step_limit) {
  const BestFitOptions& options = fit.options;
  const bool ceres_lbfgs = after_ceres && result.ceres.tension_edges > 0;
  ActiveSetDescentOptions descent_options = fit.with_shared_fields(options.active_set);
  descent_options.gauss_newton = fit.method == DescentMethod::GaussNewton;
  descent_options.start_with_polish = after_ceres && !ceres_lbfgs;
  descent_options.first_phase_steps =
      ceres_lbfgs ? options.active_set.lbfgs_steps_between_polishes : fit.max_steps;
  descent_options.step_offset = result.iterations;
  descent_options.load_faces = fit.input.faces;
  descent_options.progress_steps = std::max(1, fit.max_steps + options.active_set.gauss_newton_polish);
  state.targets = fit.input.target->heights(state.plan);
  const ActiveSetDescentResult descent =
      active_set_descent(fit.topology, state.plan, fit.input.edges, state.targets, fit.loads_at(state.plan),
                         fit.objective, result.initial_energy, state.dual, state.heights, descent_options);
  // Loads that ran away: the report describes the state returned, that step's.
  result.descent_steps = result.iterations + descent.iterations;
  result.iterations += descent.best_step >= 0 ? descent.best_step : descent.iterations;
  result.active_set.changes = descent.active_set_changes;
  result.stop_reason = descent.stop_reason;
  if (descent.stop_reason == StopReason::LoadsRanAway) {
    result.active_set.runaway_step = descent.runaway_step + descent_options.step_offset;
    result.active_set.runaway_energy = descent.runaway_energy;
    result.active_set.best_energy = descent.best_energy;
  }
  // After Ceres: its rounds' budget, and Ceres' own tests when no polish step followed.
  if (after_ceres && descent.stop_reason != StopReason::LoadsRanAway && (ceres_step_limit || descent.iterations == 0))
    result.stop_reason = ceres_step_limit ? StopReason::StepLimit : StopReason::ConvergedGain;
  // Loads that ran away: the window's gain is of steps after the state written.
  result.window_gain = descent.stop_reason == StopReason::LoadsRanAway ? -1 : descent.window_gain;
  if (descent.cancelled) return StageEnd::cancelled();
  if (!descent.success) return StageEnd::failed(descent.message);
  state.densities = descent.force_densities;
  return {};
}

// Stage 3, CeresLineSearch (ceres_descent.h), then the active-set polish.
StageEnd ceres_stage(FitStages& fit, FitState& state, BestFitResult& result) {
  state.targets = fit.input.target->heights(state.plan);
  CeresDescentOptions ceres_options = fit.options.ceres;
  ceres_options.max_iterations = fit.max_steps;
  ceres_options.progress = fit.descent_progress();
  const CeresDescentResult descent =
      ceres_descent(fit.topology, state.plan, fit.input.edges, state.targets, fit.loads_at(state.plan),
                    fit.objective, state.dual, state.heights, ceres_options);
  result.iterations = result.descent_steps = descent.iterations;
  result.ceres.evaluations = descent.evaluations;
  result.ceres.raised_edges = descent.raised_edges;
  result.ceres.tension_edges = descent.tension_edges;
  result.ceres.termination = descent.termination;
  if (descent.cancelled) return StageEnd::cancelled();
  if (!descent.success) return StageEnd::failed(descent.message);
  state.densities = reciprocal_force_densities(fit.topology, state.plan, state.dual, fit.input.edges);
  floor_force_densities(state.densities, fit.topology);
  return active_set_stage(fit, state, result, true, descent.step_limit);
}

// Stage 3, MovingPlan (moving_plan_descent.h): from w >= 1 % of the median
// w on every edge of Gamma; Gamma* integrated from the result's w.
StageEnd moving_plan_stage(FitStages& fit, FitState& state, BestFitResult& result) {
  state.densities = reciprocal_force_densities(fit.topology, state.plan, state.dual, fit.input.edges);
  const int raised = raise_to_median_fraction(state.densities, fit.topology.in_form, 1e-2);
  if (raised < 0)
    return StageEnd::failed(
        "no edge of the form diagram is in compression after the first reciprocal diagram, so the moving-plan "
        "descent has no start (fix: try --method lbfgs, or a form diagram that follows the force flow)");
  result.moving_plan.raised_edges = raised;
  MovingPlanDescentOptions plan_options = fit.with_shared_fields(fit.options.moving_plan);
  plan_options.max_iterations = fit.max_steps;
  MovingPlanDescentResult descent = moving_plan_descent(
      fit.input.faces, fit.input.edges, fit.topology.in_form, fit.supported, *fit.input.target,
      fit.loads_of_surface(), fit.objective, fit.input.plan, state.densities, state.plan, state.heights, plan_options);
  // The report describes the state returned: the best one's step when the
  // final state was worse (the last pass, its test hook and `iterations`).
  result.descent_steps = descent.iterations;
  result.iterations = descent.best_step >= 0 ? descent.best_step : descent.iterations;
  result.moving_plan.largest_plan_move = descent.largest_plan_move;
  result.moving_plan.restarts = descent.restarts;
  result.moving_plan.best_step = descent.best_step;
  state.checkpoints = std::move(descent.checkpoints);
  result.stop_reason = descent.stop_reason;
  result.window_gain = descent.window_gain;
  if (descent.cancelled) return StageEnd::cancelled();
  if (!descent.success) return StageEnd::failed(descent.message);
  fit.diagrams->integrate_force_diagram(state.plan, state.dual, state.densities);
  return {};
}

// Stage 3, GradientDescent: the paper's own (paper_gradient_descent.h).
StageEnd gradient_descent_stage(FitStages& fit, FitState& state, BestFitResult& result) {
  PaperGradientDescentOptions descent_options = fit.with_shared_fields(PaperGradientDescentOptions{});
  descent_options.max_iterations = fit.max_steps;
  const PaperGradientDescentResult descent = paper_gradient_descent(
      fit.topology, *fit.diagrams, *fit.input.target, fit.loads_of_surface(), fit.objective, result.initial_energy,
      state.plan, state.dual, state.densities, state.heights, descent_options);
  result.iterations = result.descent_steps = descent.iterations;
  result.stop_reason = descent.stop_reason;
  result.window_gain = descent.window_gain;
  if (descent.cancelled) return StageEnd::cancelled();
  if (!descent.success) return StageEnd::failed(descent.message);
  return {};
}

// Stage 3 (Panozzo Sec. 5.2, Eq. 18-20): the descent of the resolved method,
// until it converges (descent_stop.h) or runs out of steps.
StageEnd descent_stage(FitStages& fit, FitState& state, BestFitResult& result) {
  prepare_stop_tests(fit, result);
  switch (fit.method) {
    case DescentMethod::CeresLineSearch:
      return ceres_stage(fit, state, result);
    case DescentMethod::MovingPlan:
      return moving_plan_stage(fit, state, result);
    case DescentMethod::GradientDescent:
      return gradient_descent_stage(fit, state, result);
    default:
      return active_set_stage(fit, state, result, false, false);
  }
}

// Stage 4a: diagrams towards w after the paper's descent (the other methods'
// iterates are reciprocal already, up to the round-off the integration below
// removes), their w, and the exact scale fit again.
StageEnd last_pass_scale(FitStages& fit, FitState& state, BestFitResult& result) {
  state.last_diagrams = LeastSquaresReciprocalResult{};
  state.last_diagrams.success = true;
  if (fit.method == DescentMethod::GradientDescent) {
    // A few diagram iterations towards w (Panozzo Eq. 22); what they leave is
    // removed exactly by the plan correction and the integration.
    LeastSquaresReciprocalOptions few = fit.options.reciprocal;
    few.tolerance_deg = fit.options.final_tolerance_deg;
    few.max_iterations = std::min(few.max_iterations, 200);
    state.last_diagrams = LeastSquaresReciprocal(fit.topology, fit.input.edges, fit.supported, few)
                              .run(state.plan, state.dual, state.densities);
  }
  result.final_reciprocal_iterations = state.last_diagrams.iterations;
  state.densities = reciprocal_force_densities(fit.topology, state.plan, state.dual, fit.input.edges);
  floor_force_densities(state.densities, fit.topology);
  state.targets = fit.input.target->heights(state.plan);
  state.loads = fit.loads(state.plan, state.heights);
  const ScaleFitResult last_scale = scale_fit(fit.objective, state.densities, state.loads, state.targets);
  if (!last_scale.success) return StageEnd::failed("final scale fit failed: " + last_scale.message);
  state.densities /= last_scale.scale;
  state.dual /= last_scale.scale;
  state.heights = last_scale.heights;
  return {};
}

// Stage 4b: loads follow the surface (settle_loads.h: the plain fixed point
// z -> loads(z) -> z, then Newton-Krylov when it cycles), with the plan put in
// exact horizontal equilibrium for w (Panozzo Eq. 3). After the paper's and
// the moving-plan descents, whose diagrams are only nearly parallel, Gamma* is
// then integrated from w e; after L-BFGS / Gauss-Newton the correction only
// removes round-off (the diagrams are reciprocal to ~1e-13) and Gamma* is kept.
StageEnd settle_loads_stage(FitStages& fit, FitState& state) {
  const bool correct_plan = fit.options.exact_horizontal_equilibrium;
  SettleLoadsOptions settle;
  settle.density = fit.options.load_density;
  settle.area_kind = fit.options.area_kind;
  settle.area_measure = fit.options.area_measure;
  settle.correct_plan = correct_plan;
  settle.progress = [&fit](double fraction, const std::string& stage) {
    return report_progress(fit.options.progress, 0.9 + 0.1 * fraction, stage);
  };
  const SettleLoadsResult settled = settle_loads(
      fit.objective, fit.input.faces, state.densities, fit.supported,
      [&fit](const Eigen::MatrixX2d& p) { return fit.input.target->heights(p); }, state.plan, state.heights, settle);
  if (settled.cancelled) return StageEnd::cancelled();
  if (!settled.settled) return StageEnd::failed(settled.message);
  state.loads = settled.loads;
  const bool integrate_dual =
      correct_plan && (fit.method == DescentMethod::GradientDescent || fit.method == DescentMethod::MovingPlan);
  if (integrate_dual) {
    LeastSquaresReciprocalOptions final_options = fit.options.reciprocal;
    final_options.tolerance_deg = fit.options.final_tolerance_deg;
    LeastSquaresReciprocal(fit.topology, fit.input.edges, fit.supported, final_options)
        .integrate_force_diagram(state.plan, state.dual, state.densities);
  }
  return {};
}

// 4a then 4b on the state of descent step `step` (unless a test refuses it).
StageEnd last_pass_at(FitStages& fit, FitState& state, BestFitResult& result, int step) {
  if (fit.options.last_pass_admits && !fit.options.last_pass_admits(step))
    return StageEnd::failed("the last pass was refused at descent step " + std::to_string(step) +
                            " (BestFitOptions::last_pass_admits)");
  StageEnd end = last_pass_scale(fit, state, result);
  if (end.kind == StageEnd::Done) end = settle_loads_stage(fit, state);
  return end;
}

// Stage 4: 4a then 4b. When they fail on the moving-plan descent's final
// state (loads that do not settle on it: the descent judges each step by one
// round of its loads only), they run again from its checkpoints, newest
// first: the fit is the last state whose loads settle. Failing everywhere,
// the final state's failure is reported with the figures of the descent's
// final state, as the descent left it: not of what the failed pass made of it
// (heights of 2e5 from loads that ran away).
StageEnd last_pass(FitStages& fit, FitState& state, BestFitResult& result) {
  const FitState descended = state;
  StageEnd end = last_pass_at(fit, state, result, result.iterations);
  if (end.kind != StageEnd::Failed) return end;
  auto report_descended = [&] {
    state = descended;
    end.message += "; the figures below are the descent's state at step " + std::to_string(result.iterations) +
                   ", before the last pass";
    return end;
  };
  if (state.checkpoints.empty()) return report_descended();
  for (auto k = descended.checkpoints.size(); k-- > 0;) {
    const MovingPlanCheckpoint& at = descended.checkpoints[k];
    state.densities = at.densities;
    state.plan = at.plan;
    state.heights = at.heights;
    fit.diagrams->integrate_force_diagram(state.plan, state.dual, state.densities);
    StageEnd again = last_pass_at(fit, state, result, at.step);
    if (again.kind == StageEnd::Cancelled) return again;
    if (again.kind == StageEnd::Done) {
      // The report describes the state written: that step's, not converged.
      result.moving_plan.fallback_step = at.step;
      result.iterations = at.step;
      result.stop_reason = StopReason::CheckpointFallback;
      result.window_gain = -1;
      result.moving_plan.largest_plan_move = (state.plan - fit.input.plan).rowwise().norm().maxCoeff();
      return again;
    }
  }
  return report_descended();
}

// Stage 5a: the figures of the result: f, the angle, the residual of
// Panozzo Eq. 1, d_H and the worst vertex. False when the result is not finite.
bool measure_result_figures(const FitStages& fit, const FitState& state, BestFitResult& result) {
  const BestFitInput& input = fit.input;
  const int num_vertices = static_cast<int>(state.plan.rows());
  result.vertices = lift(state.plan, state.heights);
  result.force_densities = state.densities;
  result.force_diagram = state.dual;
  result.target_heights = input.target->heights(state.plan);
  result.loads = fit.loads(state.plan, state.heights);
  result.final_energy = 0;
  for (int v = 0; v < num_vertices; ++v)
    if (!fit.supported[v]) result.final_energy += std::pow(state.heights(v) - result.target_heights(v), 2);
  result.reciprocal_max_angle_deg = reciprocal_max_angle_deg(fit.topology, state.plan, state.dual, input.edges);
  const Eigen::VectorXd areas =
      vertex_dual_areas(result.vertices, input.faces, fit.options.area_kind, fit.options.area_measure);
  result.max_relative_residual = max_relative_equilibrium_residual(
      result.vertices, input.edges, state.densities, result.loads, areas, fit.options.load_density, fit.supported);
  const TriangleMesh target_surface = target_surface_of(input, fit.options);
  result.hausdorff = hausdorff_to_target(triangle_mesh(result.vertices, input.faces), target_surface, fit.options);
  result.hausdorff_normalized = result.hausdorff / bounding_box_diagonal(target_surface);
  result.angle_measured = result.surface_measured = result.residual_measured = true;
  if (!result.vertices.allFinite() || !result.force_diagram.allFinite()) return false;
  for (int v = 0; v < num_vertices; ++v)
    if (!fit.supported[v] && std::abs(state.heights(v) - result.target_heights(v)) > result.worst_deviation) {
      result.worst_deviation = std::abs(state.heights(v) - result.target_heights(v));
      result.worst_vertex = v;
    }
  return true;
}

// Stage 5b: a target whose open edge is straight under load cannot stand (no
// finite force density holds it): never a silent closest surface.
void straight_open_edge_verdict(const FitStages& fit, const FitState& state, BestFitResult& result) {
  const BestFitInput& input = fit.input;
  const std::vector<StraightOpenEdge> straight = straight_loaded_open_edges(
      fit.topology, input.plan, input.target->heights(input.plan), input.edges, fit.supported);
  if (straight.empty()) return;
  const double diagonal = bounding_box_diagonal(target_surface_of(input, fit.options));
  std::ostringstream message;
  message << "target cannot stand: ";
  double worst = 0;
  for (size_t k = 0; k < straight.size(); ++k) {
    double deviation = 0;
    for (int v : straight[k].vertices)
      deviation = std::max(deviation, std::abs(state.heights(v) - result.target_heights(v)));
    worst = std::max(worst, deviation);
    result.straight_open_edge_vertices += static_cast<int>(straight[k].vertices.size());
    if (k) message << "; ";
    message << "open edge chain v" << straight[k].first << "..v" << straight[k].last << " ("
            << straight[k].vertices.size() << " vertices) is straight under load"
            << (straight[k].largest_sag > 1e-9 * diagonal ? " (it sags)" : "")
            << ", the best-fit surface deviates by " << deviation << " there";
  }
  result.straight_open_edge_deviation = worst;
  message << " (an open edge must rise like an arch between its supports: a straight one needs infinite thrust)";
  if (fit.options.allow_approximate) {
    result.status = "approximate: " + message.str();
    result.approximate = true;
  } else {
    result.success = false;
    result.message = message.str() + "; allow_approximate (--allow-approximate) accepts the closest surface";
  }
}

// Stage 5c: a fit farther than max_hausdorff_normalized, and diagrams the
// last pass left farther from reciprocal than the tolerance, are failures.
void distance_and_angle_verdicts(const FitStages& fit, const FitState& state, BestFitResult& result) {
  const BestFitOptions& options = fit.options;
  if (options.max_hausdorff_normalized > 0 && result.hausdorff_normalized > options.max_hausdorff_normalized) {
    std::ostringstream message;
    message << "the target cannot stand as given: the closest self-supporting surface found is "
            << result.hausdorff_normalized << " of the diagonal away (limit " << options.max_hausdorff_normalized
            << "); the worst vertex is " << result.worst_vertex << " at (" << state.plan(result.worst_vertex, 0)
            << ", " << state.plan(result.worst_vertex, 1) << "), " << result.worst_deviation
            << " from its target height";
    result.success = false;
    result.message = message.str();
  }
  if (result.reciprocal_max_angle_deg > options.reciprocal.tolerance_deg) {
    std::ostringstream message;
    message << "the last pass left Gamma and Gamma* " << result.reciprocal_max_angle_deg
            << " degrees from reciprocal (tolerance " << options.reciprocal.tolerance_deg << ")";
    if (!state.last_diagrams.success) message << "; " << state.last_diagrams.message;
    result.success = false;
    result.message = message.str();
  }
}

// A fit that the last pass could not put in equilibrium with its own loads
// is not a self-supporting fit (Bumps at 20,600 vertices with the loads held
// within a step: stationary, f 13.8 -> 2,286, max relative residual 6e65).
// f above its value after the scale fit is no such test: short fits of four
// examples (4-5 steps) end 2-5 % above it, their loads refreshed.
void equilibrium_verdict(const BestFitOptions& options, BestFitResult& result) {
  if (!result.success || result.max_relative_residual <= options.max_relative_residual) return;
  std::ostringstream message;
  message << "the result is not in equilibrium with its own loads: max relative residual "
          << result.max_relative_residual << " (tolerance " << options.max_relative_residual << ")";
  if (result.max_relative_residual > 1)  // not round-off: the heights ran away under their own weight
    message << ": the loads ran away, the surface cannot carry its own weight"
            << (options.stop.runaway_factor > 0 ? "" : " (stop_runaway_factor 0: e.g. 10 stops the descent before they do)");
  result.success = false;
  result.message = message.str();
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

BestFitResult best_fit(const BestFitInput& input, const BestFitOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  BestFitResult result;
  std::vector<bool> supported = checked_supports(input);
  result.topology = force_diagram_topology(static_cast<int>(input.plan.rows()), input.faces, input.edges, supported);
  check_every_part_supported(input, result.topology, supported);
  result.method_used = resolved_method(options.method, result.topology, supported);
  FitStages fit(input, options, std::move(supported), result.topology, result.method_used);
  FitState state;
  state.plan = input.plan;

  // Stages 1-4; the first that does not end Done ends the fit.
  StageEnd end = reciprocal_diagrams_stage(fit, state, result);
  if (end.kind == StageEnd::Done) end = first_scale_stage(fit, state, result);
  if (end.kind == StageEnd::Done) end = descent_stage(fit, state, result);
  if (end.kind == StageEnd::Done) end = last_pass(fit, state, result);
  if (end.kind != StageEnd::Done) {
    result.success = false;
    result.message = end.message;
    result.cancelled = end.kind == StageEnd::Cancelled;
    result.stop_reason = result.cancelled ? StopReason::Cancelled : StopReason::Failed;
    if (!result.cancelled)  // a cancel is quick: no figures
      measure_reached_figures(input, options, fit.supported, state.plan, state.dual, state.heights, result);
    result.seconds = seconds_since(start);
    return result;
  }

  // Stage 5: figures and verdicts.
  const auto figures_start = std::chrono::steady_clock::now();
  result.fit_seconds = std::chrono::duration<double>(figures_start - start).count();
  if (!measure_result_figures(fit, state, result)) {
    result.success = false;
    result.message = "the result is not finite";
    result.stop_reason = StopReason::Failed;
    result.seconds = seconds_since(start);
    return result;
  }
  result.success = true;
  result.converged = is_converged(result.stop_reason);
  result.status = "self-supporting fit";
  straight_open_edge_verdict(fit, state, result);
  distance_and_angle_verdicts(fit, state, result);
  equilibrium_verdict(options, result);
  result.seconds = seconds_since(start);
  result.figures_seconds = seconds_since(figures_start);
  return result;
}

}  // namespace voussoir
