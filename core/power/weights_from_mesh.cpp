#include "core/power/weights_from_mesh.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "core/input_error.h"
#include "core/power/augmented_lagrangian_fit.h"
#include "core/power/boundary_conditions.h"
#include "core/power/hodge_star.h"
#include "core/power/weight_fit_qp.h"
#include "core/power/weight_fit_report.h"

namespace voussoir {
namespace {

const char* kMeshSource = "weights_from_mesh";

// Validates the input; returns the topology.
TriangleEdgeTopology checked_topology(const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& F,
                                      const std::vector<bool>& supported, const Eigen::VectorXd& loads) {
  const int num_vertices = static_cast<int>(vertices.rows());
  if (num_vertices < 3 || F.rows() < 1)
    throw InputError(kMeshSource, "faces", "fewer than 3 vertices or no triangle", "give a triangulated mesh");
  if (static_cast<int>(supported.size()) != num_vertices)
    throw InputError(kMeshSource, "supports", "the support mask has the wrong size", "");
  if (loads.size() != num_vertices)
    throw InputError(kMeshSource, "loads",
                     "has " + std::to_string(loads.size()) + " values for " + std::to_string(num_vertices) +
                         " vertices",
                     "give one load per vertex");
  if (!vertices.allFinite() || !loads.allFinite())
    throw InputError(kMeshSource, "vertices/loads", "not all finite", "");
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    for (int c = 0; c < 3; ++c)
      if (F(f, c) < 0 || F(f, c) >= num_vertices)
        throw InputError(kMeshSource, "faces[" + std::to_string(f) + "]", "vertex index out of range", "");
    const Eigen::Vector2d a = vertices.row(F(f, 0)).head<2>(), b = vertices.row(F(f, 1)).head<2>(),
                          c = vertices.row(F(f, 2)).head<2>();
    const Eigen::Vector2d u = b - a, v = c - a;
    if (!(u.x() * v.y() - u.y() * v.x() > 1e-14 * std::max(u.squaredNorm(), v.squaredNorm())))
      throw InputError(kMeshSource, "faces[" + std::to_string(f) + "]", "the triangle is degenerate or clockwise in plan",
                       "give non-degenerate counter-clockwise triangles");
  }
  try {
    return triangle_edge_topology(F, num_vertices);
  } catch (const std::invalid_argument& error) {
    throw InputError(kMeshSource, "faces", error.what(), "give a manifold, consistently counter-clockwise mesh");
  }
}


}  // namespace

double weights_from_mesh_objective(const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& F,
                                   const std::vector<bool>& supported, const Eigen::VectorXd& loads,
                                   const Eigen::VectorXd& weights) {
  const TriangleEdgeTopology topology = triangle_edge_topology(F, static_cast<int>(vertices.rows()));
  const Eigen::MatrixX2d plan = vertices.leftCols<2>();
  const Eigen::VectorXd star = hodge_star_cotan(plan, F, weights, topology);
  Eigen::VectorXd residual = -loads;
  for (Eigen::Index e = 0; e < topology.edges.rows(); ++e) {
    const int i = topology.edges(e, 0), j = topology.edges(e, 1);
    residual(i) += star(e) * (vertices(i, 2) - vertices(j, 2));
    residual(j) += star(e) * (vertices(j, 2) - vertices(i, 2));
  }
  double objective = 0;
  for (Eigen::Index v = 0; v < residual.size(); ++v)
    if (!supported[v]) objective += residual(v) * residual(v);
  return objective;
}

WeightsFromMeshResult weights_from_mesh(const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& F,
                                        const std::vector<bool>& supported, const Eigen::VectorXd& loads,
                                        const WeightsFromMeshOptions& options) {
  const auto start_time = std::chrono::steady_clock::now();
  const int num_vertices = static_cast<int>(vertices.rows());
  const TriangleEdgeTopology topology = checked_topology(vertices, F, supported, loads);
  const int num_edges = static_cast<int>(topology.edges.rows());
  const Eigen::MatrixX2d plan = vertices.leftCols<2>();
  const Eigen::VectorXd z = vertices.col(2);

  Eigen::VectorXd initial = Eigen::VectorXd::Zero(num_vertices);
  if (options.initial_weights.size() != 0) {
    if (options.initial_weights.size() != num_vertices || !options.initial_weights.allFinite())
      throw InputError(kMeshSource, "weights", "the initial weights have the wrong size or are not finite",
                       "give one finite weight per vertex, or none");
    initial = options.initial_weights;
  }
  if (options.fixed_vertex < 0 || options.fixed_vertex >= num_vertices)
    throw InputError(kMeshSource, "fixed_vertex", "out of range", "");
  const FitVertices fit_vertices = classify_fit_vertices(F, supported, options.fixed_vertex);

  WeightsFromMeshResult result;
  result.pinned_vertices = gauge_vertices(plan, fit_vertices.in_triangle, options.fixed_vertex);
  result.edges = topology.edges;
  result.constrained.assign(num_edges, false);
  for (int e = 0; e < num_edges; ++e) result.constrained[e] = !topology.is_boundary(e);

  // Boundary segments (Liu Sec. 3.4): unsupported boundary vertices must be
  // concave (InputError naming a convex one); each segment k adds the
  // variables (a_k, b_k, h_k). Its open boundary edges are constrained like
  // interior ones, their dual edge ends at (a_k, b_k).
  const BoundaryConditions conditions = boundary_conditions(plan, initial, topology, supported, kMeshSource);
  const int num_segments = static_cast<int>(conditions.segments.size());
  for (int e = 0; e < num_edges; ++e)
    if (conditions.edge_segment[e] >= 0) result.constrained[e] = true;

  const ScaledFit fit = scaled_fit(plan, z, F, topology, conditions, fit_vertices.unsupported, result.constrained,
                                   loads, initial, options.star_margin);
  result.force_density_scale = fit.star_scale;

  std::vector<double> start(fit.num_parameters, 0.0);  // segment offsets start at 0
  for (int v = 0; v < num_vertices; ++v) start[v] = initial(v) / fit.weight_unit;
  const double proximal_weight = num_segments > 0 ? options.proximal_weight_with_segments : options.proximal_weight;
  const AugmentedLagrangianSolution solution =
      augmented_lagrangian_fit(fit, std::move(start), result.pinned_vertices, proximal_weight, options, result);
  const bool converged = solution.converged;
  const AugmentedLagrangianPoint& solved = solution.point;
  result.final_penalty = solved.penalty;

  // Report, from Liu Eq. 5 directly.
  result.weights = fit.weight_unit * Eigen::Map<const Eigen::VectorXd>(solved.parameters.data(), num_vertices);
  for (int v : result.pinned_vertices) result.weights(v) = initial(v);  // exactly, not via the scaling
  result.excluded_vertices = fit_vertices.excluded;
  hide_excluded_vertices(plan, F, fit_vertices.excluded, fit.mean_squared_length, result.weights);
  result.hodge_stars = hodge_star_cotan(plan, F, result.weights, topology);
  report_segments(plan, topology, conditions, fit, solved.parameters, result);
  report_fit_quality(topology, z, loads, fit_vertices.unsupported, solved.multipliers, fit.load_scale, result);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();

  if (!result.weights.allFinite()) {
    result.weights = initial;
    result.success = false;
    result.message = "the fit produced non-finite weights";
    return result;
  }
  set_status(converged, options, result);
  return result;
}

}  // namespace voussoir
