#include "core/power/scene_fit_weights.h"

#include <algorithm>
#include <cstdio>

#include "core/edge_rows.h"
#include "core/input_error.h"
#include "core/power/triangle_edge_topology.h"
#include "core/scene_triangles.h"
#include "core/support_reactions.h"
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

// Liu et al. 2013 Sec. 3.3: a power diagram closes the cell of every interior
// vertex, so the fitted stars balance horizontally at interior supports too.
// The input's force densities (a best-fit result's) may lean on them: the
// largest horizontal reaction (core/support_reactions.h) over the thrust
// sum_j |q_ij| |p_j - p_i| at an interior supported vertex.
InteriorSupportReaction interior_support_reaction(const Scene& scene, const Eigen::MatrixX3i& triangles) {
  InteriorSupportReaction reaction;
  const int num_vertices = scene.num_vertices();
  if (scene.force_densities.size() != scene.num_edges()) return reaction;
  std::vector<bool> on_boundary(num_vertices, false);
  const TriangleEdgeTopology topology = triangle_edge_topology(triangles, num_vertices);
  for (Eigen::Index e = 0; e < topology.edges.rows(); ++e)
    if (topology.is_boundary(e)) on_boundary[topology.edges(e, 0)] = on_boundary[topology.edges(e, 1)] = true;
  const std::vector<bool> supported = scene.supported_mask();
  const SupportReactionsResult reactions =
      support_reactions(scene.vertices, scene.edges, scene.force_densities, Eigen::VectorXd(), supported);
  Eigen::VectorXd thrust = Eigen::VectorXd::Zero(num_vertices);
  for (int e = 0; e < scene.num_edges(); ++e) {
    const double force = std::abs(scene.force_densities(e)) *
                         (scene.vertices.row(scene.edges(e, 1)) - scene.vertices.row(scene.edges(e, 0))).head<2>().norm();
    thrust(scene.edges(e, 0)) += force;
    thrust(scene.edges(e, 1)) += force;
  }
  for (int v = 0; v < num_vertices; ++v) {
    if (!supported[v] || on_boundary[v] || !(thrust(v) > 0)) continue;
    const double ratio = reactions.reactions.row(v).head<2>().norm() / thrust(v);
    if (reaction.vertex < 0 || ratio > reaction.ratio) reaction = {ratio, v};
  }
  return reaction;
}

nlohmann::json report_of(const SceneFitWeightsResult& result) {
  const WeightsFromMeshResult& fit = result.fit;
  nlohmann::json report = {{"command", "fit-weights"},
                           {"message", fit.message},
                           {"reproduced", fit.reproduced},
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
  if (result.interior_support_reaction.vertex >= 0) {
    report["interior_support_horizontal_reaction"] = result.interior_support_reaction.ratio;
    report["interior_support_vertex"] = result.interior_support_reaction.vertex;
  }
  if (result.reproduced_max_height_difference >= 0) {
    report["reproduced_max_height_difference"] = result.reproduced_max_height_difference;
    report["reproduced_max_height_difference_over_diagonal"] =
        result.diagonal > 0 ? result.reproduced_max_height_difference / result.diagonal : 0.0;
    report["reproduced_max_height_difference_over_height_range"] =
        result.height_range > 0 ? result.reproduced_max_height_difference / result.height_range : 0.0;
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
  WeightsFromMeshResult& fit = result.fit;
  result.interior_support_reaction = interior_support_reaction(scene, triangles);
  if (fit.success && !fit.reproduced && result.interior_support_reaction.ratio > 1e-3) {
    char why[200];
    std::snprintf(why, sizeof why,
                  "; the input's force densities lean on interior support vertices[%d] (horizontal reaction %.3g of "
                  "its thrust), and power cells close there",
                  result.interior_support_reaction.vertex, result.interior_support_reaction.ratio);
    fit.message += why;
  }
  if (!fit.success) {
    char figures[160];
    std::snprintf(figures, sizeof figures, " (relative objective %.3g, max relative residual %.3g, min Hodge star %.3g)",
                  fit.relative_objective, fit.max_relative_equilibrium_residual, fit.min_hodge_star);
    throw NumericalFailure(source + ": " + fit.message + figures);
  }
  const Eigen::VectorXd force_densities = scene_force_densities(scene, fit, source);

  // The mesh these weights produce on this triangulation, against the input.
  std::vector<bool> supported = scene.supported_mask();
  for (int v : fit.excluded_vertices) supported[v] = true;  // hidden: not part of the mesh
  const VerticalEquilibriumResult reproduced =
      solve_vertical_equilibrium(scene.edges, supported, force_densities, scene.loads, scene.vertices.col(2));
  result.diagonal = (scene.vertices.colwise().maxCoeff() - scene.vertices.colwise().minCoeff()).norm();
  result.height_range = scene.vertices.col(2).maxCoeff() - scene.vertices.col(2).minCoeff();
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
