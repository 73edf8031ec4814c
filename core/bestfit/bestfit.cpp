#include "core/bestfit/bestfit.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "core/bestfit/active_set_descent.h"
#include "core/bestfit/equilibrium_residual.h"
#include "core/bestfit/fit_objective.h"
#include "core/bestfit/moving_plan_descent.h"
#include "core/bestfit/scale_fit.h"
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
  result.hausdorff = hausdorff_distance(triangle_mesh(vertices, input.faces), target, options.hausdorff_spacing);
  result.hausdorff_normalized = result.hausdorff / bounding_box_diagonal(target);
  const Eigen::VectorXd targets = input.target->heights(plan);
  for (Eigen::Index v = 0; v < heights.size(); ++v)
    if (!supported[v] && std::abs(heights(v) - targets(v)) > result.worst_deviation) {
      result.worst_deviation = std::abs(heights(v) - targets(v));
      result.worst_vertex = static_cast<int>(v);
    }
  result.surface_measured = true;
}

}  // namespace

std::string reached_figures(const BestFitResult& result) {
  std::ostringstream figures;
  if (result.angle_measured) figures << "reciprocal_max_angle_deg " << result.reciprocal_max_angle_deg << ", ";
  if (result.surface_measured) {
    figures << "hausdorff_normalized " << result.hausdorff_normalized << ", ";
    if (result.residual_measured) figures << "max_relative_residual " << result.max_relative_residual << ", ";
  }
  if (!result.angle_measured && !result.surface_measured) figures << "no figure measured yet: ";
  else if (!result.surface_measured) figures << "no surface yet, so no d_H: ";
  figures << result.iterations << " descent steps (" << stop_reason_name(result.stop_reason) << "), "
          << result.reciprocal_iterations << " least-squares reciprocal iterations";
  return figures.str();
}

std::string step_limit_summary(const BestFitResult& result) {
  if (result.stop_reason != StopReason::StepLimit) return "";
  std::ostringstream line;
  line << "stopped at the step limit after " << result.iterations << " descent steps, not converged";
  if (result.window_gain >= 0)
    line << " (f fell " << 100 * result.window_gain << " % over the last " << result.window_steps << " steps)";
  line << "; --max-iterations raises the limit";
  return line.str();
}

TriangleMesh sample_target_surface(const HeightTarget& target, const Eigen::MatrixX2d& plan,
                                   const std::vector<std::vector<int>>& faces, int subdivisions) {
  const int k = std::max(1, subdivisions);
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector3i> triangles;
  for (const auto& face : faces)
    for (size_t corner = 1; corner + 1 < face.size(); ++corner) {
      const Eigen::Vector2d a = plan.row(face[0]).transpose(), b = plan.row(face[corner]).transpose(),
                            c = plan.row(face[corner + 1]).transpose();
      const int base = static_cast<int>(points.size());
      auto index = [&](int i, int j) { return base + i * (k + 1) - i * (i - 1) / 2 + j; };
      for (int i = 0; i <= k; ++i)
        for (int j = 0; i + j <= k; ++j) {
          const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(i) / k) + (c - a) * (static_cast<double>(j) / k);
          points.emplace_back(p.x(), p.y(), target.height(p.x(), p.y()));
        }
      for (int i = 0; i < k; ++i)
        for (int j = 0; i + j < k; ++j) {
          triangles.emplace_back(index(i, j), index(i + 1, j), index(i, j + 1));
          if (i + j + 1 < k) triangles.emplace_back(index(i + 1, j), index(i + 1, j + 1), index(i, j + 1));
        }
    }
  TriangleMesh mesh;
  mesh.vertices.resize(static_cast<Eigen::Index>(points.size()), 3);
  for (size_t v = 0; v < points.size(); ++v) mesh.vertices.row(static_cast<Eigen::Index>(v)) = points[v].transpose();
  mesh.triangles.resize(static_cast<Eigen::Index>(triangles.size()), 3);
  for (size_t t = 0; t < triangles.size(); ++t) mesh.triangles.row(static_cast<Eigen::Index>(t)) = triangles[t].transpose();
  return mesh;
}

