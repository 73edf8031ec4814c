// The force diagram of a form diagram under given force densities, when one
// exists (core/bestfit/reciprocal_from_force_densities.h; Panozzo et al. 2013
// Sec. 3, Lemma 1, Panozzo Eq. 3): a square grid under equal q is in
// horizontal equilibrium, so every dual edge is parallel to its edge and
// q |e| long; a moved interior vertex, or a missing q, gives a reason instead.

#include "core/bestfit/reciprocal_from_force_densities.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/plan_quad_grid.h"

namespace voussoir {
namespace {

using QuadGrid = test_support::PlanQuadGrid;
using test_support::plan_quad_grid;

TEST(ReciprocalFromForceDensities, EqualDensitiesOnAGridGiveParallelDualEdgesOfLengthQTimesE) {
  const QuadGrid g = plan_quad_grid(5);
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
  QuadGrid g = plan_quad_grid(4);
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
