#include "core/stability/block_geometry.h"

#include <limits>

namespace voussoir {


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
