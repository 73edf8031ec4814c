#include "core/power/scene_fit_weights.h"

#include <algorithm>
#include <unordered_map>

#include "core/input_error.h"
#include "core/vertical_equilibrium.h"

namespace voussoir {
namespace {

Eigen::MatrixX3i triangles_of(const Scene& scene, const std::string& source) {
  Eigen::MatrixX3i triangles(static_cast<Eigen::Index>(scene.faces.size()), 3);
  for (size_t f = 0; f < scene.faces.size(); ++f) {
    if (scene.faces[f].size() != 3)
      throw InputError(source, "faces[" + std::to_string(f) + "]",
                       "has " + std::to_string(scene.faces[f].size()) + " vertices; fit-weights needs triangles",
                       "triangulate the mesh");
    for (int c = 0; c < 3; ++c) triangles(static_cast<Eigen::Index>(f), c) = scene.faces[f][c];
  }
  return triangles;
}

// The fitted Hodge stars on the scene's edges (each must be a triangle edge).
Eigen::VectorXd scene_force_densities(const Scene& scene, const WeightsFromMeshResult& fit, const std::string& source) {
  const long long n = scene.num_vertices();
  std::unordered_map<long long, int> fitted_edge;
  for (Eigen::Index e = 0; e < fit.edges.rows(); ++e)
    fitted_edge[static_cast<long long>(fit.edges(e, 0)) * n + fit.edges(e, 1)] = static_cast<int>(e);
  Eigen::VectorXd force_densities(scene.num_edges());
  for (int e = 0; e < scene.num_edges(); ++e) {
    const int i = std::min(scene.edges(e, 0), scene.edges(e, 1)), j = std::max(scene.edges(e, 0), scene.edges(e, 1));
    const auto it = fitted_edge.find(static_cast<long long>(i) * n + j);
    if (it == fitted_edge.end())
      throw InputError(source, "edges[" + std::to_string(e) + "]", "is not an edge of the triangles",
                       "leave out \"edges\" or list only triangle edges");
    force_densities(e) = fit.constrained[it->second] ? fit.hodge_stars(it->second) : 0.0;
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
  const Eigen::MatrixX3i triangles = triangles_of(scene, source);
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
