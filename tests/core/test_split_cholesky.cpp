// The two-thread factorisation (core/split_cholesky.h): the same solution as
// one factorisation on grids and random planar-like networks, the residual at
// round-off, and graphs it refuses to split (then the whole is factorised).

#include "core/split_cholesky.h"

#include <gtest/gtest.h>

#include <Eigen/SparseCholesky>
#include <cmath>
#include <random>
#include <thread>

#include "core/vertical_equilibrium.h"

namespace voussoir {
namespace {

using SparseMatrix = SplitCholesky::SparseMatrix;

// The lower triangle of a weighted graph Laplacian plus `shift` on the diagonal.
SparseMatrix laplacian(int n, const std::vector<std::pair<int, int>>& edges, const std::vector<double>& weights,
                       const Eigen::VectorXd& shift) {
  std::vector<Eigen::Triplet<double>> entries;
  for (int v = 0; v < n; ++v) entries.emplace_back(v, v, shift(v));
  for (size_t e = 0; e < edges.size(); ++e) {
    const auto [a, b] = edges[e];
    entries.emplace_back(a, a, weights[e]);
    entries.emplace_back(b, b, weights[e]);
    entries.emplace_back(std::max(a, b), std::min(a, b), -weights[e]);
  }
  SparseMatrix lower(n, n);
  lower.setFromTriplets(entries.begin(), entries.end());
  lower.makeCompressed();
  return lower;
}

// A k by k grid held on its boundary (the boundary's couplings in the shift),
// with weights over two decades, numbered in a shuffled order.
SparseMatrix grid(int k, std::mt19937& random) {
  std::vector<int> index(static_cast<size_t>(k * k));
  for (int v = 0; v < k * k; ++v) index[v] = v;
  std::shuffle(index.begin(), index.end(), random);
  std::uniform_real_distribution<double> exponent(-1, 1);
  std::vector<std::pair<int, int>> edges;
  std::vector<double> weights;
  Eigen::VectorXd shift = Eigen::VectorXd::Zero(k * k);
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j) {
      const int v = index[i * k + j];
      for (int neighbour = 0; neighbour < 4; ++neighbour) {
        const int di = neighbour == 0 ? 1 : neighbour == 1 ? -1 : 0, dj = neighbour == 2 ? 1 : neighbour == 3 ? -1 : 0;
        const int a = i + di, b = j + dj;
        const double w = std::pow(10.0, exponent(random));
        if (a < 0 || b < 0 || a >= k || b >= k) shift(v) += w;  // to a support
        else if (neighbour == 0 || neighbour == 2) {
          edges.emplace_back(v, index[a * k + b]);
          weights.push_back(w);
        }
      }
    }
  return laplacian(k * k, edges, weights, shift);
}

Eigen::VectorXd whole_solve(const SparseMatrix& lower, const Eigen::VectorXd& b) {
  Eigen::SimplicialLLT<SparseMatrix, Eigen::Lower> whole(lower);
  return whole.solve(b);
}

TEST(SplitCholesky, GridSolveEqualsOneFactorisation) {
  std::mt19937 random(7);
  for (int k : {12, 40, 75}) {
    const SparseMatrix lower = grid(k, random);
    SplitCholesky split;
    ASSERT_TRUE(split.analyze(lower)) << k;
    EXPECT_GT(split.separator_size(), 0);
    EXPECT_LE(split.separator_size(), 2 * k) << k;  // a level set of the grid, not a blob
    ASSERT_TRUE(split.factorize(lower));
    Eigen::VectorXd b = Eigen::VectorXd::Random(k * k);
    const Eigen::VectorXd x = split.solve(b), expected = whole_solve(lower, b);
    EXPECT_LT((x - expected).cwiseAbs().maxCoeff(), 1e-12 * expected.cwiseAbs().maxCoeff()) << k;
    const Eigen::VectorXd residual = lower.selfadjointView<Eigen::Lower>() * x - b;
    EXPECT_LT(residual.norm(), 1e-12 * b.norm()) << k;
    // New values in the same pattern: factorised again, solved again.
    SparseMatrix doubled = 2.0 * lower;
    ASSERT_TRUE(split.factorize(doubled));
    EXPECT_LT((split.solve(b) - 0.5 * expected).cwiseAbs().maxCoeff(), 1e-12 * expected.cwiseAbs().maxCoeff());
  }
}

TEST(SplitCholesky, RefusesGraphsThatDoNotSplit) {
  // Two grids with no edge between them: not connected.
  std::mt19937 random(3);
  const SparseMatrix one = grid(10, random);
  std::vector<Eigen::Triplet<double>> entries;
  for (int c = 0; c < one.outerSize(); ++c)
    for (SparseMatrix::InnerIterator it(one, c); it; ++it) {
      entries.emplace_back(it.row(), it.col(), it.value());
      entries.emplace_back(it.row() + 100, it.col() + 100, it.value());
    }
  SparseMatrix two(200, 200);
  two.setFromTriplets(entries.begin(), entries.end());
  EXPECT_FALSE(SplitCholesky().analyze(two));
  // A star: every level set but the centre's is one side's all.
  std::vector<std::pair<int, int>> star;
  for (int v = 1; v < 50; ++v) star.emplace_back(0, v);
  EXPECT_FALSE(SplitCholesky().analyze(laplacian(50, star, std::vector<double>(49, 1.0), Eigen::VectorXd::Ones(50))));
}

TEST(SplitCholesky, IndefiniteMatrixFailsToFactorise) {
  std::mt19937 random(5);
  SparseMatrix lower = grid(20, random);
  SplitCholesky split;
  ASSERT_TRUE(split.analyze(lower));
  lower.coeffRef(150, 150) = -1.0;
  EXPECT_FALSE(split.factorize(lower));
}

// The equilibrium solver with the split from 100 unknowns on gives the heights
// of one factorisation, and its residual stays at round-off.
TEST(SplitCholesky, VerticalEquilibriumWithTheSplitEqualsWithout) {
  const int k = 60;
  const int n = (k + 1) * (k + 1);
  Eigen::MatrixX2i edges(2 * k * (k + 1), 2);
  int e = 0;
  for (int i = 0; i <= k; ++i)
    for (int j = 0; j <= k; ++j) {
      if (i < k) edges.row(e++) << i * (k + 1) + j, (i + 1) * (k + 1) + j;
      if (j < k) edges.row(e++) << i * (k + 1) + j, i * (k + 1) + j + 1;
    }
  std::vector<bool> supported(static_cast<size_t>(n), false);
  Eigen::VectorXd heights = Eigen::VectorXd::Zero(n), loads = Eigen::VectorXd::Constant(n, 0.25);
  for (int i = 0; i <= k; ++i)
    for (int j = 0; j <= k; ++j)
      if (i == 0 || j == 0 || i == k || j == k) {
        supported[i * (k + 1) + j] = true;
        heights(i * (k + 1) + j) = 0.01 * i;
      }
  std::mt19937 random(11);
  std::uniform_real_distribution<double> density(0.5, 2.0);
  Eigen::VectorXd q(edges.rows());
  for (Eigen::Index k2 = 0; k2 < q.size(); ++k2) q(k2) = density(random);

  VerticalEquilibriumSolverOptions options;
  options.split_from_unknowns = 100;
  VerticalEquilibriumSolver split(options), whole;
  split.analyze(n, edges, supported);
  whole.analyze(n, edges, supported);
  EXPECT_EQ(split.split(), std::thread::hardware_concurrency() >= 2);
  EXPECT_FALSE(whole.split());  // 3,481 unknowns, below the default 40,000
  const VerticalEquilibriumResult a = split.solve(q, loads, heights), b = whole.solve(q, loads, heights);
  ASSERT_TRUE(a.success && b.success);
  EXPECT_LT((a.heights - b.heights).cwiseAbs().maxCoeff(), 1e-12 * b.heights.cwiseAbs().maxCoeff());
  EXPECT_LT(a.max_relative_residual, 1e-12);
  // A second solve with other loads reuses the split factorisation.
  const VerticalEquilibriumResult c = split.solve(q, 2.0 * loads, heights), d = whole.solve(q, 2.0 * loads, heights);
  EXPECT_LT((c.heights - d.heights).cwiseAbs().maxCoeff(), 1e-12 * d.heights.cwiseAbs().maxCoeff());
}

}  // namespace
}  // namespace voussoir
