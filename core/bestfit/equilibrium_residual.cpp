#include "core/bestfit/equilibrium_residual.h"

#include <algorithm>

namespace voussoir {

double max_relative_equilibrium_residual(const Eigen::MatrixX3d& vertices, const Eigen::MatrixX2i& edges,
                                         const Eigen::VectorXd& force_densities, const Eigen::VectorXd& loads,
                                         const Eigen::VectorXd& areas, double density,
                                         const std::vector<bool>& supported) {
  Eigen::MatrixX3d residuals = Eigen::MatrixX3d::Zero(vertices.rows(), 3);
  residuals.col(2) = loads;  // - p_i = (0, 0, F_i)
  for (Eigen::Index e = 0; e < edges.rows(); ++e) {
    const Eigen::RowVector3d force = force_densities(e) * (vertices.row(edges(e, 1)) - vertices.row(edges(e, 0)));
    residuals.row(edges(e, 0)) += force;
    residuals.row(edges(e, 1)) -= force;
  }
  const double largest_area = areas.size() ? areas.maxCoeff() : 1.0;
  double worst = 0;
  for (Eigen::Index v = 0; v < vertices.rows(); ++v)
    if (!supported[static_cast<size_t>(v)])
      worst = std::max(worst, residuals.row(v).norm() / (density * std::max(areas(v), 1e-12 * largest_area)));
  return worst;
}

}  // namespace voussoir
