// The initial plan triangulation of Liu et al. 2013 Sec. 3.4 step 1
// (core/power/constrained_delaunay.h): triangles are counter-clockwise and
// tile the domain exactly (their areas sum to the outer boundary's minus the
// holes'), every edge that is not a constraint is locally Delaunay, points
// in holes, outside the boundary or repeated are reported as uncovered, and
// collinear points or crossing constraints fail with a message.

#include "core/power/constrained_delaunay.h"
#include "tests/support/random_point.h"

#include <Eigen/LU>
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <set>
#include <utility>

namespace voussoir {
namespace {

double signed_area(const Eigen::MatrixX2d& V, int a, int b, int c) {
  const Eigen::Vector2d u = V.row(b) - V.row(a), v = V.row(c) - V.row(a);
  return 0.5 * (u.x() * v.y() - u.y() * v.x());
}

double total_area(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F) {
  double area = 0;
  for (Eigen::Index f = 0; f < F.rows(); ++f) area += signed_area(V, F(f, 0), F(f, 1), F(f, 2));
  return area;
}

// > 0 when d is strictly inside the circumcircle of the CCW triangle (a, b, c).
double in_circle(const Eigen::MatrixX2d& V, int a, int b, int c, int d) {
  Eigen::Matrix3d m;
  for (int k = 0; k < 3; ++k) {
    const int v = k == 0 ? a : k == 1 ? b : c;
    const double x = V(v, 0) - V(d, 0), y = V(v, 1) - V(d, 1);
    m.row(k) << x, y, x * x + y * y;
  }
  return m.determinant();
}

// Every edge shared by two triangles and not on a constraint loop has its
// opposite vertices outside (or on) the other triangle's circumcircle.
void expect_locally_delaunay(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F,
                             const std::set<std::pair<int, int>>& constraints) {
  std::map<std::pair<int, int>, std::pair<int, int>> opposite;  // directed edge -> (triangle, opposite corner)
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int c = 0; c < 3; ++c) opposite[{F(f, (c + 1) % 3), F(f, (c + 2) % 3)}] = {static_cast<int>(f), F(f, c)};
  int checked = 0;
  for (const auto& [edge, left] : opposite) {
    const auto right = opposite.find({edge.second, edge.first});
    if (right == opposite.end() || constraints.count({std::min(edge.first, edge.second), std::max(edge.first, edge.second)}))
      continue;
    const int f = left.first;
    const double scale = std::pow((V.row(edge.first) - V.row(edge.second)).squaredNorm(), 2);
    EXPECT_LE(in_circle(V, F(f, 0), F(f, 1), F(f, 2), right->second.second), 1e-12 * scale)
        << "edge " << edge.first << "-" << edge.second;
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

std::set<std::pair<int, int>> loop_edges(const std::vector<std::vector<int>>& loops) {
  std::set<std::pair<int, int>> edges;
  for (const auto& loop : loops)
    for (size_t k = 0; k < loop.size(); ++k) {
      const int a = loop[k], b = loop[(k + 1) % loop.size()];
      edges.insert({std::min(a, b), std::max(a, b)});
    }
  return edges;
}

// The corners and side points of [0, 1]^2 (counter-clockwise, `per_side` a
// side) followed by `interior` random points inside.
Eigen::MatrixX2d square_with_points(int per_side, int interior, std::mt19937& random, std::vector<int>& outer) {
  std::uniform_real_distribution<double> unit(0.02, 0.98);
  std::vector<Eigen::Vector2d> points;
  const Eigen::Vector2d corners[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (int side = 0; side < 4; ++side)
    for (int k = 0; k < per_side; ++k)
      points.push_back(corners[side] + (corners[(side + 1) % 4] - corners[side]) * k / per_side);
  outer.clear();
  for (size_t i = 0; i < points.size(); ++i) outer.push_back(static_cast<int>(i));
  for (int k = 0; k < interior; ++k) points.push_back(test_support::random_point(unit, random));
  Eigen::MatrixX2d V(static_cast<Eigen::Index>(points.size()), 2);
  for (size_t i = 0; i < points.size(); ++i) V.row(static_cast<Eigen::Index>(i)) = points[i].transpose();
  return V;
}

TEST(ConstrainedDelaunay, TilesTheSquareWithDelaunayCounterClockwiseTriangles) {
  std::mt19937 random(3);
  std::vector<int> outer;
  const Eigen::MatrixX2d V = square_with_points(6, 80, random, outer);
  const ConstrainedDelaunayResult result = constrained_delaunay(V, outer, {});
  ASSERT_TRUE(result.success) << result.message;
  EXPECT_TRUE(result.uncovered_vertices.empty());
  for (Eigen::Index f = 0; f < result.triangles.rows(); ++f)
    EXPECT_GT(signed_area(V, result.triangles(f, 0), result.triangles(f, 1), result.triangles(f, 2)), 0) << f;
  EXPECT_NEAR(total_area(V, result.triangles), 1.0, 1e-12);
  // Euler for a disk with B boundary vertices: F = 2 V - B - 2.
  EXPECT_EQ(result.triangles.rows(), 2 * V.rows() - static_cast<Eigen::Index>(outer.size()) - 2);
  expect_locally_delaunay(V, result.triangles, loop_edges({outer}));
}

TEST(ConstrainedDelaunay, EitherOrientationOfTheOuterLoopGivesTheSameTriangles) {
  std::mt19937 random(4);
  std::vector<int> outer;
  const Eigen::MatrixX2d V = square_with_points(4, 30, random, outer);
  const ConstrainedDelaunayResult forward = constrained_delaunay(V, outer, {});
  const ConstrainedDelaunayResult backward = constrained_delaunay(V, std::vector<int>(outer.rbegin(), outer.rend()), {});
  ASSERT_TRUE(forward.success && backward.success);
  EXPECT_EQ(forward.triangles, backward.triangles);
}

TEST(ConstrainedDelaunay, HoleAndPointsOutsideAreUncovered) {
  std::mt19937 random(5);
  std::vector<int> outer;
  Eigen::MatrixX2d V = square_with_points(8, 0, random, outer);
  // A square hole [0.4, 0.6]^2 with one point inside it, and one point outside the outer square.
  const int first = static_cast<int>(V.rows());
  V.conservativeResize(first + 6, 2);
  V.row(first + 0) << 0.4, 0.4;
  V.row(first + 1) << 0.6, 0.4;
  V.row(first + 2) << 0.6, 0.6;
  V.row(first + 3) << 0.4, 0.6;
  V.row(first + 4) << 0.5, 0.5;
  V.row(first + 5) << 1.5, 0.5;
  const std::vector<int> hole = {first + 3, first + 2, first + 1, first};  // clockwise, as a hole often is
  const ConstrainedDelaunayResult result = constrained_delaunay(V, outer, {hole});
  ASSERT_TRUE(result.success) << result.message;
  EXPECT_EQ(result.uncovered_vertices, (std::vector<int>{first + 4, first + 5}));
  EXPECT_NEAR(total_area(V, result.triangles), 1.0 - 0.04, 1e-12);
  for (Eigen::Index f = 0; f < result.triangles.rows(); ++f) {
    const Eigen::Vector2d centroid =
        (V.row(result.triangles(f, 0)) + V.row(result.triangles(f, 1)) + V.row(result.triangles(f, 2))).transpose() / 3;
    EXPECT_FALSE(centroid.x() > 0.4 && centroid.x() < 0.6 && centroid.y() > 0.4 && centroid.y() < 0.6) << f;
  }
  expect_locally_delaunay(V, result.triangles, loop_edges({outer, hole}));
}

TEST(ConstrainedDelaunay, WithoutOuterLoopTheConvexHullIsTriangulated) {
  // A regular hexagon and its centre: six triangles covering the hexagon.
  Eigen::MatrixX2d V(7, 2);
  for (int k = 0; k < 6; ++k) V.row(k) << std::cos(k * M_PI / 3), std::sin(k * M_PI / 3);
  V.row(6) << 0, 0;
  const ConstrainedDelaunayResult result = constrained_delaunay(V, {}, {});
  ASSERT_TRUE(result.success) << result.message;
  EXPECT_EQ(result.triangles.rows(), 6);
  EXPECT_NEAR(total_area(V, result.triangles), 1.5 * std::sqrt(3.0), 1e-12);
  EXPECT_TRUE(result.uncovered_vertices.empty());
}

TEST(ConstrainedDelaunay, RepeatedPointIsUncovered) {
  Eigen::MatrixX2d V(5, 2);
  V << 0, 0, 1, 0, 1, 1, 0, 1, 1, 0;
  const ConstrainedDelaunayResult result = constrained_delaunay(V, {0, 1, 2, 3}, {});
  ASSERT_TRUE(result.success) << result.message;
  EXPECT_EQ(result.triangles.rows(), 2);
  ASSERT_EQ(result.uncovered_vertices.size(), 1u);
  EXPECT_TRUE(result.uncovered_vertices[0] == 1 || result.uncovered_vertices[0] == 4);
}

TEST(ConstrainedDelaunay, CollinearPointsAndCrossingConstraintsFail) {
  Eigen::MatrixX2d line(4, 2);
  line << 0, 0, 1, 1, 2, 2, 3, 3;
  const ConstrainedDelaunayResult collinear = constrained_delaunay(line, {}, {});
  EXPECT_FALSE(collinear.success);
  EXPECT_NE(collinear.message.find("collinear"), std::string::npos) << collinear.message;
  EXPECT_EQ(collinear.triangles.rows(), 0);

  Eigen::MatrixX2d square(4, 2);
  square << 0, 0, 1, 0, 1, 1, 0, 1;
  const ConstrainedDelaunayResult bow_tie = constrained_delaunay(square, {0, 2, 1, 3}, {});
  EXPECT_FALSE(bow_tie.success);
  EXPECT_NE(bow_tie.message.find("cross"), std::string::npos) << bow_tie.message;
}

}  // namespace
}  // namespace voussoir
