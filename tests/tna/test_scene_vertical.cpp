// Vertical equilibrium to a height (core/tna/scene_vertical.h): --zmax puts
// the highest vertex at H to round-off with the equilibrium residual at
// round-off; --scale R is `equilibrium` with R q; self-weight converges; a
// zmax below a support is refused naming it.

#include <gtest/gtest.h>

#include "core/input_error.h"
#include "core/scene_equilibrium.h"
#include "core/scene_io.h"
#include "core/tna/scene_horizontal.h"
#include "core/tna/scene_vertical.h"
#include "tests/support/tna_grids.h"

namespace voussoir {
namespace {

using test_support::GridSupports;
using test_support::ortho_grid_scene;

// The COMPAS-style pipeline's start: a corner-supported grid with relaxed
// openings and its force diagram, loads 1 at every vertex.
Scene relaxed_grid() {
  Scene scene = ortho_grid_scene(12, 10, false, GridSupports::Corners);
  SceneHorizontalOptions options;
  options.relax_openings_sag = 0.1;
  solve_scene_horizontal(scene, "grid.json", options);
  scene.loads = Eigen::VectorXd::Ones(scene.num_vertices());
  return scene;
}

TEST(SceneVertical, ZmaxHitsTheHeightExactly) {
  Scene scene = relaxed_grid();
  scene.vertices(0, 2) = 0.5;  // supports at different heights
  SceneVerticalOptions options;
  options.zmax = 3;
  const SceneVerticalResult result = solve_scene_vertical(scene, "grid.json", options);
  const std::vector<bool> supported = scene.supported_mask();
  double highest = -INFINITY;
  for (int v = 0; v < scene.num_vertices(); ++v)
    if (!supported[v]) highest = std::max(highest, scene.vertices(v, 2));
  EXPECT_NEAR(highest, 3, 1e-12);
  EXPECT_EQ(scene.vertices(result.highest_vertex, 2), highest);
  EXPECT_LE(result.equilibrium.max_relative_residual, 1e-10);
  // The file is consistent: equilibrium on it gives the same heights.
  Scene again = scene;
  solve_scene_equilibrium(again, "grid.json");
  EXPECT_LE((again.vertices.col(2) - scene.vertices.col(2)).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_GT(result.scale, 0);
}

TEST(SceneVertical, ScaleIsEquilibriumWithScaledForceDensities) {
  const Scene start = relaxed_grid();
  Scene scaled = start;
  SceneVerticalOptions options;
  options.scale = 2.5;
  solve_scene_vertical(scaled, "grid.json", options);
  Scene reference = start;
  reference.force_densities *= 2.5;
  solve_scene_equilibrium(reference, "grid.json");
  EXPECT_LE((scaled.vertices.col(2) - reference.vertices.col(2)).cwiseAbs().maxCoeff(),
            1e-12 * reference.vertices.col(2).cwiseAbs().maxCoeff());
  EXPECT_LE((scaled.force_densities - reference.force_densities).cwiseAbs().maxCoeff(), 0.0);
}

TEST(SceneVertical, ZmaxWithSelfWeightConverges) {
  Scene scene = relaxed_grid();
  scene.loads.setZero();
  SceneVerticalOptions options;
  options.zmax = 2;
  options.self_weight = SelfWeightOptions{};
  const SceneVerticalResult result = solve_scene_vertical(scene, "grid.json", options);
  ASSERT_TRUE(result.self_weight.converged);
  EXPECT_LE(result.self_weight.load_residual, 1e-9);
  EXPECT_NEAR(result.highest_height, 2, 1e-12);
  EXPECT_LE(result.equilibrium.max_relative_residual, 1e-10);
  Eigen::MatrixX3d surface = scene.vertices;
  const Eigen::VectorXd weight = vertex_dual_areas(surface, scene.faces, DualArea::Voronoi, AreaMeasure::Surface);
  const std::vector<bool> supported = scene.supported_mask();
  for (int v = 0; v < scene.num_vertices(); ++v)
    if (!supported[v]) EXPECT_NEAR(scene.loads(v), weight(v), 1e-8 * weight.maxCoeff()) << v;
}

// With a per-vertex thickness the loads are F0 + RHO t A on the final
// surface, and running again on the output (q as before, since vertical writes
// R q) gives the same heights and loads: the self-weight is added once.
TEST(SceneVertical, ZmaxWithThicknessAddsTheSelfWeightOnce) {
  const Scene start = test_support::thick_grid_scene();
  SceneVerticalOptions options;
  options.zmax = 2;
  options.self_weight = SelfWeightOptions{};
  options.self_weight->density = 0.8;
  Scene first = start;
  solve_scene_vertical(first, "grid.json", options);
  const Eigen::VectorXd areas = vertex_dual_areas(first.vertices, first.faces, DualArea::Voronoi, AreaMeasure::Surface);
  const Eigen::VectorXd expected = start.loads + 0.8 * first.thickness.cwiseProduct(areas);
  const std::vector<bool> supported = first.supported_mask();
  for (int v = 0; v < first.num_vertices(); ++v)
    if (!supported[v]) EXPECT_NEAR(first.loads(v), expected(v), 1e-9 * expected.maxCoeff()) << v;
  EXPECT_LE((first.loads - first.self_weight_loads - start.loads).cwiseAbs().maxCoeff(), 1e-15);

  Scene second = parse_scene(scene_to_json_text(first), "out.json");
  second.force_densities = start.force_densities;
  solve_scene_vertical(second, "out.json", options);
  EXPECT_LE((second.vertices - first.vertices).cwiseAbs().maxCoeff(), 1e-8 * 2);
  EXPECT_LE((second.loads - first.loads).cwiseAbs().maxCoeff(), 1e-8 * first.loads.maxCoeff());
  EXPECT_NEAR(second.report["vertical"]["scale"].get<double>(), first.report["vertical"]["scale"].get<double>(),
              1e-8 * first.report["vertical"]["scale"].get<double>());
}

TEST(SceneVertical, RefusesAZmaxBelowASupport) {
  Scene scene = relaxed_grid();
  scene.vertices(scene.supports[2], 2) = 4;
  SceneVerticalOptions options;
  options.zmax = 3;
  try {
    solve_scene_vertical(scene, "grid.json", options);
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(error.element(), "--zmax");
    EXPECT_NE(error.problem().find("vertices[" + std::to_string(scene.supports[2]) + "]"), std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace voussoir
