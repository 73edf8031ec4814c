// The self-weight step of the scene jobs (core/scene_self_weight.h), through
// `equilibrium --self-weight` (`vertical`: tests/tna/test_scene_vertical.cpp):
// a per-vertex thickness t makes the loads F0_i + RHO t_i A_i on the final
// surface; t doubled everywhere is RHO doubled; the self-weight part is kept
// apart, so a second run on the output adds it once; bad thickness is refused.

#include <gtest/gtest.h>

#include "core/input_error.h"
#include "core/scene_equilibrium.h"
#include "core/scene_io.h"
#include "core/scene_self_weight.h"
#include "tests/support/tna_grids.h"

namespace voussoir {
namespace {

using test_support::thick_grid_scene;

SceneEquilibriumOptions with_self_weight(double density) {
  SceneEquilibriumOptions options;
  options.self_weight = SelfWeightOptions{};
  options.self_weight->density = density;
  return options;
}

double largest_unsupported(const Scene& scene, const Eigen::VectorXd& values) {
  const std::vector<bool> supported = scene.supported_mask();
  double largest = 0;
  for (int v = 0; v < scene.num_vertices(); ++v)
    if (!supported[v]) largest = std::max(largest, std::abs(values(v)));
  return largest;
}

TEST(SceneSelfWeight, ThicknessDoubledIsDensityDoubled) {
  Scene doubled = thick_grid_scene();
  doubled.thickness *= 2;
  Scene denser = thick_grid_scene();
  solve_scene_equilibrium(doubled, "grid.json", with_self_weight(0.4));
  solve_scene_equilibrium(denser, "grid.json", with_self_weight(0.8));
  // 0.4 (2 t) and 0.8 t are the same numbers: the runs are the same.
  EXPECT_EQ(doubled.vertices, denser.vertices);
  EXPECT_EQ(doubled.loads, denser.loads);
  // A uniform thickness T is RHO x T without thickness (RHO the weight per unit area).
  Scene uniform = thick_grid_scene();
  uniform.thickness.setConstant(2);
  Scene none = thick_grid_scene();
  none.thickness.resize(0);
  solve_scene_equilibrium(uniform, "grid.json", with_self_weight(0.4));
  solve_scene_equilibrium(none, "grid.json", with_self_weight(0.8));
  EXPECT_EQ(uniform.vertices, none.vertices);
  EXPECT_EQ(none.report["self_weight"]["thickness"], "none");
  EXPECT_EQ(uniform.report["self_weight"]["thickness"], "per vertex");
  EXPECT_EQ(uniform.report["self_weight"]["thickness_max"], 2.0);
}

// F_i = F0_i + RHO t_i A_i(final surface) at every unsupported vertex, to the
// iteration's tolerance; the heights are in equilibrium with F; and
// self_weight_loads is F - F0.
TEST(SceneSelfWeight, LoadsAreFixedPlusDensityThicknessArea) {
  Scene scene = thick_grid_scene();
  const Eigen::VectorXd fixed = scene.loads;
  solve_scene_equilibrium(scene, "grid.json", with_self_weight(0.8));
  const Eigen::VectorXd areas = vertex_dual_areas(scene.vertices, scene.faces, DualArea::Voronoi, AreaMeasure::Surface);
  const Eigen::VectorXd expected = fixed + 0.8 * scene.thickness.cwiseProduct(areas);
  EXPECT_LE(largest_unsupported(scene, scene.loads - expected), 1e-9 * largest_unsupported(scene, expected));
  EXPECT_LE(scene.report["max_relative_residual"].get<double>(), 1e-10);
  EXPECT_LE((scene.loads - scene.self_weight_loads - fixed).cwiseAbs().maxCoeff(), 1e-15 * scene.loads.maxCoeff());
  // The thickness counts: with t = 1 the loads would be other.
  EXPECT_GT(largest_unsupported(scene, scene.loads - (fixed + 0.8 * areas)), largest_unsupported(scene, fixed));
}

// Run again on its own output (written and read back): the same surface and
// loads to the tolerance, where adding the self-weight again would nearly
// double the loads.
TEST(SceneSelfWeight, ASecondRunOnTheOutputGivesTheSameResult) {
  Scene first = thick_grid_scene();
  solve_scene_equilibrium(first, "grid.json", with_self_weight(0.8));
  Scene second = parse_scene(scene_to_json_text(first), "out.json");
  ASSERT_EQ(second.self_weight_loads.size(), first.num_vertices());
  solve_scene_equilibrium(second, "out.json", with_self_weight(0.8));
  EXPECT_LE((second.vertices.col(2) - first.vertices.col(2)).cwiseAbs().maxCoeff(),
            1e-8 * first.vertices.col(2).maxCoeff());
  EXPECT_LE((second.loads - first.loads).cwiseAbs().maxCoeff(), 1e-8 * first.loads.maxCoeff());
  EXPECT_LE((second.self_weight_loads - first.self_weight_loads).cwiseAbs().maxCoeff(), 1e-8 * first.loads.maxCoeff());
  EXPECT_GT(first.self_weight_loads.maxCoeff(), first.loads.maxCoeff() / 2) << "the self-weight dominates";
}

TEST(SceneSelfWeight, LoadDensityReplacesTheSelfWeightPart) {
  Scene scene = thick_grid_scene();
  solve_scene_equilibrium(scene, "grid.json", with_self_weight(1));
  ASSERT_EQ(scene.self_weight_loads.size(), scene.num_vertices());
  SceneEquilibriumOptions options;
  options.load_density = 1;
  solve_scene_equilibrium(scene, "grid.json", options);
  EXPECT_EQ(scene.self_weight_loads.size(), 0);
  // Without --self-weight the loads, and so their self-weight part, stay.
  solve_scene_equilibrium(scene, "grid.json", with_self_weight(1));
  const Eigen::VectorXd part = scene.self_weight_loads;
  solve_scene_equilibrium(scene, "grid.json");
  EXPECT_EQ(scene.self_weight_loads, part);
}

TEST(SceneSelfWeight, RefusesBadThicknessNamingIt) {
  Scene scene = thick_grid_scene();
  scene.thickness(7) = -0.1;
  try {
    scene_fixed_loads(scene, "grid.json");
    FAIL() << "a negative thickness was accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(error.element(), "thickness[7]");
  }
  scene.thickness.resize(3);
  try {
    scene_fixed_loads(scene, "grid.json");
    FAIL() << "a thickness of 3 entries was accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(error.element(), "thickness");
  }
  // The reader refuses them too, and self_weight_loads without loads.
  Scene written = thick_grid_scene();
  written.thickness(5) = -1;
  try {
    parse_scene(scene_to_json_text(written), "in.json");
    FAIL() << "a negative thickness was read";
  } catch (const InputError& error) {
    EXPECT_EQ(error.element(), "thickness[5]");
  }
  written.thickness.resize(0);
  written.self_weight_loads = Eigen::VectorXd::Zero(written.num_vertices());
  written.loads.resize(0);
  try {
    parse_scene(scene_to_json_text(written), "in.json");
    FAIL() << "self_weight_loads without loads was read";
  } catch (const InputError& error) {
    EXPECT_EQ(error.element(), "self_weight_loads");
  }
}

}  // namespace
}  // namespace voussoir
