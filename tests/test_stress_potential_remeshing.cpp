// Stress-potential remeshing (Liu et al. 2013 Sec. 4.3, Eq. 9-14): the load
// transfer of step (e) preserves the piecewise-linear pressure exactly and the
// total load (exactly for a constant pressure); the iteration converges, keeps
// boundary vertices, stays regular, lowers the discretisation error Eq. 11 and
// ends in vertical equilibrium.

#include "core/processing/stress_potential_remeshing.h"

#include <gtest/gtest.h>

#include <random>

#include "core/power/hodge_star.h"
#include "core/processing/plan_grid_triangulation.h"
#include "core/processing/power_mesh.h"
#include "core/processing/weighted_edge_flips.h"
#include "core/vertical_equilibrium.h"

namespace voussoir {
namespace {

TEST(StressPotentialRemeshing, LoadTransferPreservesPressureAndTotal) {
  for (unsigned seed = 0; seed < 5; ++seed) {
    for (double scale : {1e-2, 1.0, 1e3}) {
      const PlanTriangulation before = plan_grid_triangulation(10, 0, 0, scale, scale, 0.3, seed);
      const PlanTriangulation after = plan_grid_triangulation(10, 0, 0, scale, scale, 0.3, seed + 100);
      const Eigen::VectorXd areas0 = one_ring_areas(before.V, before.F);
      // Constant pressure: total load preserved exactly.
      const Eigen::VectorXd constant_loads = 2.5 * areas0;
      const Eigen::VectorXd moved = transfer_loads_piecewise_linear(before.V, before.F, constant_loads, after.V, after.F);
      EXPECT_NEAR(moved.sum(), constant_loads.sum(), 1e-10 * constant_loads.sum());
      // Linear pressure: reproduced exactly at every new vertex, total preserved to discretisation order.
      Eigen::VectorXd pressure = Eigen::VectorXd::Constant(before.V.rows(), 1.0) + before.V.col(0) / scale;
      const Eigen::VectorXd loads0 = pressure.cwiseProduct(areas0);
      const Eigen::VectorXd loads = transfer_loads_piecewise_linear(before.V, before.F, loads0, after.V, after.F);
      const Eigen::VectorXd areas = one_ring_areas(after.V, after.F);
      for (Eigen::Index i = 0; i < loads.size(); ++i)
        EXPECT_NEAR(loads(i) / areas(i), 1.0 + after.V(i, 0) / scale, 1e-9);
      EXPECT_NEAR(loads.sum(), loads0.sum(), 0.01 * loads0.sum());
    }
  }
}

TEST(StressPotentialRemeshing, ConvergesOnGridWithAnalyticPotential) {
  PlanTriangulation plan = plan_grid_triangulation(12, -1, -1, 1, 1, 0.2, 0, GridDiagonals::Alternating);
  const auto phi = make_quadratic_potential(parse_quadratic_potential("fig6"));
  Eigen::VectorXd w(plan.V.rows());
  for (Eigen::Index i = 0; i < w.size(); ++i) w(i) = phi->weight(plan.V.row(i).transpose());
  ASSERT_TRUE(flip_to_locally_regular(plan.V, w, plan.F).success);
  const std::vector<bool> supported = plan_grid_boundary(12);
  const Eigen::VectorXd loads = 0.03 * one_ring_areas(plan.V, plan.F);
  const Eigen::VectorXd heights = Eigen::VectorXd::Zero(w.size());
  StressPotentialRemeshingOptions options;
  options.analytic_potential = parse_quadratic_potential("fig6");
  const StressPotentialRemeshingResult result = stress_potential_remeshing(plan.V, plan.F, w, supported, loads, heights, options);
  EXPECT_TRUE(result.success) << result.message;
  EXPECT_LT(result.discretization_error_after, result.discretization_error_before);
  EXPECT_GT(result.discretization_error_after, 0);  // Phi lies above the convex Phi_0
  EXPECT_LT(result.mean_interior_force_density_after, 0.9 * result.mean_interior_force_density_before);
  for (Eigen::Index i = 0; i < w.size(); ++i) {
    if (supported[i]) { EXPECT_EQ(result.positions.row(i), plan.V.row(i)); }
    EXPECT_NEAR(result.weights(i), phi->weight(result.positions.row(i).transpose()), 1e-12);
  }
  const TriangleEdgeTopology topology = triangle_edge_topology(result.triangles, static_cast<int>(w.size()));
  for (Eigen::Index e = 0; e < result.force_densities.size(); ++e)
    if (!topology.is_boundary(e)) { EXPECT_GE(result.force_densities(e), -1e-9); }
  const Eigen::VectorXd residual =
      vertical_equilibrium_residuals(result.edges, result.force_densities, result.loads, result.heights, supported);
  EXPECT_LT(residual.cwiseAbs().maxCoeff(), 1e-9 * result.loads.maxCoeff());
  EXPECT_NEAR(result.loads.sum(), loads.sum(), 1e-9 * loads.sum());  // constant pressure
}

TEST(StressPotentialRemeshing, EstimatedPotentialReducesError) {
  PlanTriangulation plan = plan_grid_triangulation(10, -1, -1, 1, 1, 0.3, 4);
  Eigen::VectorXd w = Eigen::VectorXd::Zero(plan.V.rows());  // Phi = |p|^2 / 2: remeshing is ODT
  ASSERT_TRUE(flip_to_locally_regular(plan.V, w, plan.F).success);
  const std::vector<bool> supported = plan_grid_boundary(10);
  const Eigen::VectorXd loads = 0.03 * one_ring_areas(plan.V, plan.F);
  StressPotentialRemeshingOptions options;
  options.max_iterations = 100;
  const StressPotentialRemeshingResult result =
      stress_potential_remeshing(plan.V, plan.F, w, supported, loads, Eigen::VectorXd::Zero(w.size()), options);
  EXPECT_TRUE(result.success) << result.message;
  EXPECT_LT(result.discretization_error_after, result.discretization_error_before);
  EXPECT_GT(result.iterations, 1);
}

}  // namespace
}  // namespace voussoir
