// Every Panozzo et al. 2013 Table 1 example through the whole pipeline on a
// force-flow form diagram (Sec. 4-6): Gamma_+ (small, so the test is fast),
// best-fit on it, then staggered blocks 1 % of the plan diagonal thick (as
// scripts/table1.sh). The blocks must pass every closed-block check: closed,
// consistently oriented 2-manifolds of positive volume, no self-intersection,
// interfaces shared exactly, volumes adding up to the shell's within 1 %.
// Db. torus and Jeronimos had no Gamma_+ before the feature detector told
// smooth bends from creases (core/fields/force_flow_constraints.h).

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/bestfit/bestfit.h"
#include "core/bestfit/scene_bestfit.h"
#include "core/blocks/scene_blocks.h"
#include "core/remeshing/scene_form_diagram.h"
#include "core/scene_io.h"
#include "tests/blocks/scene_block_checks.h"

namespace voussoir {
namespace {

class BlocksOnForceFlow : public testing::TestWithParam<const char*> {};

double plan_diagonal(const Scene& scene) {
  const Eigen::Vector2d lo = scene.vertices.leftCols<2>().colwise().minCoeff();
  const Eigen::Vector2d hi = scene.vertices.leftCols<2>().colwise().maxCoeff();
  return (hi - lo).norm();
}

TEST_P(BlocksOnForceFlow, EveryExampleGivesClosedBlocks) {
  const std::string path = std::string(VOUSSOIR_SOURCE_DIR) + "/examples/bestfit/" + GetParam() + ".json";
  Scene scene = read_scene(path);
  SceneFormDiagramOverrides small;
  small.pattern = FormDiagramPattern::ForceFlow;
  small.target_vertices = 200;
  small.samples = 4000;
  const SceneFormDiagramResult diagram = solve_scene_form_diagram(scene, path, small);
  EXPECT_EQ(diagram.quality.crossing_edges, 0);
  EXPECT_GT(diagram.quality.smallest_face_area, 0);
  const BestFitResult fit = solve_scene_bestfit(scene, path);
  ASSERT_TRUE(fit.success) << fit.message;
  EXPECT_TRUE(scene.vertices.allFinite());

  SceneBlocksOptions options;
  options.thickness = 0.01 * plan_diagonal(scene);
  options.block_size = 0;
  const SceneBlocksResult blocks = blocks_scene(scene, options, path);
  test::expect_valid_blocks(blocks, scene);
  EXPECT_GT(blocks.validation.num_blocks, 50);
  EXPECT_EQ(blocks.sliding_chains, 0);  // the staggered pattern leaves no strip that slides off
}

// Stairs (t) at the form diagram's default 500 vertices: the fit folds on the
// steps, where area-weighted vertex normals are up to 102 degrees off a cap
// triangle, so caps offset along them cross at any thickness. With the fold
// normals (core/blocks/fold_vertex_normals.h) the blocks are valid at 1 %.
TEST(BlocksOnForceFlowDefault, StairsStraightFoldsGiveClosedBlocks) {
  const std::string path = std::string(VOUSSOIR_SOURCE_DIR) + "/examples/bestfit/stairs_straight.json";
  Scene scene = read_scene(path);
  SceneFormDiagramOverrides force_flow;
  force_flow.pattern = FormDiagramPattern::ForceFlow;
  solve_scene_form_diagram(scene, path, force_flow);
  const BestFitResult fit = solve_scene_bestfit(scene, path);
  ASSERT_TRUE(fit.success) << fit.message;
  SceneBlocksOptions options;
  options.thickness = 0.01 * plan_diagonal(scene);
  const SceneBlocksResult blocks = blocks_scene(scene, options, path);
  test::expect_valid_blocks(blocks, scene);
  EXPECT_EQ(blocks.sliding_chains, 0);
}

INSTANTIATE_TEST_SUITE_P(Table1, BlocksOnForceFlow,
                         testing::Values("teaser", "stairs_straight", "stairs_smooth", "bumps", "tristar",
                                         "double_torus", "spiral", "jeronimos"),
                         [](const testing::TestParamInfo<const char*>& info) { return std::string(info.param); });

}  // namespace
}  // namespace voussoir
