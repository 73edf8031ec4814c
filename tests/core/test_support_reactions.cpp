// Support reactions: the closed form of a four-bar star, the balance of the
// total load on solved random networks (1e-12 relative), and the symmetry of
// the reactions of a symmetric grid vault.

#include "core/support_reactions.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/vertical_equilibrium.h"

namespace voussoir {
namespace {

// A free vertex at the origin on four bars to supports at (+-1, 0), (0, +-1).
TEST(SupportReactions, StarClosedForm) {
  Eigen::MatrixX3d vertices(5, 3);
  vertices << 0, 0, 0.75, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0;
  Eigen::MatrixX2i edges(4, 2);
  edges << 0, 1, 0, 2, 0, 3, 0, 4;
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(4, 2.0);
  Eigen::VectorXd loads(5);
  loads << 6, 0.5, 0, 0, 0;  // z0 = 6 / (4 q) = 0.75; 0.5 straight onto support 1
  const std::vector<bool> supported{false, true, true, true, true};
  const SupportReactionsResult result = support_reactions(vertices, edges, q, loads, supported);
  EXPECT_EQ(result.num_supports, 4);
  // R_1 = q (x_0 - x_1) + (0, 0, F_1) = 2 (-1, 0, 0.75) + (0, 0, 0.5): up and inward.
  EXPECT_DOUBLE_EQ(result.reactions(1, 0), -2.0);
  EXPECT_DOUBLE_EQ(result.reactions(1, 1), 0.0);
  EXPECT_DOUBLE_EQ(result.reactions(1, 2), 2.0);
  EXPECT_DOUBLE_EQ(result.reactions(3, 1), -2.0);
  EXPECT_DOUBLE_EQ(result.reactions(3, 2), 1.5);
  EXPECT_EQ(result.reactions.row(0).norm(), 0.0);
  EXPECT_DOUBLE_EQ(result.total_load, 6.5);
  EXPECT_DOUBLE_EQ(result.total_reaction.z(), 6.5);
  EXPECT_NEAR(result.total_reaction.head<2>().norm(), 0.0, 1e-15);
  EXPECT_NEAR(result.max_unsupported_residual, 0.0, 1e-15);
}

// Random networks solved for their heights: the vertical reactions sum to
// the total load to 1e-12 relative; an unsolved one does not, and says by how much.
TEST(SupportReactions, BalanceTheTotalLoadOnSolvedNetworks) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int trial = 0; trial < 10; ++trial) {
    const int side = 6 + trial;
    const int n = side * side;
    Eigen::MatrixX3d vertices(n, 3);
    std::vector<bool> supported(n, false);
    for (int r = 0; r < side; ++r)
      for (int c = 0; c < side; ++c) {
        const int v = r * side + c;
        vertices.row(v) << c + 0.3 * unit(random), r + 0.3 * unit(random), 0.2 * unit(random);
        supported[v] = r == 0 || c == 0 || r == side - 1 || c == side - 1;
      }
    std::vector<std::pair<int, int>> pairs;
    for (int r = 0; r < side; ++r)
      for (int c = 0; c < side; ++c) {
        if (c + 1 < side) pairs.push_back({r * side + c, r * side + c + 1});
        if (r + 1 < side) pairs.push_back({r * side + c, (r + 1) * side + c});
      }
    Eigen::MatrixX2i edges(static_cast<Eigen::Index>(pairs.size()), 2);
    Eigen::VectorXd q(edges.rows());
    for (Eigen::Index e = 0; e < edges.rows(); ++e) {
      edges.row(e) << pairs[e].first, pairs[e].second;
      q(e) = std::pow(10.0, 2 * unit(random) - 1);
    }
    Eigen::VectorXd loads(n);
    for (int v = 0; v < n; ++v) loads(v) = std::pow(10.0, 2 * unit(random) - 1);
    const VerticalEquilibriumResult solved = solve_vertical_equilibrium(edges, supported, q, loads, vertices.col(2));
    ASSERT_TRUE(solved.success) << solved.message;
    vertices.col(2) = solved.heights;
    const SupportReactionsResult result = support_reactions(vertices, edges, q, loads, supported);
    EXPECT_NEAR(result.total_reaction.z(), result.total_load, 1e-12 * result.total_load) << "trial " << trial;
    EXPECT_GT(result.total_load, 0);
    // Unsolved heights leave residual forces, and the balance misses by their sum.
    Eigen::MatrixX3d flat = vertices;
    for (int v = 0; v < n; ++v)
      if (!supported[v]) flat(v, 2) = 0;
    const SupportReactionsResult unsolved = support_reactions(flat, edges, q, loads, supported);
    EXPECT_GT(unsolved.max_unsupported_residual, 1e-3);
    EXPECT_GT(std::abs(unsolved.total_reaction.z() - unsolved.total_load), 1e-3);
  }
}

