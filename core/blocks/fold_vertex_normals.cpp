#include "core/blocks/fold_vertex_normals.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/blocks/polygon_triangulation.h"

namespace voussoir {
namespace {

double smallest_dot(const std::vector<Eigen::Vector3d>& directions, const Eigen::Vector3d& axis) {
  double worst = 1;
  for (const Eigen::Vector3d& d : directions) worst = std::min(worst, d.dot(axis));
  return worst;
}

}  // namespace

Eigen::Vector3d smallest_cone_axis(const std::vector<Eigen::Vector3d>& directions, const Eigen::Vector3d& start,
                                   double& worst_dot) {
  Eigen::Vector3d best = start;
  worst_dot = smallest_dot(directions, start);
  auto consider = [&](const Eigen::Vector3d& candidate) {
    const double length = candidate.norm();
    if (!(length > 1e-12)) return;
    const Eigen::Vector3d axis = candidate / length;
    const double worst = smallest_dot(directions, axis);
    if (worst > worst_dot) worst_dot = worst, best = axis;
  };
  const size_t n = directions.size();
  for (size_t i = 0; i < n; ++i) {
    consider(directions[i]);
    for (size_t j = i + 1; j < n; ++j) {
      consider(directions[i] + directions[j]);
      for (size_t k = j + 1; k < n; ++k) {
        // Equally far from all three: on both planes bisecting them.
        const Eigen::Vector3d axis = (directions[j] - directions[i]).cross(directions[k] - directions[i]);
        consider(axis);
        consider(-axis);
      }
    }
  }
  return best;
}

Eigen::MatrixX3d fold_vertex_normals(const Eigen::MatrixX3d& points, const std::vector<std::vector<int>>& faces,
                                     const Eigen::MatrixX3d& normals, double fold_degrees) {
  std::vector<std::vector<Eigen::Vector3d>> around(static_cast<size_t>(points.rows()));
  for (const auto& face : faces)
    for (const auto& t : triangulate_polygon(points, face)) {
      const Eigen::Vector3d a = points.row(t[0]).transpose();
      const Eigen::Vector3d normal = (points.row(t[1]).transpose() - a).cross(points.row(t[2]).transpose() - a);
      if (!(normal.norm() > 0)) continue;
      for (int v : t) around[v].push_back(normal.normalized());
    }
  const double fold_cos = std::cos(fold_degrees * M_PI / 180);
  Eigen::MatrixX3d out = normals;
  for (Eigen::Index v = 0; v < points.rows(); ++v) {
    const Eigen::Vector3d n = normals.row(v).transpose();
    if (around[v].empty() || smallest_dot(around[v], n) >= fold_cos) continue;
    double worst = 0;
    out.row(v) = smallest_cone_axis(around[v], n, worst).transpose();
  }
  return out;
}

}  // namespace voussoir
