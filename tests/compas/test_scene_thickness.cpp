// Where a scene's shell thickness comes from: the blocks' thickness, a
// COMPAS file's per-vertex t or its own default t; compas_tna's placeholder
// t = 1 alone, a t that is no number >= 0, or nothing gives none.

#include "core/compas/scene_thickness.h"

#include <gtest/gtest.h>

namespace voussoir {
namespace {

Scene three_vertices() {
  Scene scene;
  scene.vertices = Eigen::MatrixX3d::Zero(3, 3);
  return scene;
}

CompasDiagramRecord record_with_keys() {
  CompasDiagramRecord record;
  record.vertex_keys = {4, 7, 9};
  record.default_vertex_attributes = {{"t", 1.0}, {"pz", 0.0}};
  return record;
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

TEST(SceneThickness, FromCompasVertexAttributes) {
  Scene scene = three_vertices();
  scene.compas = record_with_keys();
  EXPECT_FALSE(scene_thickness(scene).known());  // t = 1 everywhere: compas_tna's placeholder
  scene.compas->vertex_attributes["7"] = {{"t", 0.3}, {"_rx", 0.0}};
  scene.compas->vertex_attributes["9"] = {{"t", "thick"}};  // not a number: the default
  SceneThickness thickness = scene_thickness(scene);
  ASSERT_TRUE(thickness.known());
  EXPECT_EQ(thickness.source, "COMPAS t");
  EXPECT_EQ(thickness.per_vertex, (Eigen::Vector3d(1.0, 0.3, 1.0)));
  // A default of its own counts for every vertex without a t.
  scene.compas->vertex_attributes.erase("7");
  scene.compas->default_vertex_attributes["t"] = 0.15;
  thickness = scene_thickness(scene);
  ASSERT_TRUE(thickness.known());
  EXPECT_EQ(thickness.per_vertex, Eigen::VectorXd::Constant(3, 0.15));
  scene.compas->vertex_attributes["4"] = {{"t", -1.0}};  // negative: ignored
  EXPECT_EQ(scene_thickness(scene).per_vertex(0), 0.15);
}

}  // namespace
}  // namespace voussoir
