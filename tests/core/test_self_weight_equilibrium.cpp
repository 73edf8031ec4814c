// Self-weight that follows the surface (core/self_weight_equilibrium.h): on
// the triangulated 20 x 20 grid with corner supports (437 unsupported
// vertices) the plain loop F <- G(F) settles into a cycle of period 2, and
// Newton-Krylov converges; the loads of the result agree with the surface.

#include <gtest/gtest.h>

#include "core/scene_equilibrium.h"
#include "core/self_weight_equilibrium.h"
#include "core/vertical_equilibrium.h"
#include "tests/support/tna_grids.h"

namespace voussoir {
namespace {

struct Loop {
  Scene scene = test_support::ortho_grid_scene(20, 10, true, test_support::GridSupports::Corners);
  std::vector<bool> supported = scene.supported_mask();
  VerticalEquilibriumSolver solver;
  Loop() { solver.analyze(scene.num_vertices(), scene.edges, supported); }
  HeightsForLoads heights() {
    return [this](const Eigen::VectorXd& loads) {
      return solver.solve(scene.force_densities, loads, scene.vertices.col(2)).heights;
    };
  }
  SelfWeightResult run(SelfWeightMethod method, int max_iterations, ProgressCallback progress = nullptr) {
    SelfWeightOptions options;
    options.method = method;
    options.max_iterations = max_iterations;
    options.progress = std::move(progress);
    return iterate_self_weight(scene.vertices, scene.faces, supported, scene.loads, Eigen::VectorXd(), heights(),
                               options);
  }
};

TEST(SelfWeight, ThePlainLoopCyclesWithPeriodTwo) {
  Loop loop;
  EXPECT_EQ(loop.scene.num_vertices() - static_cast<int>(loop.scene.supports.size()), 437);
  const SelfWeightResult a = loop.run(SelfWeightMethod::Plain, 60);
  const SelfWeightResult b = loop.run(SelfWeightMethod::Plain, 61);
  const SelfWeightResult c = loop.run(SelfWeightMethod::Plain, 62);
  EXPECT_FALSE(a.converged);
  EXPECT_GT(a.load_residual, 0.1);
  // Every second iterate is the same; consecutive ones are not.
  EXPECT_LT((a.heights - c.heights).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_GT((a.heights - b.heights).cwiseAbs().maxCoeff(), 0.1);
}

TEST(SelfWeight, NewtonKrylovConverges) {
  Loop loop;
  const SelfWeightResult result = loop.run(SelfWeightMethod::Newton, 500);
  ASSERT_TRUE(result.converged) << result.message;
  EXPECT_LE(result.load_residual, 1e-9);
  // Independently: the loads are the self-weight of the surface they hold up ...
  Eigen::MatrixX3d surface = loop.scene.vertices;
  surface.col(2) = result.heights;
  const Eigen::VectorXd surface_loads = vertex_dual_areas(surface, loop.scene.faces, DualArea::Voronoi, AreaMeasure::Surface);
  double worst = 0;
  for (int v = 0; v < loop.scene.num_vertices(); ++v)
    if (!loop.supported[v]) worst = std::max(worst, std::abs(surface_loads(v) - result.loads(v)));
  EXPECT_LE(worst, 1e-9 * surface_loads.maxCoeff());
  // ... and the heights are in equilibrium with them.
  const Eigen::VectorXd residuals = vertical_equilibrium_residuals(loop.scene.edges, loop.scene.force_densities,
                                                                   result.loads, result.heights, loop.supported);
  EXPECT_LE(residuals.cwiseAbs().maxCoeff(), 1e-9 * result.loads.maxCoeff());
}

// The callback sees every accepted iterate, its fraction rising to 1 at the
// tolerance; answering false stops at once with the cancelled message.
TEST(SelfWeight, ProgressReportsEveryIterateAndCancels) {
  Loop loop;
  std::vector<double> fractions;
  const SelfWeightResult full = loop.run(SelfWeightMethod::Newton, 500, [&](double fraction, const std::string& stage) {
    EXPECT_EQ(stage.rfind("self-weight: load residual", 0), 0u) << stage;
    fractions.push_back(fraction);
    return true;
  });
  ASSERT_TRUE(full.converged) << full.message;
  ASSERT_EQ(fractions.size(), full.residuals.size());
  EXPECT_EQ(fractions.front(), 0.0);
  EXPECT_EQ(fractions.back(), 1.0);

  int calls = 0;
  const SelfWeightResult stopped = loop.run(SelfWeightMethod::Newton, 500, [&](double, const std::string&) {
    return ++calls < 3;
  });
  EXPECT_EQ(calls, 3);
  EXPECT_TRUE(stopped.cancelled);
  EXPECT_FALSE(stopped.converged);
  EXPECT_EQ(stopped.residuals.size(), 3u);
  EXPECT_EQ(stopped.message.rfind(cancelled_message(), 0), 0u) << stopped.message;
}

TEST(SelfWeight, SceneEquilibriumAddsTheFileLoads) {
  Scene scene = test_support::ortho_grid_scene(6, 6, false, test_support::GridSupports::Boundary);
  scene.loads(24) = 2;  // the centre
  SceneEquilibriumOptions options;
  options.self_weight = SelfWeightOptions{};
  options.self_weight->density = 0.5;
  solve_scene_equilibrium(scene, "grid.json", options);
  EXPECT_LE(scene.report["self_weight"]["load_residual"].get<double>(), 1e-9);
  EXPECT_LE(scene.report["max_relative_residual"].get<double>(), 1e-10);
  const Eigen::VectorXd areas =
      vertex_dual_areas(scene.vertices, scene.faces, DualArea::Voronoi, AreaMeasure::Surface);
  EXPECT_NEAR(scene.loads(24), 2 + 0.5 * areas(24), 1e-8);
  EXPECT_NEAR(scene.loads(8), 0.5 * areas(8), 1e-8);
}

}  // namespace
}  // namespace voussoir
