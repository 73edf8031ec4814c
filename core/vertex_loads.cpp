#include "core/vertex_loads.h"

#include <Eigen/Geometry>

namespace voussoir {

Eigen::VectorXd vertex_dual_areas(const Eigen::MatrixX3d& vertices, const std::vector<std::vector<int>>& faces,
                                  DualArea kind, AreaMeasure measure) {
  Eigen::VectorXd areas = Eigen::VectorXd::Zero(vertices.rows());
  auto position = [&](int v) -> Eigen::Vector3d {
    Eigen::Vector3d p = vertices.row(v).transpose();
    if (measure == AreaMeasure::Plan) p.z() = 0;
    return p;
  };
  for (const auto& face : faces) {
    for (size_t k = 1; k + 1 < face.size(); ++k) {
      const int corner[3] = {face[0], face[k], face[k + 1]};
      const Eigen::Vector3d p[3] = {position(corner[0]), position(corner[1]), position(corner[2])};
      const double area = 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).norm();
      if (area == 0) continue;
      if (kind == DualArea::Barycentric) {
        for (int c = 0; c < 3; ++c) areas(corner[c]) += area / 3;
        continue;
      }
      // Mixed Voronoi: the edge vector opposite corner c is p[c+2] - p[c+1].
      double cotangent[3];
      int obtuse = -1;
      for (int c = 0; c < 3; ++c) {
        const Eigen::Vector3d u = p[(c + 1) % 3] - p[c], w = p[(c + 2) % 3] - p[c];
        cotangent[c] = u.dot(w) / u.cross(w).norm();
        if (u.dot(w) < 0) obtuse = c;
      }
      for (int c = 0; c < 3; ++c) {
        if (obtuse >= 0) {
          areas(corner[c]) += c == obtuse ? area / 2 : area / 4;
          continue;
        }
        const int next = (c + 1) % 3, previous = (c + 2) % 3;
        const double to_next = (p[next] - p[c]).squaredNorm(), to_previous = (p[previous] - p[c]).squaredNorm();
        areas(corner[c]) += (to_next * cotangent[previous] + to_previous * cotangent[next]) / 8;
      }
    }
  }
  return areas;
}

Eigen::VectorXd area_loads(const Eigen::MatrixX3d& vertices, const std::vector<std::vector<int>>& faces,
                           double density, DualArea kind, AreaMeasure measure) {
  return density * vertex_dual_areas(vertices, faces, kind, measure);
}

void add_point_loads(Eigen::VectorXd& loads, const std::vector<std::pair<int, double>>& point_loads) {
  for (const auto& [vertex, load] : point_loads) loads(vertex) += load;
}

}  // namespace voussoir
