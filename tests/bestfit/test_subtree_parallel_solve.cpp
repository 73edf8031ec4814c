// Solves with an LDL^T factor on two threads by subtrees of the elimination
// tree (subtree_parallel_solve.h): the same bits as Eigen's SimplicialLDLT
// solve, with one thread or two, on a matrix ordered as the projector orders
// P P^T (AMD) and with right-hand sides that have zeros (Eigen's skip).

#include "core/bestfit/subtree_parallel_solve.h"

#include <gtest/gtest.h>

#include <Eigen/OrderingMethods>
#include <Eigen/SparseCholesky>
#include <cstring>
#include <random>
#include <vector>

#include "tests/support/ordered_lattice_matrix.h"

namespace voussoir {
namespace {

using Factor = Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Upper, Eigen::NaturalOrdering<int>>;


bool same_bits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<size_t>(a.size())) == 0;
}

TEST(SubtreeParallelSolve, SameBitsAsEigenWithOneThreadOrTwo) {
  const Eigen::SparseMatrix<double> matrix = ordered_lattice_matrix(100);
  Factor factor(matrix);
  ASSERT_EQ(factor.info(), Eigen::Success);
  ASSERT_EQ(factor.permutationP().size(), 0);
  const SubtreeParallelSolve solve(factor.matrixL().nestedExpression(), factor.vectorD());
  ASSERT_TRUE(solve.parallel());
  EXPECT_GT(solve.jobs(), 1);
  EXPECT_LT(solve.top_share(), 0.3);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> value(-1, 1);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd rhs(matrix.rows());
    for (Eigen::Index k = 0; k < rhs.size(); ++k) rhs(k) = value(random);
    // Sparse right-hand sides, whose zero columns Eigen skips. (A missing skip
    // would change only the signs of zeros, which the backward sums then
    // lose: with it removed, or with -0 entries, this test still passes.)
    if (trial % 2 == 1)
      for (Eigen::Index k = 0; k < rhs.size(); ++k)
        if (k % 3 != 0) rhs(k) = 0;
    const Eigen::VectorXd expected = factor.solve(rhs);
    EXPECT_TRUE(same_bits(solve.solve(rhs, 2), expected)) << "trial " << trial;
    EXPECT_TRUE(same_bits(solve.solve(rhs, 1), expected)) << "trial " << trial;
  }
}

TEST(SubtreeParallelSolve, SmallFactorsSolveSeriallyWithTheSameBits) {
  const Eigen::SparseMatrix<double> matrix = ordered_lattice_matrix(30);
  Factor factor(matrix);
  ASSERT_EQ(factor.info(), Eigen::Success);
  const SubtreeParallelSolve solve(factor.matrixL().nestedExpression(), factor.vectorD());
  EXPECT_FALSE(solve.parallel());
  const Eigen::VectorXd rhs = Eigen::VectorXd::LinSpaced(matrix.rows(), -1, 2);
  EXPECT_TRUE(same_bits(solve.solve(rhs), factor.solve(rhs)));
}

}  // namespace
}  // namespace voussoir
