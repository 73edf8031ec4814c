// core/scene_triangles.h: a scene's faces as a triangle matrix and back, and
// the InputError naming the first face that is not a triangle.

#include "core/scene_triangles.h"

#include <gtest/gtest.h>

#include "core/input_error.h"

namespace voussoir {
namespace {

TEST(SceneTriangles, CopiesTrianglesInOrder) {
  Scene scene;
  scene.vertices = Eigen::MatrixX3d::Zero(4, 3);
  scene.faces = {{0, 1, 2}, {0, 2, 3}};
  const Eigen::MatrixX3i triangles = scene_triangles(scene, "s.json", "x needs triangles", "triangulate");
  Eigen::MatrixX3i expected(2, 3);
  expected << 0, 1, 2, 0, 2, 3;
  EXPECT_EQ(triangles, expected);
  EXPECT_TRUE(scene_faces_are_triangles(scene));
}

TEST(SceneTriangles, NamesTheFirstFaceThatIsNotATriangle) {
  Scene scene;
  scene.vertices = Eigen::MatrixX3d::Zero(5, 3);
  scene.faces = {{0, 1, 2}, {0, 2, 3, 4}, {1, 2, 3, 4}};
  EXPECT_FALSE(scene_faces_are_triangles(scene));
  try {
    scene_triangles(scene, "s.json", "x needs triangles", "triangulate");
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(error.source(), "s.json");
    EXPECT_EQ(error.element(), "faces[1]");
    EXPECT_EQ(error.problem(), "has 4 vertices; x needs triangles");
    EXPECT_EQ(error.fix(), "triangulate");
  }
  EXPECT_FALSE(scene_faces_are_triangles(Scene{}));
  EXPECT_EQ(scene_triangles(Scene{}, "s.json", "", "").rows(), 0);
}

TEST(SceneTriangles, SetTrianglesRoundTripsAndReplacesPolygons) {
  Scene scene;
  scene.vertices = Eigen::MatrixX3d::Zero(5, 3);
  scene.faces = {{0, 1, 2, 3}, {1, 2, 3, 4}, {0, 1, 4}};
  Eigen::MatrixX3i triangles(2, 3);
  triangles << 0, 1, 2, 2, 3, 4;
  set_scene_triangles(triangles, scene);
  ASSERT_EQ(scene.faces.size(), 2u);
  EXPECT_EQ(scene.faces[0], (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(scene.faces[1], (std::vector<int>{2, 3, 4}));
  EXPECT_EQ(scene_triangles(scene, "s.json", "", ""), triangles);
  set_scene_triangles(Eigen::MatrixX3i(0, 3), scene);
  EXPECT_TRUE(scene.faces.empty());
}

}  // namespace
}  // namespace voussoir
