// The L-BFGS two-loop recursion (core/bestfit/lbfgs_direction.h): with the
// pairs of n A-conjugate steps of a quadratic 1/2 x^T A x (y_k = A s_k) the
// inverse Hessian estimate is exact, so the direction is -A^-1 g, for vector
// and #D by 2 fields alike; without pairs it is -g.

#include "core/bestfit/lbfgs_direction.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

using namespace voussoir;

TEST(LbfgsDirection, ExactOnAQuadraticWithConjugatePairs) {
  const int n = 6;
  Eigen::MatrixXd a = Eigen::MatrixXd::Random(n, n);
  a = a * a.transpose() + n * Eigen::MatrixXd::Identity(n, n);
  // A-conjugate steps: the eigenvectors of A.
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(a);
  std::deque<Eigen::VectorXd> s, y;
  for (int k = 0; k < n; ++k) {
    s.push_back(eigen.eigenvectors().col(k) * (k + 1));
    y.push_back(a * s.back());
  }
  const Eigen::VectorXd g = Eigen::VectorXd::Random(n);
  const Eigen::VectorXd exact = -a.ldlt().solve(g);
  EXPECT_LT((lbfgs_direction(g, s, y) - exact).norm(), 1e-10 * exact.norm());
  EXPECT_EQ(lbfgs_direction(g, {}, {}), -g);
  // A pending step without its y is left out.
  std::deque<Eigen::VectorXd> pending = s;
  pending.push_back(Eigen::VectorXd::Ones(n));
  EXPECT_LT((lbfgs_direction(g, pending, y) - exact).norm(), 1e-10 * exact.norm());
}

TEST(LbfgsDirection, FieldsOfTwoColumnsActAsTheirStackedVector) {
  const int rows = 4;
  const Eigen::VectorXd diagonal = (Eigen::VectorXd(2 * rows) << 1, 2, 3, 4, 5, 6, 7, 8).finished();
  std::deque<Eigen::MatrixX2d> s, y;
  for (int k = 0; k < 2 * rows; ++k) {
    Eigen::VectorXd unit = Eigen::VectorXd::Unit(2 * rows, k);
    s.push_back(Eigen::Map<Eigen::MatrixX2d>(unit.data(), rows, 2));
    const Eigen::VectorXd ay = diagonal.cwiseProduct(unit);
    y.push_back(Eigen::Map<const Eigen::MatrixX2d>(ay.data(), rows, 2));
  }
  Eigen::MatrixX2d g(rows, 2);
  g << 1, -2, 3, 0.5, -1, 4, 2, 2;
  const Eigen::MatrixX2d direction = lbfgs_direction(g, s, y);
  const Eigen::Map<const Eigen::VectorXd> stacked(g.data(), 2 * rows);
  const Eigen::VectorXd exact = -stacked.cwiseQuotient(diagonal);
  EXPECT_LT((Eigen::Map<const Eigen::VectorXd>(direction.data(), 2 * rows) - exact).norm(), 1e-12);
}
