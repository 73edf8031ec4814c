// Where a scene's shell thickness comes from: the blocks' thickness, a
// COMPAS file's per-vertex t or its own default t; compas_tna's placeholder
// t = 1 alone, a t that is no number >= 0, or nothing gives none.

#include "core/scene_thickness.h"

#include <gtest/gtest.h>

namespace voussoir {
namespace {

Scene three_vertices() {
  Scene scene;
  scene.vertices = Eigen::MatrixX3d::Zero(3, 3);
  return scene;
}

TEST(SceneThickness, FromBlocks) {
  Scene scene = three_vertices();
  EXPECT_FALSE(scene_thickness(scene).known());
  scene.blocks = BlockAssembly();
  scene.blocks->thickness = 0.25;
  const SceneThickness thickness = scene_thickness(scene);
  ASSERT_TRUE(thickness.known());
  EXPECT_EQ(thickness.source, "blocks.thickness");
  EXPECT_EQ(thickness.per_vertex, Eigen::VectorXd::Constant(3, 0.25));
}

TEST(SceneThickness, FromPerVertexThickness) {
  Scene scene = three_vertices();
  scene.thickness = Eigen::Vector3d(1.0, 0.3, 1.0);
  SceneThickness thickness = scene_thickness(scene);
  ASSERT_TRUE(thickness.known());
  EXPECT_EQ(thickness.source, "thickness");
  EXPECT_EQ(thickness.per_vertex, scene.thickness);
  scene.compas = CompasDiagramRecord();
  thickness = scene_thickness(scene);
  ASSERT_TRUE(thickness.known());
  EXPECT_EQ(thickness.source, "COMPAS t");
  // t = 1 everywhere on an imported diagram is compas_tna's placeholder: none.
  scene.thickness = Eigen::VectorXd::Ones(3);
  EXPECT_FALSE(scene_thickness(scene).known());
  scene.compas.reset();
  EXPECT_TRUE(scene_thickness(scene).known());  // a scene's own thickness of 1 is a thickness
  // Blocks take precedence: they were extruded with their own thickness.
  scene.blocks = BlockAssembly();
  scene.blocks->thickness = 0.25;
  EXPECT_EQ(scene_thickness(scene).source, "blocks.thickness");
}

}  // namespace
}  // namespace voussoir
