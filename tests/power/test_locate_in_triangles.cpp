// Point location in a plan triangulation (core/power/locate_in_triangles.h):
// the triangle returned holds the point (smallest barycentric coordinate
// >= -1e-9), a point on an edge or a vertex gets one of the triangles around
// it, and a point in no triangle gets -1.

#include "core/power/locate_in_triangles.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "tests/support/plan_lattice.h"

namespace voussoir {
namespace {

double smallest_barycentric(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F, int f, const Eigen::Vector2d& p) {
  auto cross = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); };
  const Eigen::Vector2d a = V.row(F(f, 0)).transpose(), b = V.row(F(f, 1)).transpose(), c = V.row(F(f, 2)).transpose();
  const double area = cross(b - a, c - a);
  const double la = cross(b - p, c - p) / area, lb = cross(c - p, a - p) / area;
  return std::min({la, lb, 1 - la - lb});
}

// The mesh's vertices followed by `count` query points drawn in [low, high]^2.
Eigen::MatrixX2d with_queries(const Eigen::MatrixX2d& V, int count, double low, double high, std::mt19937& random,
                              std::vector<int>& queries) {
  std::uniform_real_distribution<double> coordinate(low, high);
  Eigen::MatrixX2d all(V.rows() + count, 2);
  all.topRows(V.rows()) = V;
  queries.clear();
  for (int k = 0; k < count; ++k) {
    all.row(V.rows() + k) << coordinate(random), coordinate(random);
    queries.push_back(static_cast<int>(V.rows()) + k);
  }
  return all;
}

TEST(LocateInTriangles, EveryPointInsideIsInTheTriangleReturned) {
  std::mt19937 random(7);
  const test_support::PlanMesh mesh = test_support::square_grid(12, 2.0, 0.3, random);
  std::vector<int> queries;
  const Eigen::MatrixX2d V = with_queries(mesh.V, 500, 0.0, 2.0, random, queries);
  const std::vector<int> found = locate_in_triangles(V, mesh.F, queries);
  ASSERT_EQ(found.size(), queries.size());
  for (size_t k = 0; k < queries.size(); ++k) {
    ASSERT_GE(found[k], 0) << k;
    EXPECT_GE(smallest_barycentric(V, mesh.F, found[k], V.row(queries[k]).transpose()), -1e-9) << k;
  }
}

TEST(LocateInTriangles, VerticesAreInATriangleAroundThem) {
  std::mt19937 random(8);
  const test_support::PlanMesh mesh = test_support::square_grid(6, 1.0, 0.2, random);
  std::vector<int> every(static_cast<size_t>(mesh.V.rows()));
  for (size_t i = 0; i < every.size(); ++i) every[i] = static_cast<int>(i);
  const std::vector<int> found = locate_in_triangles(mesh.V, mesh.F, every);
  for (size_t i = 0; i < every.size(); ++i) {
    ASSERT_GE(found[i], 0) << i;
    const Eigen::Vector3i corners = mesh.F.row(found[i]).transpose();
    EXPECT_TRUE(corners(0) == every[i] || corners(1) == every[i] || corners(2) == every[i]) << i;
  }
}

TEST(LocateInTriangles, PointsOutsideEveryTriangleGetMinusOne) {
  std::mt19937 random(9);
  const test_support::PlanMesh mesh = test_support::square_grid(5, 1.0, 0.0, random);
  Eigen::MatrixX2d V(mesh.V.rows() + 3, 2);
  V.topRows(mesh.V.rows()) = mesh.V;
  V.row(mesh.V.rows()) << 1.5, 0.5;
  V.row(mesh.V.rows() + 1) << -0.1, -0.1;
  V.row(mesh.V.rows() + 2) << 0.5, 1.0 + 1e-6;
  const int n = static_cast<int>(mesh.V.rows());
  EXPECT_EQ(locate_in_triangles(V, mesh.F, {n, n + 1, n + 2}), (std::vector<int>{-1, -1, -1}));
  EXPECT_TRUE(locate_in_triangles(V, mesh.F, {}).empty());
  EXPECT_EQ(locate_in_triangles(V, Eigen::MatrixX3i(0, 3), {0, n}), (std::vector<int>{-1, -1}));
}

}  // namespace
}  // namespace voussoir
