// Horizontal equilibrium (core/tna/horizontal_equilibrium.h): the force
// diagram is parallel within the tolerance, supports and fixed vertices do
// not move, and alpha = 100 leaves a form diagram already in equilibrium as
// it is.

#include <gtest/gtest.h>

#include <random>

#include "core/input_error.h"
#include "core/tna/horizontal_equilibrium.h"
#include "tests/support/tna_grids.h"
#include "tests/support/random_point.h"

namespace voussoir {
namespace {

using test_support::GridSupports;
using test_support::ortho_grid_scene;

// An n x n quad grid over [0, n]^2 supported on its boundary, the free
// vertices moved by up to +-amplitude in x and y.
Scene jittered_grid(int n, unsigned seed, double amplitude) {
  Scene scene = ortho_grid_scene(n, n, false, GridSupports::Boundary);
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> jitter(-amplitude, amplitude);
  const std::vector<bool> supported = scene.supported_mask();
  for (int v = 0; v < scene.num_vertices(); ++v)
    if (!supported[v]) scene.vertices.row(v).head<2>() += test_support::random_point(jitter, random).transpose();
  return scene;
}

TEST(HorizontalEquilibrium, ConvergesWithSupportsAndFixedVerticesInPlace) {
  const Scene scene = jittered_grid(8, 7, 0.25);
  const std::vector<bool> supported = scene.supported_mask();
  const Eigen::MatrixX2d plan = scene.vertices.leftCols<2>();
  HorizontalOptions options;
  options.alpha = 50;
  options.fixed = {30, 40};
  const HorizontalResult result = horizontal_equilibrium(plan, scene.faces, scene.edges, supported, options);
  ASSERT_TRUE(result.success) << result.message;
  EXPECT_LE(result.max_angle_deg, 0.01);
  EXPECT_LE(reciprocal_max_angle_deg(result.topology, result.plan, result.force_diagram, scene.edges), 0.01);
  EXPECT_GT(result.largest_plan_move, 1e-3);  // alpha < 100 moves the form diagram
  for (int v = 0; v < scene.num_vertices(); ++v)
    if (supported[v]) EXPECT_EQ(result.plan.row(v), plan.row(v)) << v;
  for (int v : options.fixed) EXPECT_EQ(result.plan.row(v), plan.row(v)) << v;
  // q = |e*| / |e| on every unsupported edge, positive.
  for (Eigen::Index e = 0; e < scene.edges.rows(); ++e) {
    if (!result.topology.in_form[e]) {
      EXPECT_EQ(result.force_densities(e), 0);
      continue;
    }
    const double form = (result.plan.row(scene.edges(e, 1)) - result.plan.row(scene.edges(e, 0))).norm();
    const double force = (result.force_diagram.row(result.topology.dual_edges(e, 1)) -
                          result.force_diagram.row(result.topology.dual_edges(e, 0))).norm();
    EXPECT_GT(result.force_densities(e), 0);
    EXPECT_NEAR(result.force_densities(e), force / form, 1e-5 * force / form);
  }
}

TEST(HorizontalEquilibrium, AlphaHundredKeepsAFormDiagramInEquilibrium) {
  // A regular grid supported on its boundary is in equilibrium with q = 1.
  const Scene scene = ortho_grid_scene(10, 10, false, GridSupports::Boundary);
  const Eigen::MatrixX2d plan = scene.vertices.leftCols<2>();
  const HorizontalResult result = horizontal_equilibrium(plan, scene.faces, scene.edges, scene.supported_mask());
  ASSERT_TRUE(result.success) << result.message;
  EXPECT_LE(result.max_angle_deg, 0.01);
  EXPECT_LE((result.plan - plan).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(HorizontalEquilibrium, ReportsTheAngleWhenItDoesNotConverge) {
  // The triangulated grid on four corners has no compression-only force diagram.
  const Scene scene = ortho_grid_scene(6, 6, true, GridSupports::Corners);
  HorizontalOptions options;
  options.max_iterations = 200;
  const HorizontalResult result =
      horizontal_equilibrium(scene.vertices.leftCols<2>(), scene.faces, scene.edges, scene.supported_mask(), options);
  EXPECT_FALSE(result.success);
  EXPECT_GT(result.max_angle_deg, 0.01);
  EXPECT_NE(result.message.find("did not converge"), std::string::npos);
}

// A start that is already a parallel force diagram of the plan is kept
// (0 iterations, the same positions and force densities) at any alpha; a
// start of another size is refused.
TEST(HorizontalEquilibrium, StartsFromAGivenForceDiagram) {
  const Scene grid = jittered_grid(6, 3, 0.2);
  HorizontalOptions options;
  options.alpha = 50;
  options.tolerance_deg = 1e-6;
  const std::vector<bool> supported = grid.supported_mask();
  const HorizontalResult first =
      horizontal_equilibrium(grid.vertices.leftCols<2>(), grid.faces, grid.edges, supported, options);
  ASSERT_TRUE(first.success) << first.message;
  ASSERT_GT(first.iterations, 0);
  options.start = first.force_diagram;
  const HorizontalResult again = horizontal_equilibrium(first.plan, grid.faces, grid.edges, supported, options);
  ASSERT_TRUE(again.success) << again.message;
  EXPECT_EQ(again.iterations, 0);
  EXPECT_EQ(again.plan, first.plan);
  EXPECT_EQ(again.force_diagram, first.force_diagram);
  EXPECT_EQ(again.force_densities, first.force_densities);
  options.start = first.force_diagram.topRows(3);
  EXPECT_THROW(horizontal_equilibrium(first.plan, grid.faces, grid.edges, supported, options), InputError);
}

}  // namespace
}  // namespace voussoir
