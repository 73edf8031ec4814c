// Least-squares reciprocal diagrams (Panozzo et al. 2013 Sec. 5.1, Eq. 11-13):
// on random meshes the diagrams end parallel within the tolerance, with
// positive force densities in horizontal equilibrium (Panozzo Eq. 3).

#include "core/bestfit/least_squares_reciprocal.h"

#include <gtest/gtest.h>

#include <random>

#include "core/bestfit/form_diagram_grid.h"
#include "core/network.h"
#include "tests/support/random_point.h"

namespace voussoir {
namespace {

TEST(LeastSquaresReciprocal, RandomMeshesEndParallel) {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> jitter(-0.25, 0.25);
  for (int k = 0; k < 6; ++k) {
    PlanDomain domain;
    domain.outer = circle_polygon({0, 0}, 1 + 0.3 * k, 48);
    FormDiagram diagram = triangulate_domain(domain, 0.2 + 0.03 * k);
    const Eigen::MatrixX2i edges = edges_from_faces(diagram.faces);
    const int n = static_cast<int>(diagram.vertices.rows());
    std::vector<bool> supported(n, false);
    for (int v : diagram.boundary_loops[0]) supported[v] = true;
    // Jitter interior vertices so the first diagram is far from reciprocal.
    const double spacing = 0.2 + 0.03 * k;
    for (int v = 0; v < n; ++v)
      if (!supported[v]) diagram.vertices.row(v) += spacing * test_support::random_point(jitter, random).transpose();
    const auto topology = force_diagram_topology(n, diagram.faces, edges, supported);
    Eigen::MatrixX2d plan = diagram.vertices;
    Eigen::MatrixX2d dual = initial_force_diagram(topology, plan, diagram.faces, edges);
    const double initial_angle = reciprocal_max_angle_deg(topology, plan, dual, edges);
    const LeastSquaresReciprocal diagrams(topology, edges, supported);
    const auto result = diagrams.run(plan, dual);
    ASSERT_TRUE(result.success) << result.message;
    EXPECT_GT(initial_angle, 0.01);
    EXPECT_LE(result.max_angle_deg, 0.01);
    EXPECT_NEAR(result.max_angle_deg, reciprocal_max_angle_deg(topology, plan, dual, edges), 1e-12);
    // Supports kept their plan positions.
    for (int v = 0; v < n; ++v)
      if (supported[v]) EXPECT_EQ((plan.row(v) - diagram.vertices.row(v)).norm(), 0.0);
    // Panozzo Eq. 3 with w from the diagrams: residual small against the forces.
    const Eigen::VectorXd w = reciprocal_force_densities(topology, plan, dual, edges);
    Eigen::MatrixX2d residual = Eigen::MatrixX2d::Zero(n, 2);
    double force_scale = 0;
    for (Eigen::Index e = 0; e < edges.rows(); ++e) {
      if (!topology.in_form[e]) continue;
      EXPECT_GT(w(e), 0);
      const Eigen::RowVector2d force = w(e) * (plan.row(edges(e, 1)) - plan.row(edges(e, 0)));
      force_scale = std::max(force_scale, force.norm());
      residual.row(edges(e, 0)) += force;
      residual.row(edges(e, 1)) -= force;
    }
    for (int v = 0; v < n; ++v)
      if (!supported[v]) EXPECT_LT(residual.row(v).norm(), 1e-2 * force_scale);
  }
}

TEST(LeastSquaresReciprocal, NonConvergenceIsReportedWithTheAngleReached) {
  const FormDiagram grid = rectangle_grid(0, 0, 1, 1, 4, 4);
  const Eigen::MatrixX2i edges = edges_from_faces(grid.faces);
  std::vector<bool> supported(grid.vertices.rows(), false);
  for (int v : grid.boundary_loops[0]) supported[v] = true;
  const auto topology = force_diagram_topology(25, grid.faces, edges, supported);
  Eigen::MatrixX2d plan = grid.vertices;
  plan.row(12) += Eigen::RowVector2d(0.1, 0.07);
  Eigen::MatrixX2d dual = initial_force_diagram(topology, plan, grid.faces, edges);
  LeastSquaresReciprocalOptions options;
  options.max_iterations = 2;
  const auto result = LeastSquaresReciprocal(topology, edges, supported, options).run(plan, dual);
  EXPECT_FALSE(result.success);
  EXPECT_EQ(result.iterations, 2);
  EXPECT_NE(result.message.find("did not converge"), std::string::npos);
  EXPECT_NE(result.message.find("degrees"), std::string::npos);
}

TEST(LeastSquaresReciprocal, IntegratedForceDiagramIsExactForEquilibrium) {
  // A regular grid with uniform w is in horizontal equilibrium: integrating
  // Gamma* from w e gives an exactly parallel diagram.
  const FormDiagram grid = rectangle_grid(0, 0, 2, 1, 6, 3);
  const Eigen::MatrixX2i edges = edges_from_faces(grid.faces);
  const int n = static_cast<int>(grid.vertices.rows());
  std::vector<bool> supported(n, false);
  for (int v : grid.boundary_loops[0]) supported[v] = true;
  const auto topology = force_diagram_topology(n, grid.faces, edges, supported);
  Eigen::MatrixX2d dual = Eigen::MatrixX2d::Zero(topology.num_dual_vertices(), 2);
  Eigen::VectorXd w = Eigen::VectorXd::Constant(edges.rows(), 3.0);
  const LeastSquaresReciprocal diagrams(topology, edges, supported);
  diagrams.integrate_force_diagram(grid.vertices, dual, w);
  EXPECT_LT(reciprocal_max_angle_deg(topology, grid.vertices, dual, edges), 1e-9);
  const Eigen::VectorXd recovered = reciprocal_force_densities(topology, grid.vertices, dual, edges);
  for (Eigen::Index e = 0; e < edges.rows(); ++e)
    if (topology.in_form[e]) EXPECT_NEAR(recovered(e), 3.0, 1e-9);
}

}  // namespace
}  // namespace voussoir
