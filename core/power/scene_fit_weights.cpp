#include "core/power/scene_fit_weights.h"

#include <algorithm>

#include "core/edge_rows.h"
#include "core/input_error.h"
#include "core/scene_triangles.h"
#include "core/vertical_equilibrium.h"

namespace voussoir {
namespace {

// The fitted Hodge stars on the scene's edges (each must be a triangle edge).
Eigen::VectorXd scene_force_densities(const Scene& scene, const WeightsFromMeshResult& fit, const std::string& source) {
  const std::vector<int> fitted_edge = edge_rows_in(scene.edges, fit.edges, scene.num_vertices());
  Eigen::VectorXd force_densities(scene.num_edges());
  for (int e = 0; e < scene.num_edges(); ++e) {
    const int row = fitted_edge[static_cast<size_t>(e)];
    if (row < 0)
      throw InputError(source, "edges[" + std::to_string(e) + "]", "is not an edge of the triangles",
                       "leave out \"edges\" or list only triangle edges");
    force_densities(e) = fit.constrained[row] ? fit.hodge_stars(row) : 0.0;
  }
  return force_densities;
}

nlohmann::json report_of(const SceneFitWeightsResult& result) {
  const WeightsFromMeshResult& fit = result.fit;
  nlohmann::json report = {{"command", "fit-weights"},
                           {"message", fit.message},
                           {"objective", fit.objective},
                           {"relative_objective", fit.relative_objective},
                           {"max_relative_residual", fit.max_relative_equilibrium_residual},
                           {"constraint_violation", fit.constraint_violation},
                           {"min_hodge_star", fit.min_hodge_star},
                           {"active_edges", fit.num_active_edges},
                           {"pinned_vertices", fit.pinned_vertices},
                           {"excluded_vertices", fit.excluded_vertices},
                           {"kkt_residual", fit.kkt_residual},
                           {"outer_iterations", fit.outer_iterations},
                           {"newton_steps", fit.newton_steps},
                           {"ceres_iterations", fit.inner_iterations},
                           {"seconds", fit.seconds},
                           {"num_segments", fit.segments.size()},
                           {"max_segment_plane_misfit", fit.max_segment_plane_misfit}};
  if (result.reproduced_max_height_difference >= 0) {
    report["reproduced_max_height_difference"] = result.reproduced_max_height_difference;
    report["reproduced_max_height_difference_over_diagonal"] =
        result.diagonal > 0 ? result.reproduced_max_height_difference / result.diagonal : 0.0;
  }
  return report;
}

}  // namespace

SceneFitWeightsResult fit_scene_weights(Scene& scene, const std::string& source, const SceneFitWeightsOptions& options) {
  const int num_vertices = scene.num_vertices();
  const Eigen::MatrixX3i triangles = scene_triangles(scene, source, "fit-weights needs triangles", "triangulate the mesh");
  if (scene.loads.size() != num_vertices)
    throw InputError(source, "loads", "missing", "give one vertical load per vertex");
  if (options.fixed_vertex < 0 || options.fixed_vertex >= num_vertices)
    throw InputError(source, "--fixed-vertex", "out of range", "give a vertex index");
  WeightsFromMeshOptions fit_options;
  fit_options.fixed_vertex = options.fixed_vertex;
  fit_options.verbose = options.verbose;
  if (!options.from_zero && scene.weights.size() == num_vertices) fit_options.initial_weights = scene.weights;

  SceneFitWeightsResult result;
  try {
    result.fit = weights_from_mesh(scene.vertices, triangles, scene.supported_mask(), scene.loads, fit_options);
  } catch (const InputError& error) {
    throw error.in(source);
  }
  const WeightsFromMeshResult& fit = result.fit;
  if (!fit.success)
    throw NumericalFailure(source + ": " + fit.message + " (objective " + std::to_string(fit.objective) +
                           ", min Hodge star " + std::to_string(fit.min_hodge_star) + ")");
  const Eigen::VectorXd force_densities = scene_force_densities(scene, fit, source);

  // The mesh these weights produce on this triangulation, against the input.
  std::vector<bool> supported = scene.supported_mask();
  for (int v : fit.excluded_vertices) supported[v] = true;  // hidden: not part of the mesh
  const VerticalEquilibriumResult reproduced =
      solve_vertical_equilibrium(scene.edges, supported, force_densities, scene.loads, scene.vertices.col(2));
  result.diagonal = (scene.vertices.colwise().maxCoeff() - scene.vertices.colwise().minCoeff()).norm();
  if (reproduced.success)
    result.reproduced_max_height_difference = (reproduced.heights - scene.vertices.col(2)).lpNorm<Eigen::Infinity>();

  scene.weights = fit.weights;
  scene.force_densities = force_densities;
  // Fitted segment tuples, derived from the weights like from-weights writes them.
  if (!fit.segments.empty() || scene.segments) scene.segments = fit.segments;
  scene.report = report_of(result);
  return result;
}

}  // namespace voussoir