BestFitResult best_fit(const BestFitInput& input, const BestFitOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  BestFitResult result;
  const int num_vertices = static_cast<int>(input.plan.rows());
  const Eigen::MatrixX2i& edges = input.edges;
  if (!input.target) throw InputError("bestfit", "target", "is missing", "give a target height field");
  if (num_vertices == 0 || input.faces.empty())
    throw InputError("bestfit", "form diagram", "is empty", "give vertices and faces, or a domain to triangulate");
  if (input.supports.empty())
    throw InputError("bestfit", "supports", "no vertex is supported, so nothing can stand",
                     "support the boundary, boundary segments or interior points");
  std::vector<bool> supported(static_cast<size_t>(num_vertices), false);
  for (int v : input.supports) supported[v] = true;

  result.topology = force_diagram_topology(num_vertices, input.faces, edges, supported);
  const ForceDiagramTopology& topology = result.topology;
  {
    Eigen::VectorXd unit(edges.rows());
    for (Eigen::Index e = 0; e < edges.rows(); ++e) unit(e) = topology.in_form[e] ? 1.0 : 0.0;
    const int floating = first_unsupported_floating_vertex(num_vertices, edges, unit, supported);
    if (floating >= 0)
      throw InputError("bestfit", "vertices[" + std::to_string(floating) + "]",
                       "is unsupported and its part of the form diagram holds no support, so it cannot stand",
                       "support a vertex of that part");
  }
  DescentMethod method = options.method;
  if (method == DescentMethod::Automatic) {
    const auto form_edges = std::count(topology.in_form.begin(), topology.in_form.end(), true);
    const auto free_vertices = std::count(supported.begin(), supported.end(), false);
    method = form_edges < kMovingPlanEdgesPerVertex * free_vertices ? DescentMethod::MovingPlan
                                                                    : DescentMethod::ReciprocalLBFGS;
  }
  result.method_used = method;
  const double density = options.load_density;
  auto compute_loads = [&](const Eigen::MatrixX2d& plan, const Eigen::VectorXd& heights) {
    return area_loads(lift(plan, heights), input.faces, density, options.area_kind, options.area_measure);
  };
  // The state, as far as it was reached (a failure reports its figures).
  Eigen::MatrixX2d plan = input.plan, dual;
  Eigen::VectorXd heights;
  auto finish_failed = [&](const std::string& message, bool measure) {
    result.success = false;
    result.message = message;
    if (result.stop_reason != StopReason::Cancelled) result.stop_reason = StopReason::Failed;
    if (measure) measure_reached_figures(input, options, supported, plan, dual, heights, result);
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
  };
  auto fail = [&](const std::string& message) { return finish_failed(message, true); };
  auto cancel = [&] {  // quick: no figures
    result.cancelled = true;
    result.stop_reason = StopReason::Cancelled;
    return finish_failed(cancelled_message(), false);
  };

  // 1. Least-squares reciprocal diagrams (Panozzo Sec. 5.1).
  dual = initial_force_diagram(topology, plan, input.faces, edges);
  // Progress: the diagrams take the first tenth, the descent the next eight, the last pass the rest.
  LeastSquaresReciprocalOptions first_options = options.reciprocal;
  if (options.progress)
    first_options.progress = [&](double fraction, const std::string& stage) {
      return options.progress(0.1 * fraction, stage);
    };
  const LeastSquaresReciprocal diagrams(topology, edges, supported, first_options);
  const LeastSquaresReciprocalResult initial = diagrams.run(plan, dual);
  result.reciprocal_iterations = initial.iterations;
  result.reciprocal_seconds = initial.seconds;
  if (initial.cancelled) return cancel();
  if (!initial.success) return fail(initial.message);
  Eigen::VectorXd densities = reciprocal_force_densities(topology, plan, dual, edges);
  if (!(densities.maxCoeff() > 0)) return fail("the reciprocal diagram collapsed: every force density is zero");
  floor_force_densities(densities, topology);

  // 2. Scale fit (Panozzo Eq. 15-17).
  FitObjective objective(num_vertices, edges, supported);
  Eigen::VectorXd targets = input.target->heights(plan);
  Eigen::VectorXd loads = compute_loads(plan, targets);
  const ScaleFitResult first_scale = scale_fit(objective, densities, loads, targets);
  if (!first_scale.success) return fail("scale fit failed: " + first_scale.message);
  result.scale = first_scale.scale;
  densities /= first_scale.scale;
  dual /= first_scale.scale;
  heights = first_scale.heights;
  result.initial_energy = first_scale.energy;

  // 3. Descent with reciprocity kept (Panozzo Sec. 5.2, Appendix), until it converges
  // (descent_stop.h) or runs out of steps.
  DescentStopOptions stop = options.stop;
  result.window_steps = stop.window;
  TriangleMesh stop_target;
  if (stop.hausdorff_every > 0) {
    stop_target = target_surface_of(input, options);
    const double diagonal = bounding_box_diagonal(stop_target);
    stop.distance = [&, diagonal](const Eigen::MatrixX2d& p, const Eigen::VectorXd& z) {
      return hausdorff_distance(triangle_mesh(lift(p, z), input.faces), stop_target, options.hausdorff_spacing) /
             diagonal;
    };
  }
  bool ceres_step_limit = false;
  if (method == DescentMethod::CeresLineSearch) {
    targets = input.target->heights(plan);
    CeresDescentOptions ceres_options = options.ceres;
    ceres_options.max_iterations = options.max_iterations;
    ceres_options.progress = [&](double fraction, const std::string& stage) {
      return report_progress(options.progress, 0.1 + 0.8 * fraction, stage);
    };
    const CeresDescentResult descent = ceres_descent(
        topology, plan, edges, targets, [&](const Eigen::VectorXd& z) { return compute_loads(plan, z); }, objective,
        dual, heights, ceres_options);
    result.iterations = descent.iterations;
    result.descent_evaluations = descent.evaluations;
    result.raised_edges = descent.raised_edges;
    result.tension_edges = descent.tension_edges;
    result.descent_termination = descent.termination;
    ceres_step_limit = descent.step_limit;
    if (descent.cancelled) return cancel();
    if (!descent.success) return fail(descent.message);
    densities = reciprocal_force_densities(topology, plan, dual, edges);
    floor_force_densities(densities, topology);
  }
  // After the Ceres descent: the active-set descent (active_set_descent.h)
  // polishes with Gauss-Newton (at most gauss_newton_polish passes), after a
  // short L-BFGS phase when the penalty left edges in tension (it lets those
  // edges rise to w >= 0).
  const bool ceres_polish = method == DescentMethod::CeresLineSearch;
  if (method == DescentMethod::MovingPlan) {
    densities = reciprocal_force_densities(topology, plan, dual, edges);
    const int raised = raise_to_median_fraction(densities, topology.in_form, 1e-2);
    if (raised < 0)
      return fail("no edge of the form diagram is in compression after the first reciprocal diagram, so the "
                  "moving-plan descent has no start (fix: try --method lbfgs, or a form diagram that follows the "
                  "force flow)");
    result.raised_edges = raised;
    MovingPlanDescentOptions plan_options;
    plan_options.max_iterations = options.max_iterations;
    plan_options.plan_weight = options.plan_weight;
    plan_options.relative_tolerance = options.relative_tolerance;
    plan_options.absolute_tolerance = options.absolute_tolerance;
    plan_options.stop = stop;
    plan_options.progress = [&](double fraction, const std::string& stage) {
      return report_progress(options.progress, 0.1 + 0.8 * fraction, stage);
    };
    const MovingPlanDescentResult descent = moving_plan_descent(
        input.faces, edges, topology.in_form, supported, *input.target,
        [&](const Eigen::MatrixX2d& p, const Eigen::VectorXd& z) { return compute_loads(p, z); }, objective,
        input.plan, densities, plan, heights, plan_options);
    result.iterations = descent.iterations;
    result.largest_plan_move = descent.largest_plan_move;
    result.stop_reason = descent.stop_reason;
    result.window_gain = descent.window_gain;
    if (descent.cancelled) return cancel();
    if (!descent.success) return fail(descent.message);
    diagrams.integrate_force_diagram(plan, dual, densities);
  } else if (method == DescentMethod::ReciprocalLBFGS || method == DescentMethod::GaussNewton ||
      ceres_polish) {
    const bool ceres_lbfgs = ceres_polish && result.tension_edges > 0;
    ActiveSetDescentOptions descent_options;
    descent_options.gauss_newton = method == DescentMethod::GaussNewton;
    descent_options.start_with_polish = ceres_polish && !ceres_lbfgs;
    descent_options.first_phase_steps = ceres_lbfgs ? options.lbfgs_steps_between_polishes : options.max_iterations;
    descent_options.cg_iterations = options.cg_iterations;
    descent_options.gauss_newton_polish = options.gauss_newton_polish;
    descent_options.polish_relative_decrease = options.polish_relative_decrease;
    descent_options.polish_cycles = options.polish_cycles;
    descent_options.lbfgs_steps_between_polishes = options.lbfgs_steps_between_polishes;
    descent_options.max_projector_updates = options.max_projector_updates;
    descent_options.relative_tolerance = options.relative_tolerance;
    descent_options.absolute_tolerance = options.absolute_tolerance;
    descent_options.stop = stop;
    descent_options.step_offset = result.iterations;
    descent_options.progress_steps = std::max(1, options.max_iterations + options.gauss_newton_polish);
    descent_options.progress = [&](double fraction, const std::string& stage) {
      return report_progress(options.progress, 0.1 + 0.8 * fraction, stage);
    };
    targets = input.target->heights(plan);
    const ActiveSetDescentResult descent = active_set_descent(
        topology, plan, edges, targets, [&](const Eigen::VectorXd& z) { return compute_loads(plan, z); }, objective,
        result.initial_energy, dual, heights, descent_options);
    result.iterations += descent.iterations;
    result.active_set_changes = descent.active_set_changes;
    result.stop_reason = descent.stop_reason;
    // After Ceres: its rounds' budget, and Ceres' own tests when no polish step followed.
    if (ceres_polish && (ceres_step_limit || descent.iterations == 0))
      result.stop_reason = ceres_step_limit ? StopReason::StepLimit : StopReason::ConvergedGain;
    result.window_gain = descent.window_gain;
    if (descent.cancelled) return cancel();
    if (!descent.success) return fail(descent.message);
    densities = descent.force_densities;
  } else {
    // The paper's steepest descent in w (Panozzo Eq. 20) with an Armijo backtracking
    // line search; after each step one least-squares diagram iteration moves
    // Gamma and Gamma* towards |e*| = w |e| (Panozzo Eq. 22). w stays the state
    // ("a single iteration is sufficient to approximately enforce the
    // constraints"); the last pass makes the diagrams exactly reciprocal.
    double step = -1;
    double energy = result.initial_energy;
    GainWindow gain_window(stop.window, stop.relative_gain);
    HausdorffStop hausdorff_stop(stop);
    result.stop_reason = StopReason::StepLimit;
    for (int iteration = 0; iteration < options.max_iterations; ++iteration) {
      if (!report_progress(options.progress, 0.1 + 0.8 * iteration / double(options.max_iterations), "descent"))
        return cancel();
      loads = compute_loads(plan, heights);
      targets = input.target->heights(plan);
      if (!objective.set_force_densities(densities, loads, targets))
        return fail("the equilibrium matrix became singular during the descent");
      energy = objective.energy(targets);
      if (!(energy > options.absolute_tolerance * result.initial_energy)) {
        result.stop_reason = StopReason::Fitted;
        break;
      }
      const Eigen::VectorXd gradient = objective.gradient(targets);
      const double slope = -gradient.squaredNorm();
      double trial_step =
          step > 0 ? 2 * step
                   : 0.1 * densities.cwiseAbs().maxCoeff() / std::max(gradient.cwiseAbs().maxCoeff(), 1e-300);
      bool accepted = false;
      Eigen::VectorXd trial_densities;
      double trial_energy = energy;
      for (int halving = 0; halving < 40 && !accepted; ++halving, trial_step /= 2) {
        trial_densities = densities - trial_step * gradient;
        floor_force_densities(trial_densities, topology);
        if (!objective.set_force_densities(trial_densities, loads, targets)) continue;
        trial_energy = objective.energy(targets);
        accepted = trial_energy <= energy + 1e-4 * trial_step * slope;
      }
      if (!accepted) {
        result.stop_reason = StopReason::Stationary;
        break;
      }
      step = trial_step * 2;
      densities = trial_densities;
      heights = objective.heights();
      diagrams.iterate(plan, dual, densities);  // Panozzo Eq. 22
      ++result.iterations;
      const double decrease = energy - trial_energy;
      energy = trial_energy;
      const bool window_stalled = gain_window.record(energy);
      if (hausdorff_stop.record(result.iterations, plan, heights)) {
        result.stop_reason = StopReason::ConvergedHausdorff;
        break;
      }
      if (decrease < options.relative_tolerance * energy || window_stalled) {
        result.stop_reason = StopReason::ConvergedGain;
        break;
      }
    }
    result.window_gain = gain_window.gain();
  }

  // 4. Last pass: exactly reciprocal diagrams, exact scale, exact equilibrium.
  LeastSquaresReciprocalOptions final_options = options.reciprocal;
  final_options.tolerance_deg = options.final_tolerance_deg;
  const LeastSquaresReciprocal final_diagrams(topology, edges, supported, final_options);
  // The L-BFGS iterates are reciprocal already (up to the round-off of the
  // projections, which the integration below removes): no diagram iterations.
  LeastSquaresReciprocalResult last;
  last.success = true;
  if (method == DescentMethod::GradientDescent) {
    // A few diagram iterations towards w (Panozzo Eq. 22); what they leave is removed
    // exactly by the plan correction and the integration below.
    LeastSquaresReciprocalOptions few = final_options;
    few.max_iterations = std::min(few.max_iterations, 200);
    last = LeastSquaresReciprocal(topology, edges, supported, few).run(plan, dual, densities);
  }
  result.final_reciprocal_iterations = last.iterations;
  densities = reciprocal_force_densities(topology, plan, dual, edges);
  floor_force_densities(densities, topology);
  targets = input.target->heights(plan);
  loads = compute_loads(plan, heights);
  const ScaleFitResult last_scale = scale_fit(objective, densities, loads, targets);
  if (!last_scale.success) return fail("final scale fit failed: " + last_scale.message);
  densities /= last_scale.scale;
  dual /= last_scale.scale;
  heights = last_scale.heights;
  // Loads follow the surface: a fixed point of z -> loads(z) -> z, with the
  // plan put in exact horizontal equilibrium for w (Panozzo Eq. 3) each round. After
  // the paper's descent, whose diagrams are only nearly parallel, Gamma* is
  // then integrated from w e.
  // After L-BFGS / Gauss-Newton the correction only removes round-off (the
  // diagrams are reciprocal to ~1e-13) and Gamma* is kept as it is.
  const bool correct_plan = options.exact_horizontal_equilibrium;
  const bool integrate_dual =
      correct_plan && (method == DescentMethod::GradientDescent || method == DescentMethod::MovingPlan);
  double load_change = 0;
  int round = 0;
  for (; round < 300; ++round) {
    if (!report_progress(options.progress, 0.9 + 0.1 * round / 300.0, "last pass")) return cancel();
    const Eigen::VectorXd new_loads = compute_loads(plan, heights);
    load_change = (new_loads - loads).cwiseAbs().maxCoeff() / std::max(new_loads.cwiseAbs().maxCoeff(), 1e-300);
    loads = new_loads;
    if (round > 0 && load_change <= 1e-14) break;
    if (!std::isfinite(load_change) || load_change > 1e6) break;
    if (correct_plan) {
      const Eigen::VectorXd zero = Eigen::VectorXd::Zero(num_vertices);
      for (int axis = 0; axis < 2; ++axis) {
        if (!objective.set_force_densities(densities, zero, plan.col(axis)))
          return fail("the plan correction's system is singular");
        plan.col(axis) = objective.heights();
      }
    }
    targets = input.target->heights(plan);
    for (int v = 0; v < num_vertices; ++v)
      if (supported[v]) heights(v) = targets(v);
    if (!objective.set_force_densities(densities, loads, heights)) return fail("the final solve is singular");
    heights = objective.heights();
  }
  if (!(load_change <= 1e-9)) {
    std::ostringstream message;
    message << "the loads do not settle on the surface they produce (relative change ";
    if (std::isfinite(load_change))
      message << load_change;
    else
      message << "not finite: the heights diverged";
    message << " after "
            << round << " rounds): with these supports the surface grows too steep for its own weight";
    return fail(message.str());
  }
  if (integrate_dual) final_diagrams.integrate_force_diagram(plan, dual, densities);

  // Figures.
  const auto figures_start = std::chrono::steady_clock::now();
  result.fit_seconds = std::chrono::duration<double>(figures_start - start).count();
  result.vertices = lift(plan, heights);
  result.force_densities = densities;
  result.force_diagram = dual;
  result.target_heights = input.target->heights(plan);
  result.loads = compute_loads(plan, heights);
  result.final_energy = 0;
  for (int v = 0; v < num_vertices; ++v)
    if (!supported[v]) result.final_energy += std::pow(heights(v) - result.target_heights(v), 2);
  result.reciprocal_max_angle_deg = reciprocal_max_angle_deg(topology, plan, dual, edges);
  const Eigen::VectorXd areas = vertex_dual_areas(result.vertices, input.faces, options.area_kind, options.area_measure);
  result.max_relative_residual =
      max_relative_equilibrium_residual(result.vertices, edges, densities, result.loads, areas, density, supported);
  const TriangleMesh target_surface = target_surface_of(input, options);
  result.hausdorff = hausdorff_distance(triangle_mesh(result.vertices, input.faces), target_surface,
                                        options.hausdorff_spacing);
  result.hausdorff_normalized = result.hausdorff / bounding_box_diagonal(target_surface);
  result.angle_measured = result.surface_measured = result.residual_measured = true;
  if (!result.vertices.allFinite() || !result.force_diagram.allFinite())
    return finish_failed("the result is not finite", false);
  for (int v = 0; v < num_vertices; ++v)
    if (!supported[v] && std::abs(heights(v) - result.target_heights(v)) > result.worst_deviation) {
      result.worst_deviation = std::abs(heights(v) - result.target_heights(v));
      result.worst_vertex = v;
    }
  result.success = true;
  result.converged = is_converged(result.stop_reason);
  result.status = "self-supporting fit";
  // A target whose open edge is straight under load cannot stand (no finite
  // force density holds it): never a silent closest surface.
  const std::vector<StraightOpenEdge> straight =
      straight_loaded_open_edges(topology, input.plan, input.target->heights(input.plan), edges, supported);
  if (!straight.empty()) {
    std::ostringstream message;
    message << "target cannot stand: ";
    double worst = 0;
    for (size_t k = 0; k < straight.size(); ++k) {
      double deviation = 0;
      for (int v : straight[k].vertices)
        deviation = std::max(deviation, std::abs(heights(v) - result.target_heights(v)));
      worst = std::max(worst, deviation);
      result.straight_open_edge_vertices += static_cast<int>(straight[k].vertices.size());
      if (k) message << "; ";
      message << "open edge chain v" << straight[k].first << "..v" << straight[k].last << " ("
              << straight[k].vertices.size() << " vertices) is straight under load"
              << (straight[k].largest_sag > 1e-9 * bounding_box_diagonal(target_surface) ? " (it sags)" : "")
              << ", the best-fit surface deviates by " << deviation << " there";
    }
    result.straight_open_edge_deviation = worst;
    message << " (an open edge must rise like an arch between its supports: a straight one needs infinite thrust)";
    if (options.allow_approximate) {
      result.status = "approximate: " + message.str();
    } else {
      result.success = false;
      result.message = message.str() + "; allow_approximate (--allow-approximate) accepts the closest surface";
    }
  }
  if (options.max_hausdorff_normalized > 0 && result.hausdorff_normalized > options.max_hausdorff_normalized) {
    std::ostringstream message;
    message << "the target cannot stand as given: the closest self-supporting surface found is "
            << result.hausdorff_normalized << " of the diagonal away (limit " << options.max_hausdorff_normalized
            << "); the worst vertex is " << result.worst_vertex << " at (" << plan(result.worst_vertex, 0) << ", "
            << plan(result.worst_vertex, 1) << "), " << result.worst_deviation << " from its target height";
    result.success = false;
    result.message = message.str();
  }
  if (result.reciprocal_max_angle_deg > options.reciprocal.tolerance_deg) {
    std::ostringstream message;
    message << "the last pass left Gamma and Gamma* " << result.reciprocal_max_angle_deg
            << " degrees from reciprocal (tolerance " << options.reciprocal.tolerance_deg << ")";
    if (!last.success) message << "; " << last.message;
    result.success = false;
    result.message = message.str();
  }
  const auto end = std::chrono::steady_clock::now();
  result.seconds = std::chrono::duration<double>(end - start).count();
  result.figures_seconds = std::chrono::duration<double>(end - figures_start).count();
  return result;
}

}  // namespace voussoir
