#include "core/power/hodge_star.h"

#include <cmath>
#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/cross2.h"

namespace voussoir {
namespace {

// Cotangent of the angle at corner `at` between the rays to `a` and `b`.
double cotangent_at(const Eigen::Vector2d& at, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d u = a - at, v = b - at;
  return u.dot(v) / std::abs(cross2(u, v));
}

// One triangle's contribution to the star of edge (i, j) with apex k, Liu Eq. 5:
// (cot a_k + [(w_i - w_k) cot a_j + (w_j - w_k) cot a_i] / |e|^2) / 2.
double half_star(const Eigen::Vector2d& p_i, const Eigen::Vector2d& p_j, const Eigen::Vector2d& p_k, double w_i,
                 double w_j, double w_k) {
  const double length_squared = (p_j - p_i).squaredNorm();
  const double cot_k = cotangent_at(p_k, p_i, p_j);
  const double cot_i = cotangent_at(p_i, p_j, p_k);
  const double cot_j = cotangent_at(p_j, p_k, p_i);
  return 0.5 * (cot_k + ((w_i - w_k) * cot_j + (w_j - w_k) * cot_i) / length_squared);
}

}  // namespace

Eigen::Vector2d weighted_circumcenter(const Eigen::Vector2d& p_a, const Eigen::Vector2d& p_b,
                                      const Eigen::Vector2d& p_c, double w_a, double w_b, double w_c) {
  // Relative to p_a for conditioning: 2 (p_b - p_a) . u = |p_b - p_a|^2 + w_a - w_b, same for c.
  const Eigen::Vector2d b = p_b - p_a, c = p_c - p_a;
  const double rhs_b = 0.5 * (b.squaredNorm() + w_a - w_b), rhs_c = 0.5 * (c.squaredNorm() + w_a - w_c);
  const double determinant = cross2(b, c);
  const Eigen::Vector2d u((rhs_b * c.y() - rhs_c * b.y()) / determinant, (b.x() * rhs_c - c.x() * rhs_b) / determinant);
  return p_a + u;
}

double signed_dual_ratio(const Eigen::Vector2d& p_i, const Eigen::Vector2d& p_j, const Eigen::Vector2d& c_left,
                         const Eigen::Vector2d& c_right) {
  const Eigen::Vector2d edge = p_j - p_i, dual = c_left - c_right;
  const Eigen::Vector2d perpendicular(-edge.y(), edge.x());
  const double sign = dual.dot(perpendicular) >= 0 ? 1.0 : -1.0;
  return sign * dual.norm() / edge.norm();
}

Eigen::MatrixX2d weighted_circumcenters(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F,
                                        const Eigen::VectorXd& w) {
  Eigen::MatrixX2d centers(F.rows(), 2);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    centers.row(f) = weighted_circumcenter(V.row(F(f, 0)).transpose(), V.row(F(f, 1)).transpose(),
                                           V.row(F(f, 2)).transpose(), w(F(f, 0)), w(F(f, 1)), w(F(f, 2)))
                         .transpose();
  return centers;
}

Eigen::MatrixX2d weighted_circumcenters(const Eigen::MatrixX2d& V, const std::vector<std::vector<int>>& faces,
                                        const Eigen::VectorXd& w) {
  Eigen::MatrixX2d centers(static_cast<Eigen::Index>(faces.size()), 2);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (size_t f = 0; f < faces.size(); ++f) {
    if (faces[f].size() < 3) {
      centers.row(f) << nan, nan;
      continue;
    }
    const int i = faces[f][0], j = faces[f][1], k = faces[f][2];
    const Eigen::Vector2d p_i = V.row(i), p_j = V.row(j), p_k = V.row(k);
    const Eigen::Vector2d b = p_j - p_i, c = p_k - p_i;
    if (!(std::abs(cross2(b, c)) > 1e-7 * b.norm() * c.norm())) {
      centers.row(f) << nan, nan;  // no power-diagram vertex
      continue;
    }
    centers.row(f) = weighted_circumcenter(p_i, p_j, p_k, w[i], w[j], w[k]).transpose();
  }
  return centers;
}

Eigen::VectorXd hodge_star_cotan(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& /*F*/, const Eigen::VectorXd& w,
                                 const TriangleEdgeTopology& topology) {
  Eigen::VectorXd star = Eigen::VectorXd::Zero(topology.edges.rows());
  for (Eigen::Index e = 0; e < topology.edges.rows(); ++e) {
    const int i = topology.edges(e, 0), j = topology.edges(e, 1);
    for (int side = 0; side < 2; ++side) {
      const int k = topology.edge_opposite(e, side);
      if (k < 0) continue;
      star(e) += half_star(V.row(i).transpose(), V.row(j).transpose(), V.row(k).transpose(), w(i), w(j), w(k));
    }
  }
  return star;
}

Eigen::VectorXd hodge_star_geometric(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F, const Eigen::VectorXd& w,
                                     const TriangleEdgeTopology& topology) {
  const Eigen::MatrixX2d centers = weighted_circumcenters(V, F, w);
  Eigen::VectorXd star(topology.edges.rows());
  for (Eigen::Index e = 0; e < topology.edges.rows(); ++e) {
    const int i = topology.edges(e, 0), j = topology.edges(e, 1);
    const Eigen::Vector2d p_i = V.row(i).transpose(), p_j = V.row(j).transpose();
    const Eigen::Vector2d edge = p_j - p_i;
    const double length = edge.norm();
    // The power bisector's foot on the edge stands in for a missing triangle.
    const Eigen::Vector2d foot = p_i + edge * ((length * length + w(i) - w(j)) / (2 * length * length));
    const int left = topology.edge_triangles(e, 0), right = topology.edge_triangles(e, 1);
    const Eigen::Vector2d c_left = left >= 0 ? Eigen::Vector2d(centers.row(left).transpose()) : foot;
    const Eigen::Vector2d c_right = right >= 0 ? Eigen::Vector2d(centers.row(right).transpose()) : foot;
    star(e) = signed_dual_ratio(p_i, p_j, c_left, c_right);
  }
  return star;
}

Eigen::SparseMatrix<double> hodge_star_weight_jacobian(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& /*F*/,
                                                       const TriangleEdgeTopology& topology) {
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<size_t>(topology.edges.rows()) * 6);
  for (Eigen::Index e = 0; e < topology.edges.rows(); ++e) {
    const int i = topology.edges(e, 0), j = topology.edges(e, 1);
    const Eigen::Vector2d p_i = V.row(i).transpose(), p_j = V.row(j).transpose();
    const double length_squared = (p_j - p_i).squaredNorm();
    for (int side = 0; side < 2; ++side) {
      const int k = topology.edge_opposite(e, side);
      if (k < 0) continue;
      const Eigen::Vector2d p_k = V.row(k).transpose();
      const double cot_i = cotangent_at(p_i, p_j, p_k), cot_j = cotangent_at(p_j, p_k, p_i);
      // d/dw of ((w_i - w_k) cot_j + (w_j - w_k) cot_i) / (2 |e|^2)
      entries.emplace_back(e, i, 0.5 * cot_j / length_squared);
      entries.emplace_back(e, j, 0.5 * cot_i / length_squared);
      entries.emplace_back(e, k, -0.5 * (cot_i + cot_j) / length_squared);
    }
  }
  Eigen::SparseMatrix<double> jacobian(topology.edges.rows(), V.rows());
  jacobian.setFromTriplets(entries.begin(), entries.end());
  return jacobian;
}

Eigen::VectorXd power_cell_areas_from_hodge_star(const Eigen::MatrixX2d& V, const Eigen::VectorXd& w,
                                                 const TriangleEdgeTopology& topology,
                                                 const Eigen::VectorXd& hodge_star) {
  Eigen::VectorXd areas = Eigen::VectorXd::Zero(V.rows());
  for (Eigen::Index e = 0; e < topology.edges.rows(); ++e) {
    const int i = topology.edges(e, 0), j = topology.edges(e, 1);
    const double length_squared = (V.row(j) - V.row(i)).squaredNorm();
    areas(i) += 0.25 * hodge_star(e) * (length_squared - w(j) + w(i));
    areas(j) += 0.25 * hodge_star(e) * (length_squared - w(i) + w(j));
  }
  return areas;
}

}  // namespace voussoir
