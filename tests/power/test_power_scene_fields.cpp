// core/power/power_scene_fields.h: which vertices a convex `boundary.outer`
// leaves out (from-weights' CGAL path triangulates the hull of all points).

#include <gtest/gtest.h>

#include <vector>

#include "core/power/power_scene_fields.h"

namespace voussoir {
namespace {

// The unit square's corners, its centre, a point on the diagonal 0-2, and
// one outside beyond the side 1-2.
Eigen::MatrixX2d square_points() {
  Eigen::MatrixX2d V(7, 2);
  V << 0, 0, 1, 0, 1, 1, 0, 1, 0.5, 0.5, 0.25, 0.25, 1.5, 0.5;
  return V;
}

TEST(VerticesOutsideConvexLoop, SquareHoldsAllButTheOutsidePointInEitherOrientation) {
  const Eigen::MatrixX2d V = square_points();
  EXPECT_EQ(vertices_outside_convex_loop(V, {0, 1, 2, 3}), std::vector<int>({6}));
  EXPECT_EQ(vertices_outside_convex_loop(V, {3, 2, 1, 0}), std::vector<int>({6}));
}

TEST(VerticesOutsideConvexLoop, PointsOnTheLoopAreInside) {
  const Eigen::MatrixX2d V = square_points();
  // The triangle 0-1-2: vertices 4 and 5 lie on its side 2-0, vertex 3 beyond it.
  EXPECT_EQ(vertices_outside_convex_loop(V, {0, 1, 2}), std::vector<int>({3, 6}));
  EXPECT_EQ(vertices_outside_convex_loop(V, {2, 1, 0}), std::vector<int>({3, 6}));
}

TEST(VerticesOutsideConvexLoop, LoopAroundEveryPointLeavesNoneOut) {
  const Eigen::MatrixX2d V = square_points();
  EXPECT_TRUE(vertices_outside_convex_loop(V, {0, 1, 6, 2, 3}).empty());
  EXPECT_TRUE(loop_is_convex(V, {0, 1, 6, 2, 3}));
}

}  // namespace
}  // namespace voussoir
