// The Sec. 3.2 edge-flip algorithm on domains CGAL's regular triangulation
// cannot represent: a domain with holes and a concave boundary, and a plan
// triangulation that overlaps itself (a ramp winding 1.5 times around).
// After flipping every interior Hodge star is >= 0, the boundary is kept,
// and the vertex count matches the hidden vertices.

#include "core/power/locally_regular_triangulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "core/power/constrained_delaunay.h"
#include "core/power/hodge_star.h"
#include "tests/support/random_point.h"

namespace voussoir {
namespace {

std::set<std::pair<int, int>> boundary_edges(const Eigen::MatrixX3i& F, int n) {
  const TriangleEdgeTopology topology = triangle_edge_topology(F, n);
  std::set<std::pair<int, int>> edges;
  for (Eigen::Index e = 0; e < topology.edges.rows(); ++e)
    if (topology.is_boundary(e)) edges.emplace(topology.edges(e, 0), topology.edges(e, 1));
  return edges;
}

void expect_locally_regular(const Eigen::MatrixX2d& V, const Eigen::VectorXd& w, const LocallyRegularResult& result) {
  const int n = static_cast<int>(V.rows());
  const TriangleEdgeTopology topology = triangle_edge_topology(result.triangles, n);
  const Eigen::VectorXd star = hodge_star_cotan(V, result.triangles, w, topology);
  for (Eigen::Index e = 0; e < star.size(); ++e)
    if (!topology.is_boundary(e)) EXPECT_GE(star(e), -1e-9) << "edge " << e;
  std::vector<bool> used(static_cast<size_t>(n), false);
  for (Eigen::Index f = 0; f < result.triangles.rows(); ++f)
    for (int c = 0; c < 3; ++c) used[static_cast<size_t>(result.triangles(f, c))] = true;
  EXPECT_EQ(static_cast<size_t>(std::count(used.begin(), used.end(), false)), result.hidden_vertices.size());
}

// Every non-regular interior edge left has a non-convex quadrilateral whose
// reflex corner is a boundary vertex.
void expect_only_boundary_blocked(const Eigen::MatrixX2d& V, const Eigen::VectorXd& w,
                                  const LocallyRegularResult& result) {
  const int n = static_cast<int>(V.rows());
  const TriangleEdgeTopology topology = triangle_edge_topology(result.triangles, n);
  const Eigen::VectorXd star = hodge_star_cotan(V, result.triangles, w, topology);
  std::vector<bool> on_boundary(static_cast<size_t>(n), false);
  for (Eigen::Index e = 0; e < topology.edges.rows(); ++e)
    if (topology.is_boundary(e)) on_boundary[topology.edges(e, 0)] = on_boundary[topology.edges(e, 1)] = true;
  auto orient = [&](int a, int b, int c) {
    return (V(b, 0) - V(a, 0)) * (V(c, 1) - V(a, 1)) - (V(b, 1) - V(a, 1)) * (V(c, 0) - V(a, 0));
  };
  int count = 0;
  for (Eigen::Index e = 0; e < star.size(); ++e) {
    if (topology.is_boundary(e) || star(e) >= -1e-9) continue;
    ++count;
    const int i = topology.edges(e, 0), j = topology.edges(e, 1);
    const int k = topology.edge_opposite(e, 0), l = topology.edge_opposite(e, 1);
    const double oi = orient(k, l, i), oj = orient(k, l, j);
    EXPECT_GE(oi * oj, 0.0) << "a convex non-regular quad was left unflipped at edge " << e;
    const int reflex = std::abs(oi) < std::abs(oj) ? i : j;
    EXPECT_TRUE(on_boundary[static_cast<size_t>(reflex)]) << "interior reflex vertex " << reflex << " not removed";
  }
  EXPECT_EQ(count, result.unresolved_non_regular_edges);
}

TEST(LocallyRegularTriangulation, DomainWithHolesAndConcaveBoundary) {
  std::mt19937 random(17);
  std::uniform_real_distribution<double> unit(0, 1);
  int removed = 0, unresolved = 0;
  for (int trial = 0; trial < 12; ++trial) {
    // A U-shaped outer boundary ([0,3]x[0,2] minus [1,2]x[1,2]) with a square hole.
    std::vector<Eigen::Vector2d> points;
    std::vector<int> outer, hole;
    const std::vector<Eigen::Vector2d> corners = {{0, 0}, {3, 0}, {3, 2}, {2, 2}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
    for (size_t c = 0; c < corners.size(); ++c)
      for (int s = 0; s < 4; ++s) {
        outer.push_back(static_cast<int>(points.size()));
        points.push_back(corners[c] + (corners[(c + 1) % corners.size()] - corners[c]) * s / 4.0);
      }
    for (const Eigen::Vector2d& p : std::vector<Eigen::Vector2d>{{0.3, 0.3}, {0.3, 0.7}, {0.7, 0.7}, {0.7, 0.3}}) {
      hole.push_back(static_cast<int>(points.size()));
      points.push_back(p);
    }
    while (points.size() < 150) {
      const Eigen::Vector2d p = test_support::random_point(unit, random).cwiseProduct(Eigen::Vector2d(3, 2));
      const bool in_notch = p.x() > 0.95 && p.x() < 2.05 && p.y() > 0.95;
      const bool in_hole = p.x() > 0.25 && p.x() < 0.75 && p.y() > 0.25 && p.y() < 0.75;
      const bool near_edge = p.x() < 0.05 || p.x() > 2.95 || p.y() < 0.05 || p.y() > 1.95;
      if (!in_notch && !in_hole && !near_edge) points.push_back(p);
    }
    Eigen::MatrixX2d V(static_cast<Eigen::Index>(points.size()), 2);
    for (size_t i = 0; i < points.size(); ++i) V.row(static_cast<Eigen::Index>(i)) = points[i].transpose();
    Eigen::VectorXd w = Eigen::VectorXd::Zero(V.rows());
    for (Eigen::Index i = 36; i < V.rows(); ++i) w(i) = (trial % 3) * 0.02 * unit(random);
    const ConstrainedDelaunayResult delaunay = constrained_delaunay(V, outer, {hole});
    ASSERT_TRUE(delaunay.success) << delaunay.message;
    const int n = static_cast<int>(V.rows());
    const LocallyRegularResult result = locally_regular_triangulation(V, w, delaunay.triangles);
    ASSERT_TRUE(result.success) << result.message;
    EXPECT_EQ(boundary_edges(result.triangles, n), boundary_edges(delaunay.triangles, n));
    // Steps 1-3 end when every non-regular edge left has a reflex corner on
    // the boundary, which may not be removed: with weights this large near a
    // concave corner no locally regular triangulation keeps the boundary.
    expect_only_boundary_blocked(V, w, result);
    unresolved += result.unresolved_non_regular_edges;
    if (trial % 3 == 0) {
      EXPECT_EQ(result.unresolved_non_regular_edges, 0);  // zero weights: constrained Delaunay is locally regular
      expect_locally_regular(V, w, result);
    }
    removed += static_cast<int>(result.removed_vertices.size());
    for (int v : result.removed_vertices) EXPECT_GE(v, 36);  // never a boundary vertex
  }
  EXPECT_GT(removed, 0) << "the larger weights should hide some vertices";
  RecordProperty("unresolved", unresolved);
}

TEST(LocallyRegularTriangulation, OverlappingRamp) {
  // Grid in (angle, radius) over 1.5 turns mapped to the plane: the plan
  // triangulation covers part of the annulus twice (not a height field in plan).
  std::mt19937 random(23);
  std::uniform_real_distribution<double> unit(0, 1);
  const int turns_steps = 60, radial_steps = 4;
  const int n = (turns_steps + 1) * (radial_steps + 1);
  Eigen::MatrixX2d V(n, 2);
  Eigen::VectorXd w = Eigen::VectorXd::Zero(n);
  auto index = [&](int a, int r) { return a * (radial_steps + 1) + r; };
  for (int a = 0; a <= turns_steps; ++a)
    for (int r = 0; r <= radial_steps; ++r) {
      const bool interior = a > 0 && a < turns_steps && r > 0 && r < radial_steps;
      const double angle = 3 * M_PI * (a + (interior ? 0.3 * (unit(random) - 0.5) : 0)) / turns_steps;
      const double radius = 1 + 0.15 * angle / M_PI + 0.5 * (r + (interior ? 0.3 * (unit(random) - 0.5) : 0)) / radial_steps;
      V.row(index(a, r)) << radius * std::cos(angle), radius * std::sin(angle);
      if (interior) w(index(a, r)) = 0.003 * unit(random);
    }
  Eigen::MatrixX3i F(2 * turns_steps * radial_steps, 3);
  int f = 0;
  for (int a = 0; a < turns_steps; ++a)
    for (int r = 0; r < radial_steps; ++r) {
      // (angle, radius) -> plane reverses orientation relative to (a, r) axes: list CCW in plan.
      const int p = index(a, r), q = index(a + 1, r), s = index(a + 1, r + 1), t = index(a, r + 1);
      F.row(f++) << p, t, s;
      F.row(f++) << p, s, q;
    }
  // Make sure the initial triangles are CCW in plan.
  for (Eigen::Index k = 0; k < F.rows(); ++k) {
    const Eigen::Vector2d a = V.row(F(k, 0)).transpose(), b = V.row(F(k, 1)).transpose(), c = V.row(F(k, 2)).transpose();
    if ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x() < 0) std::swap(F(k, 1), F(k, 2));
  }
  const LocallyRegularResult result = locally_regular_triangulation(V, w, F);
  ASSERT_TRUE(result.success) << result.message;
  EXPECT_GT(result.edge_flips, 0);
  EXPECT_EQ(result.unresolved_non_regular_edges, 0);
  expect_locally_regular(V, w, result);
  EXPECT_EQ(boundary_edges(result.triangles, n), boundary_edges(F, n));
}

TEST(LocallyRegularTriangulation, ConstrainedDelaunayCoversTheDomain) {
  // Square with a square hole: the triangles' area is the domain's area,
  // a point inside the hole is left uncovered, crossing loops fail.
  Eigen::MatrixX2d V(9, 2);
  V << 0, 0, 4, 0, 4, 4, 0, 4, 1, 1, 1, 3, 3, 3, 3, 1, 2, 2;
  const ConstrainedDelaunayResult result = constrained_delaunay(V, {0, 1, 2, 3}, {{4, 5, 6, 7}});
  ASSERT_TRUE(result.success);
  double area = 0;
  for (Eigen::Index f = 0; f < result.triangles.rows(); ++f) {
    const Eigen::Vector2d a = V.row(result.triangles(f, 0)).transpose(), b = V.row(result.triangles(f, 1)).transpose(),
                          c = V.row(result.triangles(f, 2)).transpose();
    const double signed_area = 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
    EXPECT_GT(signed_area, 0);
    area += signed_area;
  }
  EXPECT_NEAR(area, 16 - 4, 1e-12);
  EXPECT_EQ(result.uncovered_vertices, std::vector<int>{8});
  Eigen::MatrixX2d crossing(4, 2);
  crossing << 0, 0, 2, 2, 2, 0, 0, 2;  // a bow tie
  EXPECT_FALSE(constrained_delaunay(crossing, {0, 1, 2, 3}, {}).success);
}

}  // namespace
}  // namespace voussoir
