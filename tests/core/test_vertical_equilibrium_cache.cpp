// Vertical equilibrium solved many times on one pattern
// (core/vertical_equilibrium_cache.h, Liu et al. 2013 Eq. 2): the pattern is
// analysed again only when the edges or the supports change, and a solve on a
// kept analysis gives the heights the one-shot solver gives.

#include "core/vertical_equilibrium_cache.h"

#include <gtest/gtest.h>

namespace voussoir {
namespace {

// A square grid of (n + 1)^2 vertices, its axis edges, the border supported.
struct Grid {
  Eigen::MatrixX2i edges;
  std::vector<bool> supported;
  int num_vertices = 0;
};

Grid grid(int n) {
  Grid g;
  g.num_vertices = (n + 1) * (n + 1);
  std::vector<Eigen::Vector2i> edges;
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x) {
      const int v = y * (n + 1) + x;
      if (x < n) edges.emplace_back(v, v + 1);
      if (y < n) edges.emplace_back(v, v + n + 1);
      g.supported.push_back(x == 0 || y == 0 || x == n || y == n);
    }
  g.edges.resize(static_cast<Eigen::Index>(edges.size()), 2);
  for (size_t e = 0; e < edges.size(); ++e) g.edges.row(static_cast<Eigen::Index>(e)) = edges[e].transpose();
  return g;
}

TEST(CachedVerticalEquilibriumSolver, AnalysesOnlyWhenEdgesOrSupportsChange) {
  Grid g = grid(5);
  CachedVerticalEquilibriumSolver solver;
  EXPECT_FALSE(solver.analyzed());
  EXPECT_FALSE(solver.analyze_if_changed(g.num_vertices, g.edges, g.supported));
  EXPECT_TRUE(solver.analyze_if_changed(g.num_vertices, g.edges, g.supported));
  EXPECT_EQ(solver.analyses(), 1);
  EXPECT_EQ(solver.edges(), g.edges);

  g.supported[7] = true;  // an interior vertex becomes a support
  EXPECT_FALSE(solver.analyze_if_changed(g.num_vertices, g.edges, g.supported));
  EXPECT_EQ(solver.analyses(), 2);

  g.edges.row(0).swap(g.edges.row(1));  // the same edges in another order are another pattern
  EXPECT_FALSE(solver.analyze_if_changed(g.num_vertices, g.edges, g.supported));
  g.edges.conservativeResize(g.edges.rows() - 1, 2);
  EXPECT_FALSE(solver.analyze_if_changed(g.num_vertices, g.edges, g.supported));
  EXPECT_EQ(solver.analyses(), 4);
  EXPECT_TRUE(solver.analyzed());
}

TEST(CachedVerticalEquilibriumSolver, SolvesAsTheOneShotSolver) {
  const Grid g = grid(6);
  CachedVerticalEquilibriumSolver solver;
  solver.analyze_if_changed(g.num_vertices, g.edges, g.supported);
  const Eigen::VectorXd heights = Eigen::VectorXd::Zero(g.num_vertices);
  for (double q : {1.0, 2.5}) {
    const Eigen::VectorXd densities = Eigen::VectorXd::Constant(g.edges.rows(), q);
    const Eigen::VectorXd loads = Eigen::VectorXd::Constant(g.num_vertices, 0.1);
    solver.analyze_if_changed(g.num_vertices, g.edges, g.supported);
    const VerticalEquilibriumResult kept = solver.solve(densities, loads, heights);
    const VerticalEquilibriumResult once = solve_vertical_equilibrium(g.edges, g.supported, densities, loads, heights);
    ASSERT_TRUE(kept.success && once.success);
    EXPECT_LT((kept.heights - once.heights).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_LT(kept.max_relative_residual, 1e-12);
  }
  EXPECT_EQ(solver.analyses(), 1);
}

}  // namespace
}  // namespace voussoir