// A square grid vault with the whole boundary supported, uniform q and loads:
// mirrored supports have mirrored reactions, the four corners equal ones.
TEST(SupportReactions, SymmetricVaultHasSymmetricReactions) {
  const int side = 9, n = side * side;
  Eigen::MatrixX3d vertices(n, 3);
  std::vector<bool> supported(n, false);
  std::vector<std::pair<int, int>> pairs;
  for (int r = 0; r < side; ++r)
    for (int c = 0; c < side; ++c) {
      const int v = r * side + c;
      vertices.row(v) << c - 4.0, r - 4.0, 0.0;
      supported[v] = r == 0 || c == 0 || r == side - 1 || c == side - 1;
      if (c + 1 < side) pairs.push_back({v, v + 1});
      if (r + 1 < side) pairs.push_back({v, v + side});
    }
  Eigen::MatrixX2i edges(static_cast<Eigen::Index>(pairs.size()), 2);
  for (Eigen::Index e = 0; e < edges.rows(); ++e) edges.row(e) << pairs[e].first, pairs[e].second;
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(edges.rows(), 1.5);
  const Eigen::VectorXd loads = Eigen::VectorXd::Constant(n, 0.2);
  const VerticalEquilibriumResult solved = solve_vertical_equilibrium(edges, supported, q, loads, vertices.col(2));
  ASSERT_TRUE(solved.success);
  vertices.col(2) = solved.heights;
  const SupportReactionsResult result = support_reactions(vertices, edges, q, loads, supported);
  EXPECT_EQ(result.num_supports, 32);
  const double scale = result.reactions.cwiseAbs().maxCoeff();
  ASSERT_GT(scale, 0);
  for (int r = 0; r < side; ++r)
    for (int c = 0; c < side; ++c) {
      const int v = r * side + c, mirror_x = r * side + (side - 1 - c), swap = c * side + r;
      EXPECT_NEAR(result.reactions(v, 0), -result.reactions(mirror_x, 0), 1e-12 * scale);
      EXPECT_NEAR(result.reactions(v, 1), result.reactions(mirror_x, 1), 1e-12 * scale);
      EXPECT_NEAR(result.reactions(v, 2), result.reactions(mirror_x, 2), 1e-12 * scale);
      // The diagonal mirror swaps x and y.
      EXPECT_NEAR(result.reactions(v, 0), result.reactions(swap, 1), 1e-12 * scale);
      EXPECT_NEAR(result.reactions(v, 2), result.reactions(swap, 2), 1e-12 * scale);
    }
  // Edge supports next to a loaded interior vertex are pushed outward, so their reaction points inward.
  const int west = 4 * side;  // (c 0, r 4)
  EXPECT_GT(result.reactions(west, 0), 0);
  EXPECT_GT(result.reactions(west, 2), 0);
  EXPECT_NEAR(result.total_reaction.z(), result.total_load, 1e-12 * result.total_load);
  EXPECT_NEAR(result.total_reaction.head<2>().norm(), 0.0, 1e-12 * result.total_load);
}

}  // namespace
}  // namespace voussoir
