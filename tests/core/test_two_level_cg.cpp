#include "core/two_level_cg.h"

#include <gtest/gtest.h>

#include <Eigen/SparseCholesky>
#include <random>
#include <vector>

namespace voussoir {
namespace {

// A shifted graph Laplacian of a k by k grid with random positive edge
// weights (lower triangle) and the grid points.
struct GridSystem {
  Eigen::SparseMatrix<double> lower;
  Eigen::MatrixX2d points;
};

GridSystem grid_system(int k, double shift) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> weight(0.5, 2.0);
  const int n = k * k;
  std::vector<Eigen::Triplet<double>> entries;
  auto edge = [&](int a, int b) {
    const double w = weight(random);
    entries.emplace_back(a, a, w);
    entries.emplace_back(b, b, w);
    entries.emplace_back(std::max(a, b), std::min(a, b), -w);
  };
  GridSystem s;
  s.points.resize(n, 2);
  // Shuffled numbering: the solver must not rely on the caller's order.
  std::vector<int> id(n);
  for (int i = 0; i < n; ++i) id[i] = i;
  std::shuffle(id.begin(), id.end(), random);
  for (int y = 0; y < k; ++y)
    for (int x = 0; x < k; ++x) {
      s.points.row(id[y * k + x]) << x, y;
      if (x + 1 < k) edge(id[y * k + x], id[y * k + x + 1]);
      if (y + 1 < k) edge(id[y * k + x], id[(y + 1) * k + x]);
    }
  for (int i = 0; i < n; ++i) entries.emplace_back(i, i, shift);
  s.lower.resize(n, n);
  s.lower.setFromTriplets(entries.begin(), entries.end());
  return s;
}

// Points on a line (an arch drawn in x-z) or nearly so: the aggregates are
// cells along the long side, about n / size of them, and the solve matches.
TEST(TwoLevelCg, PointsOnALineGiveFewAggregates) {
  for (const double spread : {0.0, 1e-12, 1e-6}) {
    GridSystem s = grid_system(60, 1e-3);
    s.points.col(1) *= spread;
    TwoLevelCg cg;
    ASSERT_TRUE(cg.compute(s.lower, s.points)) << spread;
    EXPECT_GE(cg.coarse_size(), 1) << spread;
    EXPECT_LE(cg.coarse_size(), 2 * 3600 / 32) << spread;  // about n / aggregate_size
    Eigen::VectorXd b = Eigen::VectorXd::Ones(s.lower.rows()), x;
    const TwoLevelCgSolve solved = cg.solve(b, x);
    ASSERT_TRUE(solved.converged) << spread;
    const Eigen::SparseMatrix<double> full = s.lower.selfadjointView<Eigen::Lower>();
    EXPECT_LE((full * x - b).norm() / b.norm(), 1e-9) << spread;
  }
}

TEST(TwoLevelCg, MatchesTheCholeskySolveToTheTolerance) {
  const GridSystem s = grid_system(120, 1e-4);
  TwoLevelCg cg;
  ASSERT_TRUE(cg.compute(s.lower, s.points));
  EXPECT_GT(cg.coarse_size(), 14400 / 64);
  EXPECT_LT(cg.coarse_size(), 14400 / 16);
  std::mt19937 random(3);
  std::normal_distribution<double> normal;
  Eigen::VectorXd b(s.lower.rows());
  for (Eigen::Index i = 0; i < b.size(); ++i) b[i] = normal(random);
  Eigen::VectorXd x;
  const TwoLevelCgSolve solved = cg.solve(b, x);
  ASSERT_TRUE(solved.converged);
  EXPECT_GT(solved.iterations, 0);
  EXPECT_LE(solved.relative_residual, 1e-10);
  const Eigen::SparseMatrix<double> full = s.lower.selfadjointView<Eigen::Lower>();
  EXPECT_LE((b - full * x).norm(), 1e-10 * b.norm());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower> direct(s.lower);
  const Eigen::VectorXd exact = direct.solve(b);
  EXPECT_LE((x - exact).norm(), 1e-5 * exact.norm());

  // Warm-started at the solution: no iteration.
  Eigen::VectorXd again = x;
  EXPECT_EQ(cg.solve(b, again).iterations, 0);
  EXPECT_EQ(again, x);
}

TEST(TwoLevelCg, ZeroRightHandSideGivesZero) {
  const GridSystem s = grid_system(20, 1.0);
  TwoLevelCg cg;
  ASSERT_TRUE(cg.compute(s.lower, s.points));
  Eigen::VectorXd x = Eigen::VectorXd::Ones(400);
  const TwoLevelCgSolve solved = cg.solve(Eigen::VectorXd::Zero(400), x);
  EXPECT_TRUE(solved.converged);
  EXPECT_EQ(x.cwiseAbs().maxCoeff(), 0);
}

TEST(TwoLevelCg, ReportsWhereItStopped) {
  const GridSystem s = grid_system(60, 1e-6);
  TwoLevelCg cg;
  TwoLevelCgOptions options;
  options.max_iterations = 2;
  ASSERT_TRUE(cg.compute(s.lower, s.points, options));
  Eigen::VectorXd x;
  const TwoLevelCgSolve solved = cg.solve(Eigen::VectorXd::Ones(3600), x);
  EXPECT_FALSE(solved.converged);
  EXPECT_EQ(solved.iterations, 2);
  EXPECT_GT(solved.relative_residual, 1e-10);
  EXPECT_TRUE(x.allFinite());
}

// A looser tolerance for one solve (an iterative refinement's correction):
// it stops there, sooner than at the options' tolerance.
TEST(TwoLevelCg, ASolveTakesItsOwnTolerance) {
  const GridSystem s = grid_system(60, 1e-4);
  TwoLevelCg cg;
  ASSERT_TRUE(cg.compute(s.lower, s.points));
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(3600);
  Eigen::VectorXd loose, tight;
  const TwoLevelCgSolve coarse = cg.solve(b, loose, 1e-4), fine = cg.solve(b, tight);
  ASSERT_TRUE(coarse.converged && fine.converged);
  EXPECT_LE(coarse.relative_residual, 1e-4);
  EXPECT_GT(coarse.relative_residual, 1e-10);
  EXPECT_LT(coarse.iterations, fine.iterations);
  const Eigen::SparseMatrix<double> full = s.lower.selfadjointView<Eigen::Lower>();
  EXPECT_LE((b - full * loose).norm(), 1e-4 * b.norm() * (1 + 1e-9));
}

// Half the points in a cluster a thousandth of the plan's side across: its
// cell is split until no aggregate holds more than twice the size, so the
// coarse system has at least n / (2 size) unknowns, and CG converges.
TEST(TwoLevelCg, ADenseClusterIsSplitIntoAggregates) {
  const GridSystem s = grid_system(60, 1e-4);
  Eigen::MatrixX2d points = s.points;
  for (Eigen::Index i = 0; i < points.rows(); i += 2) points.row(i) = 1e-3 * points.row(i) + Eigen::RowVector2d(30, 30);
  TwoLevelCgOptions options;
  options.aggregate_size = 8;
  TwoLevelCg cg;
  ASSERT_TRUE(cg.compute(s.lower, points, options));
  // The 1,800 spread points alone fill about 22 x 22 cells (cell side sqrt(59^2 8 / 3600)); the
  // cluster's 1,800 must add at least 1800 / 16 more: unsplit, it would add one.
  EXPECT_GE(cg.coarse_size(), 484 + 1800 / 16 - 50);  // 50: slack on the cell estimate
  Eigen::VectorXd x;
  const TwoLevelCgSolve solved = cg.solve(Eigen::VectorXd::Ones(3600), x);
  EXPECT_TRUE(solved.converged);
  const Eigen::SparseMatrix<double> full = s.lower.selfadjointView<Eigen::Lower>();
  EXPECT_LE((Eigen::VectorXd::Ones(3600) - full * x).norm(), 1e-10 * 60);
}

}  // namespace
}  // namespace voussoir
