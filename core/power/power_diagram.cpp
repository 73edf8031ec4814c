#include "core/power/power_diagram.h"

#include <unordered_map>

#include "core/cross2.h"

namespace voussoir {

PowerDiagram power_diagram(const Eigen::MatrixX2d& V, const Eigen::VectorXd& w, const Eigen::MatrixX3i& F,
                           const TriangleEdgeTopology& topology, const BoundaryConditions* conditions) {
  PowerDiagram diagram;
  const Eigen::Index num_triangles = F.rows(), num_edges = topology.edges.rows();
  const Eigen::Index num_segments = conditions ? static_cast<Eigen::Index>(conditions->segments.size()) : 0;
  diagram.vertices.resize(num_triangles + num_segments, 2);
  diagram.vertices.topRows(num_triangles) = weighted_circumcenters(V, F, w);
  for (Eigen::Index k = 0; k < num_segments; ++k)
    diagram.vertices.row(num_triangles + k) << conditions->segments[static_cast<size_t>(k)].a,
        conditions->segments[static_cast<size_t>(k)].b;

  diagram.edges.resize(num_edges, 2);
  diagram.signed_dual_ratio.resize(num_edges);
  diagram.closed.assign(static_cast<size_t>(V.rows()), true);
  diagram.cell_areas = Eigen::VectorXd::Zero(V.rows());
  for (Eigen::Index e = 0; e < num_edges; ++e) {
    const int i = topology.edges(e, 0), j = topology.edges(e, 1);
    int left = topology.edge_triangles(e, 0), right = topology.edge_triangles(e, 1);
    if (left < 0 || right < 0) {
      const int segment = conditions ? conditions->edge_segment[static_cast<size_t>(e)] : -1;
      if (segment < 0) {
        diagram.edges.row(e) << -1, -1;
        diagram.signed_dual_ratio(e) = 0;
        diagram.closed[static_cast<size_t>(i)] = diagram.closed[static_cast<size_t>(j)] = false;
        continue;
      }
      // The open side's dual vertex is the segment point (a_k, b_k).
      const int segment_vertex = static_cast<int>(num_triangles) + segment;
      if (left < 0) left = segment_vertex; else right = segment_vertex;
    }
    diagram.edges.row(e) << right, left;
    const Eigen::Vector2d p_i = V.row(i).transpose(), p_j = V.row(j).transpose();
    const Eigen::Vector2d c_left = diagram.vertices.row(left).transpose();
    const Eigen::Vector2d c_right = diagram.vertices.row(right).transpose();
    diagram.signed_dual_ratio(e) = signed_dual_ratio(p_i, p_j, c_left, c_right);
    // Cell of i is swept counter-clockwise from c_right to c_left, cell of j the other way.
    diagram.cell_areas(i) += 0.5 * cross2(c_right - p_i, c_left - p_i);
    diagram.cell_areas(j) += 0.5 * cross2(c_left - p_j, c_right - p_j);
  }
  // Vertices in no triangle (hidden) have no cell.
  std::vector<bool> in_triangle(static_cast<size_t>(V.rows()), false);
  for (Eigen::Index f = 0; f < num_triangles; ++f)
    for (int c = 0; c < 3; ++c) in_triangle[static_cast<size_t>(F(f, c))] = true;
  for (Eigen::Index v = 0; v < V.rows(); ++v)
    if (!diagram.closed[static_cast<size_t>(v)] || !in_triangle[static_cast<size_t>(v)]) {
      diagram.closed[static_cast<size_t>(v)] = false;
      diagram.cell_areas(v) = 0;
    }
  return diagram;
}

std::vector<std::vector<int>> power_cell_polygons(const PowerDiagram& diagram, const TriangleEdgeTopology& topology,
                                                  int num_vertices) {
  // For each vertex: its dual edges as directed (start -> end) counter-clockwise around the cell.
  std::vector<std::vector<std::pair<int, int>>> pieces(static_cast<size_t>(num_vertices));
  for (Eigen::Index e = 0; e < topology.edges.rows(); ++e) {
    const int right = diagram.edges(e, 0), left = diagram.edges(e, 1);
    if (right < 0) continue;
    pieces[static_cast<size_t>(topology.edges(e, 0))].emplace_back(right, left);
    pieces[static_cast<size_t>(topology.edges(e, 1))].emplace_back(left, right);
  }
  std::vector<std::vector<int>> polygons(static_cast<size_t>(num_vertices));
  for (int v = 0; v < num_vertices; ++v) {
    if (!diagram.closed[static_cast<size_t>(v)]) continue;
    const auto& cell = pieces[static_cast<size_t>(v)];
    std::unordered_map<int, int> next;
    for (const auto& [start, end] : cell) next[start] = end;
    std::vector<int>& polygon = polygons[static_cast<size_t>(v)];
    int current = cell.front().first;
    for (size_t step = 0; step < cell.size(); ++step) {
      polygon.push_back(current);
      const auto it = next.find(current);
      if (it == next.end()) break;
      current = it->second;
    }
  }
  return polygons;
}

double polygon_area(const Eigen::MatrixX2d& points, const std::vector<int>& polygon) {
  double area = 0;
  for (size_t k = 0; k < polygon.size(); ++k)
    area += 0.5 * cross2(points.row(polygon[k]).transpose(), points.row(polygon[(k + 1) % polygon.size()]).transpose());
  return area;
}

double polygons_area(const Eigen::MatrixX2d& points, const std::vector<std::vector<int>>& polygons) {
  double area = 0;
  for (const std::vector<int>& polygon : polygons) area += polygon_area(points, polygon);
  return area;
}

}  // namespace voussoir
