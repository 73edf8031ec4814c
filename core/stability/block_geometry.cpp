#include "core/stability/block_geometry.h"

#include <limits>

namespace voussoir {

void polyhedron_volume_centroid(const Eigen::MatrixX3d& points, const std::vector<std::vector<int>>& faces,
                                double& volume, Eigen::Vector3d& centroid) {
  // Each fan triangle with the origin spans a signed tetrahedron.
  volume = 0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (const auto& face : faces) {
    const Eigen::Vector3d p0 = points.row(face[0]).transpose();
    for (size_t k = 1; k + 1 < face.size(); ++k) {
      const Eigen::Vector3d p1 = points.row(face[k]).transpose(), p2 = points.row(face[k + 1]).transpose();
      const double v = p0.dot(p1.cross(p2)) / 6.0;
      volume += v;
      moment += v * (p0 + p1 + p2) / 4.0;
    }
  }
  centroid = volume != 0 ? Eigen::Vector3d(moment / volume) : Eigen::Vector3d::Zero();
}

Eigen::Vector3d polygon_area_vector(const Eigen::MatrixX3d& points, const std::vector<int>& polygon) {
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  for (size_t k = 0; k < polygon.size(); ++k) {
    const Eigen::Vector3d p = points.row(polygon[k]).transpose();
    const Eigen::Vector3d q = points.row(polygon[(k + 1) % polygon.size()]).transpose();
    n += p.cross(q);
  }
  return n;
}

Eigen::Matrix<double, 3, 2> block_bounds(const BlockAssembly& assembly, int block) {
  Eigen::Matrix<double, 3, 2> box;
  box.col(0).setConstant(std::numeric_limits<double>::infinity());
  box.col(1).setConstant(-std::numeric_limits<double>::infinity());
  for (const auto& face : assembly.blocks[block].faces)
    for (int p : face) {
      box.col(0) = box.col(0).cwiseMin(assembly.points.row(p).transpose());
      box.col(1) = box.col(1).cwiseMax(assembly.points.row(p).transpose());
    }
  return box;
}

}  // namespace voussoir
