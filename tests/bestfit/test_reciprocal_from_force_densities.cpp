// The force diagram of a form diagram under given force densities, when one
// exists (core/bestfit/reciprocal_from_force_densities.h; Panozzo et al. 2013
// Sec. 3, Lemma 1, Panozzo Eq. 3): a square grid under equal q is in
// horizontal equilibrium, so every dual edge is parallel to its edge and
// q |e| long; a moved interior vertex, or a missing q, gives a reason instead.

#include "core/bestfit/reciprocal_from_force_densities.h"

#include <gtest/gtest.h>

#include <cmath>

namespace voussoir {
namespace {

// An n x n grid of unit squares: CCW quads, their edges, the border supported.
struct QuadGrid {
  Eigen::MatrixX2d plan;
  std::vector<std::vector<int>> faces;
  Eigen::MatrixX2i edges;
  std::vector<bool> supported;
};

QuadGrid quad_grid(int n) {
  QuadGrid g;
  g.plan.resize((n + 1) * (n + 1), 2);
  std::vector<Eigen::Vector2i> edges;
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x) {
      const int v = y * (n + 1) + x;
      g.plan.row(v) << x, y;
      g.supported.push_back(x == 0 || y == 0 || x == n || y == n);
      if (x < n) edges.emplace_back(v, v + 1);
      if (y < n) edges.emplace_back(v, v + n + 1);
      if (x < n && y < n) g.faces.push_back({v, v + 1, v + n + 2, v + n + 1});
    }
  g.edges.resize(static_cast<Eigen::Index>(edges.size()), 2);
  for (size_t e = 0; e < edges.size(); ++e) g.edges.row(static_cast<Eigen::Index>(e)) = edges[e].transpose();
  return g;
}

TEST(ReciprocalFromForceDensities, EqualDensitiesOnAGridGiveParallelDualEdgesOfLengthQTimesE) {
  const QuadGrid g = quad_grid(5);
  const double q = 2.5;
  const ReciprocalFromForceDensitiesResult result = reciprocal_from_force_densities(
      g.plan, g.faces, g.edges, g.supported, Eigen::VectorXd::Constant(g.edges.rows(), q));
  ASSERT_TRUE(result.reciprocal) << result.reason;
  EXPECT_TRUE(result.reason.empty());
  EXPECT_LT(result.max_angle_deg, 1e-9);
  EXPECT_LT(result.max_relative_length_error, 1e-12);
  ASSERT_EQ(result.diagram.edges.rows(), g.edges.rows());
  int duals = 0;
  for (Eigen::Index e = 0; e < g.edges.rows(); ++e) {
    if (result.diagram.edges(e, 0) < 0) continue;
    const Eigen::Vector2d edge = (g.plan.row(g.edges(e, 1)) - g.plan.row(g.edges(e, 0))).transpose();
    const Eigen::Vector2d dual = (result.diagram.vertices.row(result.diagram.edges(e, 1)) -
                                  result.diagram.vertices.row(result.diagram.edges(e, 0))).transpose();
    EXPECT_NEAR(dual.norm(), q * edge.norm(), 1e-12) << e;
    EXPECT_NEAR(edge.x() * dual.y() - edge.y() * dual.x(), 0.0, 1e-12) << e;  // parallel
    ++duals;
  }
  EXPECT_GT(duals, 0);
}

TEST(ReciprocalFromForceDensities, AMovedVertexOrMissingDensitiesGiveAReason) {
  QuadGrid g = quad_grid(4);
  g.plan.row(12) += Eigen::RowVector2d(0.2, 0.1);  // an interior vertex off its equilibrium
  const Eigen::VectorXd q = Eigen::VectorXd::Ones(g.edges.rows());
  const ReciprocalFromForceDensitiesResult moved =
      reciprocal_from_force_densities(g.plan, g.faces, g.edges, g.supported, q);
  EXPECT_FALSE(moved.reciprocal);
  EXPECT_NE(moved.reason.find("not in horizontal equilibrium"), std::string::npos) << moved.reason;
  EXPECT_GT(moved.max_angle_deg, 0.01);
  EXPECT_EQ(moved.diagram.vertices.rows(), 0);

  const ReciprocalFromForceDensitiesResult none =
      reciprocal_from_force_densities(g.plan, g.faces, g.edges, g.supported, Eigen::VectorXd());
  EXPECT_FALSE(none.reciprocal);
  EXPECT_FALSE(none.reason.empty());
  Eigen::VectorXd not_finite = q;
  not_finite(3) = std::nan("");
  EXPECT_NE(reciprocal_from_force_densities(g.plan, g.faces, g.edges, g.supported, not_finite).reason.find("not finite"),
            std::string::npos);
}

}  // namespace
}  // namespace voussoir
