#include "core/processing/face_stress_tensor.h"

#include <algorithm>
#include <cmath>

#include "core/edge_rows.h"

namespace voussoir {

std::vector<Eigen::Matrix2d> face_stress_tensors(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F,
                                                 const Eigen::MatrixX2i& edges, const Eigen::VectorXd& force_densities) {
  Eigen::MatrixX2i sides(F.rows() * 3, 2);  // side c of face f: F(f, c) -> F(f, c + 1)
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int c = 0; c < 3; ++c) sides.row(3 * f + c) << F(f, c), F(f, (c + 1) % 3);
  const std::vector<int> side_edge = edge_rows_in(sides, edges, static_cast<int>(V.rows()));
  std::vector<int> faces_at_edge(static_cast<size_t>(edges.rows()), 0);
  Eigen::MatrixX3i face_edges(F.rows(), 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int c = 0; c < 3; ++c) {
      face_edges(f, c) = side_edge[static_cast<size_t>(3 * f + c)];
      if (face_edges(f, c) >= 0) ++faces_at_edge[static_cast<size_t>(face_edges(f, c))];
    }
  std::vector<Eigen::Matrix2d> stress(static_cast<size_t>(F.rows()), Eigen::Matrix2d::Zero());
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Vector2d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    const Eigen::Vector2d u = b - a, v = c - a;
    const double area = 0.5 * std::abs(u.x() * v.y() - u.y() * v.x());
    Eigen::Matrix2d sum = Eigen::Matrix2d::Zero();
    for (int k = 0; k < 3; ++k) {
      const int e = face_edges(f, k);
      if (e < 0) continue;
      const Eigen::Vector2d edge = V.row(F(f, (k + 1) % 3)) - V.row(F(f, k));
      // r_e |e|^2 t t^T = r_e edge edge^T.
      sum += force_densities(e) / faces_at_edge[static_cast<size_t>(e)] * edge * edge.transpose();
    }
    stress[static_cast<size_t>(f)] = sum / area;
  }
  return stress;
}

Eigen::Matrix2d airy_stress_from_hessian(const Eigen::Matrix2d& hessian) {
  Eigen::Matrix2d cofactor;
  cofactor << hessian(1, 1), -hessian(0, 1), -hessian(1, 0), hessian(0, 0);
  return cofactor;
}

StressDeviation face_stress_deviation(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F,
                                      const std::vector<Eigen::Matrix2d>& face_stress,
                                      const Eigen::Matrix2d& analytic_stress) {
  StressDeviation deviation;
  double total_area = 0;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Vector2d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    const Eigen::Vector2d u = b - a, v = c - a;
    const double area = 0.5 * std::abs(u.x() * v.y() - u.y() * v.x());
    const double error = (face_stress[static_cast<size_t>(f)] - analytic_stress).norm();
    deviation.maximum = std::max(deviation.maximum, error);
    deviation.area_weighted_mean += area * error;
    total_area += area;
  }
  if (total_area > 0) deviation.area_weighted_mean /= total_area;
  return deviation;
}

}  // namespace voussoir
