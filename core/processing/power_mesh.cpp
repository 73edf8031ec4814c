#include "core/processing/power_mesh.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace voussoir {

void update_power_mesh(PowerMesh& mesh) {
  mesh.topology = triangle_edge_topology(mesh.F, static_cast<int>(mesh.V.rows()));
  update_power_mesh_weights(mesh);
}

void update_power_mesh_weights(PowerMesh& mesh) {
  mesh.hodge_star = hodge_star_cotan(mesh.V, mesh.F, mesh.w, mesh.topology);
  mesh.power_cell_areas = power_cell_areas_from_hodge_star(mesh.V, mesh.w, mesh.topology, mesh.hodge_star);
}

std::vector<bool> boundary_vertex_mask(const TriangleEdgeTopology& topology, int num_vertices) {
  std::vector<bool> boundary(static_cast<size_t>(num_vertices), false);
  for (Eigen::Index e = 0; e < topology.edges.rows(); ++e)
    if (topology.is_boundary(e)) boundary[topology.edges(e, 0)] = boundary[topology.edges(e, 1)] = true;
  return boundary;
}

FreeVertices free_vertices(const PowerMesh& mesh, const std::vector<bool>& supported) {
  const int n = static_cast<int>(mesh.V.rows());
  const std::vector<bool> boundary = boundary_vertex_mask(mesh.topology, n);
  FreeVertices free;
  free.is_free.resize(static_cast<size_t>(n));
  free.index.assign(static_cast<size_t>(n), -1);
  for (int i = 0; i < n; ++i) {
    free.is_free[i] = !boundary[i] && !supported[i];
    if (!free.is_free[i]) continue;
    free.index[i] = static_cast<int>(free.list.size());
    free.list.push_back(i);
  }
  return free;
}

SpreadStatistics spread_statistics(const Eigen::VectorXd& values, const std::vector<bool>& include) {
  SpreadStatistics s;
  double sum = 0, sum_squares = 0;
  int count = 0;
  s.minimum = std::numeric_limits<double>::infinity();
  s.maximum = -s.minimum;
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    if (!include[static_cast<size_t>(i)]) continue;
    sum += values(i);
    sum_squares += values(i) * values(i);
    s.minimum = std::min(s.minimum, values(i));
    s.maximum = std::max(s.maximum, values(i));
    ++count;
  }
  if (count == 0) return SpreadStatistics{};
  s.mean = sum / count;
  const double variance = std::max(0.0, sum_squares / count - s.mean * s.mean);
  s.relative_std = s.mean != 0 ? std::sqrt(variance) / std::abs(s.mean) : 0;
  return s;
}

VerticalEquilibriumResult PowerMeshEquilibrium::solve(const PowerMesh& mesh, const std::vector<bool>& supported,
                                                      const Eigen::VectorXd& loads, const Eigen::VectorXd& heights) {
  solver_.analyze_if_changed(static_cast<int>(mesh.V.rows()), mesh.topology.edges, supported);
  return solver_.solve(mesh.hodge_star, loads, heights);
}

}  // namespace voussoir
