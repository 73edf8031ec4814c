// Anderson acceleration (core/processing/anderson_acceleration.h) on affine
// fixed-point maps, where its answers are exact: type-II Anderson with a memory
// of at least the dimension is GMRES on (I - A) x = b (Walker & Ni 2011, Sec. 2).
#include "core/processing/anderson_acceleration.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

namespace voussoir {
namespace {

// g(x) = A x + b with a contraction A (spectral radius 0.9) that plain iteration is slow on.
struct AffineMap {
  Eigen::MatrixXd A;
  Eigen::VectorXd b;
  Eigen::VectorXd step(const Eigen::VectorXd& x) const { return A * x + b - x; }
  Eigen::VectorXd fixed_point() const {
    return (Eigen::MatrixXd::Identity(A.rows(), A.cols()) - A).partialPivLu().solve(b);
  }
};

AffineMap affine_map(int size) {
  Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(size, size);
  for (int i = 0; i < size; ++i)
    for (int j = 0; j < size; ++j) Q(i, j) = std::sin(1.0 + 3 * i + 7 * j);
  const Eigen::MatrixXd orthogonal = Q.householderQr().householderQ();
  Eigen::VectorXd eigenvalues(size);
  for (int i = 0; i < size; ++i) eigenvalues(i) = -0.9 + 1.8 * i / (size - 1);
  AffineMap map;
  map.A = orthogonal * eigenvalues.asDiagonal() * orthogonal.transpose();
  map.b = Eigen::VectorXd::LinSpaced(size, 1, 2);
  return map;
}

TEST(AndersonAcceleration, NoExtrapolationBeforeTwoStepsNorAfterRestart) {
  const AffineMap map = affine_map(4);
  AndersonAcceleration anderson(4, 3);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(4), next = Eigen::VectorXd::Constant(4, 7);
  EXPECT_FALSE(anderson.extrapolate(x, map.step(x), next));
  EXPECT_EQ(next, Eigen::VectorXd::Constant(4, 7));  // untouched
  x += map.step(x);
  EXPECT_TRUE(anderson.extrapolate(x, map.step(x), next));
  anderson.restart();
  EXPECT_FALSE(anderson.extrapolate(next, map.step(next), x));
  AndersonAcceleration plain(4, 0);
  EXPECT_FALSE(plain.extrapolate(x, map.step(x), next));
  EXPECT_FALSE(plain.extrapolate(next, map.step(next), x));
}

// With memory >= n the extrapolation of an affine map in R^n reaches its fixed point
// after n + 1 steps (GMRES terminates), where plain iteration still is at 0.9^(n+1).
TEST(AndersonAcceleration, ReachesTheFixedPointOfAnAffineMapInDimensionPlusOneSteps) {
  const int n = 5;
  const AffineMap map = affine_map(n);
  const Eigen::VectorXd solution = map.fixed_point();
  AndersonAcceleration anderson(n, n);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n), next;
  for (int k = 0; k <= n; ++k) {
    const Eigen::VectorXd f = map.step(x);
    x = anderson.extrapolate(x, f, next) ? next : Eigen::VectorXd(x + f);
  }
  EXPECT_LT((x - solution).norm(), 1e-8 * solution.norm());
  Eigen::VectorXd plain = Eigen::VectorXd::Zero(n);
  for (int k = 0; k <= n; ++k) plain += map.step(plain);
  EXPECT_GT((plain - solution).norm(), 0.1 * solution.norm());
}

// A memory of one is the secant method on the step: exact at once on a scalar affine map.
TEST(AndersonAcceleration, MemoryOneIsTheSecantStepInOneDimension) {
  const double a = 0.95, b = 1.0;  // g(x) = a x + b, fixed point b / (1 - a) = 20
  AndersonAcceleration anderson(1, 1);
  Eigen::VectorXd x(1), next;
  x << 0.0;
  for (int k = 0; k < 2; ++k) {
    Eigen::VectorXd f(1);
    f << a * x(0) + b - x(0);
    x = anderson.extrapolate(x, f, next) ? next : Eigen::VectorXd(x + f);
  }
  EXPECT_NEAR(x(0), 20.0, 1e-9);
}

}  // namespace
}  // namespace voussoir
