#include "core/vertex_loads.h"

#include <Eigen/Geometry>

namespace voussoir {
namespace {

// A polygon's share for each corner: the cell corner, midpoints of its two
// edges and the corners' mean (two triangles), so the shares vary smoothly
// with the corners and add up to the fan from the mean. The mixed Voronoi
// cells of a fan switch formula at right angles, which is where the fan
// triangles of a near-rectangular quad sit: the loads of quad diagrams jumped.
template <typename Position>
void add_polygon_cells(const std::vector<int>& face, const Position& position, Eigen::VectorXd& areas) {
  const size_t n = face.size();
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (int v : face) centre += position(v);
  centre /= static_cast<double>(n);
  for (size_t k = 0; k < n; ++k) {
    const Eigen::Vector3d p = position(face[k]);
    const Eigen::Vector3d next = 0.5 * (p + position(face[(k + 1) % n]));
    const Eigen::Vector3d previous = 0.5 * (p + position(face[(k + n - 1) % n]));
    areas(face[k]) += 0.5 * ((next - p).cross(centre - p).norm() + (centre - p).cross(previous - p).norm());
  }
}

}  // namespace

Eigen::VectorXd vertex_dual_areas(const Eigen::MatrixX3d& vertices, const std::vector<std::vector<int>>& faces,
                                  DualArea kind, AreaMeasure measure) {
  Eigen::VectorXd areas = Eigen::VectorXd::Zero(vertices.rows());
  auto position = [&](int v) -> Eigen::Vector3d {
    Eigen::Vector3d p = vertices.row(v).transpose();
    if (measure == AreaMeasure::Plan) p.z() = 0;
    return p;
  };
  for (const auto& face : faces) {
    if (face.size() > 3) {
      add_polygon_cells(face, position, areas);
      continue;
    }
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
