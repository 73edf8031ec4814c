#include "core/bestfit/scene_bestfit.h"

#include <algorithm>
#include <cmath>

#include "core/bestfit/bestfit_start.h"
#include "core/bestfit/form_diagram_grid.h"
#include "core/bestfit/start_force_diagram.h"
#include "core/input_error.h"
#include "core/network.h"

namespace voussoir {

using json = nlohmann::json;

namespace {

// The fitted network replaces the scene's: surface, loads, force densities,
// Gamma*, target heights and the boundary of the result's plan.
void write_fit_into_scene(const BestFitResult& result, const BestFitInput& input, Scene& scene) {
  scene.vertices = result.vertices;
  scene.faces = input.faces;
  scene.edges = input.edges;
  scene.edges_from_file = true;
  scene.supports = input.supports;
  scene.loads = result.loads;
  scene.self_weight_loads.resize(0);  // best-fit's loads are its own
  if (scene.thickness.size() != scene.num_vertices()) scene.thickness.resize(0);  // of an earlier network
  scene.force_densities = result.force_densities;
  scene.force_diagram = force_diagram_field(result.topology, result.force_diagram);
  scene.target_heights = result.target_heights;
  const auto final_loops = boundary_loops(result.vertices.leftCols<2>(), input.faces);
  DomainLoops boundary;
  if (!final_loops.empty()) boundary.outer = final_loops[0];
  boundary.holes.assign(final_loops.begin() + std::min<size_t>(1, final_loops.size()), final_loops.end());
  scene.boundary = std::move(boundary);
  scene.segments.reset();  // of an earlier network: its vertices are gone
  scene.initial_triangles.reset();
}

// report: the figures every method has, and the method's own (docs/cli.md).
void write_fit_report(const BestFitResult& result, const BestFitInput& input, const BestFitOptions& options,
                      Scene& scene) {
  json& report = scene.report;
  report = json::object();
  report["solved"] = "bestfit";
  report["target"] = input.target->description();
  report["method"] = options.method == DescentMethod::Automatic
                         ? std::string("auto: ") + descent_method_name(result.method_used)
                         : std::string(descent_method_name(options.method));
  report["vertices"] = scene.num_vertices();
  int unsupported_edges = 0;
  for (bool in_form : result.topology.in_form) unsupported_edges += in_form;
  report["edges"] = scene.num_edges();
  report["unsupported_edges"] = unsupported_edges;
  report["status"] = result.status;
  report["straight_open_edge_vertices"] = result.straight_open_edge_vertices;
  report["straight_open_edge_deviation"] = result.straight_open_edge_deviation;
  report["hausdorff_normalized"] = result.hausdorff_normalized;
  report["hausdorff"] = result.hausdorff;
  report["max_relative_residual"] = result.max_relative_residual;
  report["worst_vertex"] = result.worst_vertex;
  report["worst_deviation"] = result.worst_deviation;
  report["reciprocal_max_angle_deg"] = result.reciprocal_max_angle_deg;
  report["iterations"] = result.iterations;
  report["converged"] = result.converged;
  report["stop_reason"] = stop_reason_name(result.stop_reason);
  report["window_gain"] = result.window_gain;
  report["window_steps"] = result.window_steps;
  report["active_set_changes"] = result.active_set.changes;
  if (result.stop_reason == StopReason::LoadsRanAway) {  // only then: other reports keep their keys
    report["runaway_step"] = result.active_set.runaway_step;
    // Not finite when that state's solve failed: JSON has no infinity, so the key is left out.
    if (std::isfinite(result.active_set.runaway_energy)) report["runaway_energy"] = result.active_set.runaway_energy;
    report["best_energy"] = result.active_set.best_energy;
  }
  if (result.method_used == DescentMethod::MovingPlan) {
    report["largest_plan_move"] = result.moving_plan.largest_plan_move;
    report["raised_edges"] = result.moving_plan.raised_edges;
    report["restarts"] = result.moving_plan.restarts;
    report["best_step"] = result.moving_plan.best_step;
    report["fallback_step"] = result.moving_plan.fallback_step;
  }
  if (result.method_used == DescentMethod::CeresLineSearch) {
    report["descent_evaluations"] = result.ceres.evaluations;
    report["raised_edges"] = result.ceres.raised_edges;
    report["tension_edges"] = result.ceres.tension_edges;
    report["descent_termination"] = result.ceres.termination;
  }
  report["reciprocal_iterations"] = result.reciprocal_iterations;
  report["final_reciprocal_iterations"] = result.final_reciprocal_iterations;
  report["scale"] = result.scale;
  report["initial_energy"] = result.initial_energy;
  report["final_energy"] = result.final_energy;
  report["seconds"] = result.seconds;
  report["fit_seconds"] = result.fit_seconds;
  report["reciprocal_seconds"] = result.reciprocal_seconds;
  report["figures_seconds"] = result.figures_seconds;
  report["convention"] = "sum_j q_ij (z_i - z_j) = F_i at unsupported i";
}

}  // namespace


FormDiagram generate_form_diagram(const Scene& scene, const std::string& source, std::optional<double> spacing) {
  const json& block = bestfit_block(scene, source);
  const DomainSpec domain = read_domain_spec(block, source, read_supports_spec(block, source), spacing);
  return build_lattice_form_diagram(domain);
}

BestFitResult solve_scene_bestfit(Scene& scene, const std::string& source, const SceneBestFitOverrides& overrides) {
  const json block = bestfit_block(scene, source);
  // Every part of the block is read before the form diagram is built.
  BestFitInput input;
  TargetSpec target = read_target_spec(block, source);
  input.target = target.target.get();
  input.target_surface = std::move(target.surface);
  const BestFitOptions options = read_fit_options(block, source, overrides);

  BestFitStart start = bestfit_start(scene, block, source, overrides.spacing);
  input.plan = std::move(start.plan);
  input.faces = std::move(start.faces);
  input.edges = std::move(start.edges);
  input.supports = std::move(start.supports);
  if (read_start_from_force_densities(block, source)) {
    if (scene.num_vertices() == 0 || scene.force_densities.size() != input.edges.rows())
      throw InputError(source, "force_densities",
                       scene.num_vertices() == 0 ? "are needed by \"start\": \"force_densities\", but the form "
                                                   "diagram is generated from the domain"
                                                 : "are missing or not one per edge, but \"start\" asks for them",
                       "give the form diagram with its \"edges\" and \"force_densities\", or drop \"start\"");
    input.start_force_densities = scene.force_densities;
  }
  // The start's force densities are the scene's: their errors name the file.
  const BestFitResult result = [&] {
    try {
      return best_fit(input, options);
    } catch (const StartForceDensitiesError& error) {
      throw error.in(source);
    }
  }();
  if (!result.success)
    throw NumericalFailure(source + ": bestfit failed: " + result.message + " (" + reached_figures(result) + ")");

  write_fit_into_scene(result, input, scene);
  write_fit_report(result, input, options, scene);
  return result;
}

}  // namespace voussoir
