// core/bestfit/start_force_diagram.h: a square grid under equal q is in
// horizontal equilibrium (Panozzo Eq. 3), so its Gamma* has every dual edge
// parallel to its edge and q |e| long; too few, negative or unbalancing force
// densities throw StartForceDensitiesError naming force_densities.

#include "core/bestfit/start_force_diagram.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/plan_quad_grid.h"

namespace voussoir {
namespace {

using QuadGrid = test_support::PlanQuadGrid;
using test_support::plan_quad_grid;

std::string element_of_error(const QuadGrid& g, const ForceDiagramTopology& topology, const Eigen::VectorXd& q) {
  try {
    start_force_diagram(g.plan, g.faces, g.edges, g.supported, q, topology);
  } catch (const StartForceDensitiesError& error) {
    EXPECT_EQ(error.source(), "bestfit");
    return error.element();
  }
  return "no error";
}

TEST(StartForceDiagram, EqualDensitiesOnAGridGiveAReciprocalDiagram) {
  const QuadGrid g = plan_quad_grid(4);
  const ForceDiagramTopology topology =
      force_diagram_topology(static_cast<int>(g.plan.rows()), g.faces, g.edges, g.supported);
  const double q = 1.5;
  const Eigen::MatrixX2d dual =
      start_force_diagram(g.plan, g.faces, g.edges, g.supported, Eigen::VectorXd::Constant(g.edges.rows(), q), topology);
  ASSERT_EQ(dual.rows(), topology.num_dual_vertices());
  EXPECT_LT(reciprocal_max_angle_deg(topology, g.plan, dual, g.edges), 1e-9);
  const Eigen::VectorXd densities = reciprocal_force_densities(topology, g.plan, dual, g.edges);
  for (Eigen::Index e = 0; e < g.edges.rows(); ++e)
    if (topology.in_form[e]) EXPECT_NEAR(densities(e), q, 1e-12) << e;
}

TEST(StartForceDiagram, BadDensitiesAreNamed) {
  QuadGrid g = plan_quad_grid(4);
  const ForceDiagramTopology topology =
      force_diagram_topology(static_cast<int>(g.plan.rows()), g.faces, g.edges, g.supported);
  Eigen::VectorXd q = Eigen::VectorXd::Ones(g.edges.rows());
  EXPECT_EQ(element_of_error(g, topology, q.head(3)), "force_densities");
  int inner = 0;
  while (!topology.in_form[inner]) ++inner;
  q(inner) = -1;
  EXPECT_EQ(element_of_error(g, topology, q), "force_densities[" + std::to_string(inner) + "]");
  q(inner) = std::nan("");
  EXPECT_EQ(element_of_error(g, topology, q), "force_densities[" + std::to_string(inner) + "]");
  q.setOnes();
  g.plan.row(12) += Eigen::RowVector2d(0.2, 0.1);  // an interior vertex off its equilibrium
  EXPECT_EQ(element_of_error(g, topology, q), "force_densities");
}

}  // namespace
}  // namespace voussoir
