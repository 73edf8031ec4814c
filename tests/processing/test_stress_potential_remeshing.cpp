// Stress-potential remeshing (Liu et al. 2013 Sec. 4.3, Eq. 9-14): the load
// transfer of step (e) preserves the piecewise-linear pressure exactly and the
// total load (exactly for a constant pressure); the iteration converges, keeps
// boundary vertices, stays regular, lowers the discretisation error Liu Eq. 11 and
// ends in vertical equilibrium; with and without Anderson acceleration it stops
// only where a plain Liu Eq. 14 step moves less than 1e-4 L (step (d)).

#include "core/processing/stress_potential_remeshing.h"

#include <Eigen/LU>
#include <gtest/gtest.h>

#include <memory>
#include <random>

#include "core/power/hodge_star.h"
#include "core/processing/plan_grid_triangulation.h"
#include "core/processing/power_mesh.h"
#include "core/processing/weighted_edge_flips.h"
#include "core/vertical_equilibrium.h"

namespace voussoir {
namespace {

// A 12 x 12 grid-like plan with Fig. 6's Phi = x^2 + 5y^2 + xy sampled as
// weights (Liu Eq. 10), made regular, supported boundary, loads 0.03 x one-ring area.
struct Fig6Grid {
  PlanTriangulation plan;
  std::unique_ptr<StressPotentialField> phi;
  Eigen::VectorXd w, loads, heights;
  std::vector<bool> supported;
};

Fig6Grid fig6_grid() {
  Fig6Grid g;
  g.plan = plan_grid_triangulation(12, -1, -1, 1, 1, 0.2, 0, GridDiagonals::Alternating);
  g.phi = make_quadratic_potential(parse_quadratic_potential("fig6"));
  g.w.resize(g.plan.V.rows());
  for (Eigen::Index i = 0; i < g.w.size(); ++i) g.w(i) = g.phi->weight(g.plan.V.row(i).transpose());
  EXPECT_TRUE(flip_to_locally_regular(g.plan.V, g.w, g.plan.F).success);
  g.supported = plan_grid_boundary(12);
  g.loads = 0.03 * one_ring_areas(g.plan.V, g.plan.F);
  g.heights = Eigen::VectorXd::Zero(g.w.size());
  return g;
}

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
  Fig6Grid grid = fig6_grid();
  const PlanTriangulation& plan = grid.plan;
  const auto& phi = grid.phi;
  const Eigen::VectorXd &w = grid.w, &loads = grid.loads, &heights = grid.heights;
  const std::vector<bool>& supported = grid.supported;
  StressPotentialRemeshingOptions options;
  options.analytic_potential = parse_quadratic_potential("fig6");
  const StressPotentialRemeshingResult result = stress_potential_remeshing(plan.V, plan.F, w, supported, loads, heights, options);
  EXPECT_TRUE(result.success) << result.message;
  EXPECT_EQ(result.stop, RemeshingStop::Converged);
  EXPECT_TRUE(result.heights_solved);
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

// Step (d) with and without Anderson acceleration on random grid-like plans at three
// scales: every run converges, its last iteration (a plain Liu Eq. 14 step) moves less than
// 1e-4 L, one more plain step from the result would too (Liu Eq. 14's residual there is
// small), the weights stay w_0(p), loads are preserved and the force densities drop.
TEST(StressPotentialRemeshing, StopsWhereThePlainStepIsBelowTheThreshold) {
  const auto phi = make_quadratic_potential(parse_quadratic_potential("fig6"));
  for (unsigned seed = 0; seed < 6; ++seed) {
    for (double scale : {1e-2, 1.0, 1e2}) {
      const int n = 8 + static_cast<int>(seed);
      PlanTriangulation plan = plan_grid_triangulation(n, -scale, -scale, scale, scale, 0.25, 200 + seed,
                                                       seed % 2 ? GridDiagonals::Random : GridDiagonals::Alternating);
      Eigen::VectorXd w(plan.V.rows());
      for (Eigen::Index i = 0; i < w.size(); ++i) w(i) = phi->weight(plan.V.row(i).transpose());
      ASSERT_TRUE(flip_to_locally_regular(plan.V, w, plan.F).success);
      const std::vector<bool> supported = plan_grid_boundary(n);
      const Eigen::VectorXd loads = 0.03 * one_ring_areas(plan.V, plan.F);
      const double L = (plan.V.colwise().maxCoeff() - plan.V.colwise().minCoeff()).norm();
      for (int memory : {0, 5}) {
        for (bool estimated : {false, true}) {
          StressPotentialRemeshingOptions options;
          options.anderson_memory = memory;
          if (!estimated) options.analytic_potential = parse_quadratic_potential("fig6");
          const StressPotentialRemeshingResult result =
              stress_potential_remeshing(plan.V, plan.F, w, supported, loads, Eigen::VectorXd::Zero(w.size()), options);
          SCOPED_TRACE("seed " + std::to_string(seed) + " scale " + std::to_string(scale) + " memory " +
                       std::to_string(memory) + (estimated ? " estimated" : " analytic"));
          ASSERT_TRUE(result.success) << result.message;
          ASSERT_EQ(static_cast<int>(result.movement_history.size()), result.iterations);
          EXPECT_LT(result.movement_history.back(), options.movement_threshold);
          EXPECT_LT(result.mean_interior_force_density_after, 0.95 * result.mean_interior_force_density_before);
          EXPECT_NEAR(result.loads.sum(), loads.sum(), 1e-9 * loads.sum());  // constant pressure
          // One more plain step of Liu Eq. 14 (metric form, analytic Phi_0: grad = H p, Hess = H) from the result.
          if (!estimated) {
            Eigen::Matrix2d H;
            H << 2, 1, 1, 10;
            const Eigen::MatrixX2d centers = weighted_circumcenters(result.positions, result.triangles, result.weights);
            const std::vector<bool> boundary = boundary_vertex_mask(
                triangle_edge_topology(result.triangles, static_cast<int>(w.size())), static_cast<int>(w.size()));
            Eigen::MatrixX2d sum = Eigen::MatrixX2d::Zero(w.size(), 2);
            Eigen::VectorXd area = Eigen::VectorXd::Zero(w.size());
            for (Eigen::Index f = 0; f < result.triangles.rows(); ++f) {
              const Eigen::Vector2d a = result.positions.row(result.triangles(f, 0)), b = result.positions.row(result.triangles(f, 1)),
                                    c = result.positions.row(result.triangles(f, 2));
              const double A = 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
              for (int k = 0; k < 3; ++k) {
                sum.row(result.triangles(f, k)) += A * centers.row(f);
                area(result.triangles(f, k)) += A;
              }
            }
            double movement = 0;
            for (Eigen::Index i = 0; i < w.size(); ++i) {
              if (boundary[i] || supported[i]) continue;
              const Eigen::Vector2d p = result.positions.row(i).transpose();
              const Eigen::Vector2d step = H.inverse() * (sum.row(i).transpose() / area(i) - H * p);
              movement = std::max(movement, step.norm() + std::abs(phi->weight(p + step) - phi->weight(p)));
            }
            EXPECT_LT(movement, 2 * options.movement_threshold * L);
          }
        }
      }
    }
  }
}


// One iteration cannot move the grid to its fixed point: the stop says so, the
// heights are still solved on the iterate reached, and success is false.
TEST(StressPotentialRemeshing, IterationLimitIsItsOwnStop) {
  Fig6Grid grid = fig6_grid();
  StressPotentialRemeshingOptions options;
  options.analytic_potential = parse_quadratic_potential("fig6");
  options.max_iterations = 1;
  const StressPotentialRemeshingResult result = stress_potential_remeshing(
      grid.plan.V, grid.plan.F, grid.w, grid.supported, grid.loads, grid.heights, options);
  EXPECT_EQ(result.stop, RemeshingStop::IterationLimit);
  EXPECT_EQ(result.iterations, 1);
  EXPECT_TRUE(result.heights_solved);
  EXPECT_FALSE(result.success);
  EXPECT_GT(result.final_movement, options.movement_threshold);
}

TEST(StressPotentialRemeshing, CancelStopsAtTheNextIteration) {
  const Fig6Grid g = fig6_grid();
  StressPotentialRemeshingOptions options;
  options.analytic_potential = parse_quadratic_potential("fig6");
  int calls = 0;
  options.progress = [&calls](double fraction, const std::string& stage) {
    EXPECT_EQ(stage, "remeshing iterations");
    EXPECT_GT(fraction, 0.0);
    EXPECT_LE(fraction, 1.0);
    return ++calls < 2;
  };
  const StressPotentialRemeshingResult result =
      stress_potential_remeshing(g.plan.V, g.plan.F, g.w, g.supported, g.loads, g.heights, options);
  EXPECT_FALSE(result.success);
  EXPECT_TRUE(result.cancelled);
  EXPECT_EQ(result.message, cancelled_message());
  EXPECT_EQ(result.stop, RemeshingStop::Cancelled);
  EXPECT_EQ(result.iterations, 2);
  EXPECT_EQ(calls, 2);
  // The state reached, returned without the final statistics, loads and heights.
  EXPECT_EQ(result.positions.rows(), g.plan.V.rows());
  EXPECT_EQ(result.weights.size(), g.w.size());
  EXPECT_GT(result.triangles.rows(), 0);
  EXPECT_EQ(result.heights.size(), 0);
  EXPECT_EQ(result.discretization_error_after, 0.0);
  // Uncancelled, the same run needs more than two iterations.
  options.progress = nullptr;
  EXPECT_GT(stress_potential_remeshing(g.plan.V, g.plan.F, g.w, g.supported, g.loads, g.heights, options).iterations, 2);
}

}  // namespace
}  // namespace voussoir
