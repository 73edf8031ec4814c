// triangulate_polygon: no zero-area triangle at 180-degree corners, the
// polygon's area and orientation kept, non-convex polygons handled.

#include "core/blocks/polygon_triangulation.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <set>

namespace voussoir {
namespace {

Eigen::Vector3d normal_times_area(const Eigen::MatrixX3d& p, const std::array<int, 3>& t) {
  return 0.5 * (p.row(t[1]) - p.row(t[0])).transpose().cross((p.row(t[2]) - p.row(t[0])).transpose());
}

void expect_area(const Eigen::MatrixX3d& points, const std::vector<int>& polygon, double area) {
  const auto triangles = triangulate_polygon(points, polygon);
  ASSERT_EQ(triangles.size(), polygon.size() - 2);
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  for (const auto& t : triangles) {
    const Eigen::Vector3d n = normal_times_area(points, t);
    EXPECT_GT(n.norm(), 1e-9) << "zero-area triangle " << t[0] << " " << t[1] << " " << t[2];
    EXPECT_GT(n.z(), 0) << "orientation flipped";
    total += n;
  }
  EXPECT_NEAR(total.z(), area, 1e-12);
}

TEST(PolygonTriangulation, StraightCornersNeverMakeZeroAreaTriangles) {
  // A unit square with extra corners on two sides (T-junctions), starting at one of them.
  Eigen::MatrixX3d points(6, 3);
  points << 0.5, 0, 0, 1, 0, 0, 1, 1, 0, 0.5, 1, 0, 0, 1, 0, 0, 0, 0;
  expect_area(points, {0, 1, 2, 3, 4, 5}, 1.0);
  expect_area(points, {5, 0, 1, 2, 3, 4}, 1.0);
}

TEST(PolygonTriangulation, NonConvexAndSlightlyNonPlanar) {
  // An L-shape, lifted a little out of plane at one corner.
  Eigen::MatrixX3d points(6, 3);
  points << 0, 0, 0, 2, 0, 0, 2, 1, 0, 1, 1, 0.01, 1, 2, 0, 0, 2, 0;
  const auto triangles = triangulate_polygon(points, {0, 1, 2, 3, 4, 5});
  ASSERT_EQ(triangles.size(), 4u);
  double area = 0;
  for (const auto& t : triangles) {
    EXPECT_GT(normal_times_area(points, t).z(), 0) << t[0] << " " << t[1] << " " << t[2];
    area += normal_times_area(points, t).z();
  }
  EXPECT_NEAR(area, 3.0, 1e-12);  // the plan area of the L
}

TEST(PolygonTriangulation, TheBestWorstTriangleOfASkewPentagon) {
  // A square's top side bent up at its middle corner 3, which sits a little
  // outside the chord 2-4 in plan and 0.2 above it: the corner is nearly 180
  // degrees in the pentagon's plane. The triangle 2-3-4 would be a sliver
  // there (a fin standing up in 3D); the best worst triangle fans from 3.
  Eigen::MatrixX3d points(5, 3);
  points << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0.5, 1.01, 0.2, 0, 1, 0;
  const auto triangles = triangulate_polygon(points, {0, 1, 2, 3, 4});
  ASSERT_EQ(triangles.size(), 3u);
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  for (const auto& t : triangles) {
    EXPECT_NE(std::set<int>(t.begin(), t.end()), std::set<int>({2, 3, 4}));
    const Eigen::Vector3d n = normal_times_area(points, t);
    EXPECT_GT(n.normalized().z(), 0.9) << t[0] << " " << t[1] << " " << t[2];
    total += n;
  }
  // Any triangulation of the same boundary has its vector area.
  EXPECT_NEAR(total.z(), 1.005, 1e-12);
  // The shape measure: 1 / (6 sqrt 3) for an equilateral triangle, negative reversed.
  const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(0.5, std::sqrt(0.75), 0), z(0, 0, 1);
  EXPECT_NEAR(triangle_shape_in_plane(a, b, c, z), 1 / (6 * std::sqrt(3.0)), 1e-15);
  EXPECT_NEAR(triangle_shape_in_plane(a, c, b, z), -1 / (6 * std::sqrt(3.0)), 1e-15);
}

}  // namespace
}  // namespace voussoir
