#include "app/viewer/power_geometry.h"

#include <cmath>
#include <limits>
#include <algorithm>
#include <vector>

#include "core/power/hodge_star.h"

namespace voussoir::viewer {

Eigen::MatrixX2i edge_adjacent_faces(const std::vector<std::vector<int>>& faces, const Eigen::MatrixX2i& edges) {
  // Edges listed under their smaller vertex (compressed rows): a lookup scans
  // a handful of entries, with no hashing (this runs on every live edit).
  int num_vertices = 0;
  for (int e = 0; e < edges.rows(); ++e) num_vertices = std::max({num_vertices, edges(e, 0) + 1, edges(e, 1) + 1});
  for (const auto& face : faces)
    for (int v : face) num_vertices = std::max(num_vertices, v + 1);
  std::vector<int> offsets(static_cast<size_t>(num_vertices) + 1, 0);
  for (int e = 0; e < edges.rows(); ++e)
    if (edges(e, 0) >= 0 && edges(e, 1) >= 0) ++offsets[std::min(edges(e, 0), edges(e, 1)) + 1];
  for (int v = 0; v < num_vertices; ++v) offsets[v + 1] += offsets[v];
  std::vector<int> fill(offsets.begin(), offsets.end() - 1), listed(static_cast<size_t>(offsets.back()));
  for (int e = 0; e < edges.rows(); ++e)
    if (edges(e, 0) >= 0 && edges(e, 1) >= 0) listed[fill[std::min(edges(e, 0), edges(e, 1))]++] = e;
  auto find_edge = [&](int a, int b) {
    const int low = std::min(a, b), high = std::max(a, b);
    if (low < 0) return -1;
    for (int k = offsets[low]; k < offsets[low + 1]; ++k)
      if (std::max(edges(listed[k], 0), edges(listed[k], 1)) == high) return listed[k];
    return -1;
  };
  Eigen::MatrixX2i adjacent = Eigen::MatrixX2i::Constant(edges.rows(), 2, -1);
  for (int f = 0; f < static_cast<int>(faces.size()); ++f) {
    const auto& face = faces[f];
    for (size_t k = 0; k < face.size(); ++k) {
      const int a = face[k], b = face[(k + 1) % face.size()];
      const int e = find_edge(a, b);
      if (e < 0) continue;
      adjacent(e, edges(e, 0) == a ? 0 : 1) = f;
    }
  }
  return adjacent;
}

Eigen::VectorXd hodge_stars(const Eigen::MatrixX2d& plan, const Eigen::MatrixX2i& edges,
                            const Eigen::MatrixX2i& edge_faces, const Eigen::MatrixX2d& circumcenters) {
  Eigen::VectorXd stars(edges.rows());
  for (int e = 0; e < edges.rows(); ++e) {
    const int left = edge_faces(e, 0), right = edge_faces(e, 1);
    if (left < 0 || right < 0) {
      stars[e] = std::numeric_limits<double>::quiet_NaN();
      continue;
    }
    stars[e] = signed_dual_ratio(plan.row(edges(e, 0)).transpose(), plan.row(edges(e, 1)).transpose(),
                                 circumcenters.row(left).transpose(), circumcenters.row(right).transpose());
  }
  return stars;
}

Eigen::MatrixX2d rotate_plus_90(const Eigen::MatrixX2d& points) {
  Eigen::MatrixX2d rotated(points.rows(), 2);
  rotated.col(0) = -points.col(1);
  rotated.col(1) = points.col(0);
  return rotated;
}

}  // namespace voussoir::viewer
