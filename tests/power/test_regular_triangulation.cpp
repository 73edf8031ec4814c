// CGAL's regular triangulation (core/power/regular_triangulation.h) against
// the Sec. 3.2 edge-flip algorithm with hidden-vertex removal
// (core/power/locally_regular_triangulation.h) on random weighted point sets:
// on convex hole-free inputs both are the regular triangulation, so the
// triangle sets and the hidden vertices agree exactly.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <map>
#include <random>
#include <set>

#include "core/power/constrained_delaunay.h"
#include "core/power/hodge_star.h"
#include "core/power/locally_regular_triangulation.h"
#include "core/power/regular_triangulation.h"

namespace voussoir {
namespace {

using TriangleSet = std::set<std::array<int, 3>>;

// Each triangle rotated to start at its smallest index (orientation kept).
TriangleSet canonical(const Eigen::MatrixX3i& F) {
  TriangleSet set;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    std::array<int, 3> t{F(f, 0), F(f, 1), F(f, 2)};
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    set.insert(t);
  }
  return set;
}

struct WeightedPoints {
  Eigen::MatrixX2d V;
  Eigen::VectorXd w;
};

// n points uniform in [0, scale]^2, weights uniform in [0, spread] x spacing^2.
WeightedPoints random_weighted_points(int n, double scale, double spread, std::mt19937& random) {
  std::uniform_real_distribution<double> unit(0, 1);
  WeightedPoints points;
  points.V.resize(n, 2);
  points.w.resize(n);
  const double spacing_squared = scale * scale / n;
  for (int i = 0; i < n; ++i) {
    points.V.row(i) << scale * unit(random), scale * unit(random);
    points.w(i) = spread * spacing_squared * unit(random);
  }
  return points;
}

// Lifted height (|p|^2 - w) / 2 of the triangulation's lower surface at p.
double lifted_surface_height(const WeightedPoints& points, const Eigen::MatrixX3i& F, const Eigen::Vector2d& p,
                             bool& found) {
  auto cross2 = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); };
  found = false;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Vector2d a = points.V.row(F(f, 0)).transpose(), b = points.V.row(F(f, 1)).transpose(),
                          c = points.V.row(F(f, 2)).transpose();
    const double area = cross2(b - a, c - a);
    const double la = cross2(b - p, c - p) / area, lb = cross2(c - p, a - p) / area, lc = 1 - la - lb;
    if (std::min({la, lb, lc}) < -1e-12) continue;
    found = true;
    auto lifted = [&](int i) { return 0.5 * (points.V.row(i).squaredNorm() - points.w(i)); };
    return la * lifted(F(f, 0)) + lb * lifted(F(f, 1)) + lc * lifted(F(f, 2));
  }
  return 0;
}

TEST(RegularTriangulation, FlipAlgorithmEqualsCgalOnRandomWeightedPoints) {
  std::mt19937 random(7);
  int total_hidden = 0, total_flips = 0, cases = 0;
  for (double scale : {1e-3, 1.0, 1e3}) {
    for (double spread : {0.0, 0.5, 3.0}) {
      for (int trial = 0; trial < 12; ++trial) {
        const int n = 20 + 30 * trial;
        const WeightedPoints points = random_weighted_points(n, scale, spread, random);
        const RegularTriangulationResult cgal = regular_triangulation(points.V, points.w);
        ASSERT_TRUE(cgal.success) << cgal.message;
        const ConstrainedDelaunayResult delaunay = constrained_delaunay(points.V, {}, {});
        ASSERT_TRUE(delaunay.success) << delaunay.message;
        EXPECT_TRUE(delaunay.uncovered_vertices.empty());
        const LocallyRegularResult flipped = locally_regular_triangulation(points.V, points.w, delaunay.triangles);
        ASSERT_TRUE(flipped.success) << flipped.message;
        EXPECT_EQ(canonical(flipped.triangles), canonical(cgal.triangles))
            << "scale " << scale << " spread " << spread << " n " << n;
        EXPECT_EQ(flipped.hidden_vertices, cgal.hidden_vertices);
        EXPECT_EQ(flipped.unresolved_non_regular_edges, 0);
        EXPECT_EQ(static_cast<int>(cgal.hidden_vertices.size()), cgal.cgal_hidden_count);
        total_hidden += static_cast<int>(cgal.hidden_vertices.size());
        total_flips += static_cast<int>(flipped.edge_flips);
        ++cases;
      }
    }
  }
  EXPECT_GT(total_hidden, 20) << "the random inputs should exercise hidden-vertex removal";
  EXPECT_GT(total_flips, 100);
  RecordProperty("cases", cases);
}

TEST(RegularTriangulation, FlipsFromAnArbitraryTriangulation) {
  // Jittered grid with random diagonals, zero weights on the boundary (so no
  // boundary point is hidden), random interior weights.
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int trial = 0; trial < 10; ++trial) {
    const int m = 6 + trial;
    WeightedPoints points;
    points.V.resize((m + 1) * (m + 1), 2);
    points.w = Eigen::VectorXd::Zero((m + 1) * (m + 1));
    for (int y = 0; y <= m; ++y)
      for (int x = 0; x <= m; ++x) {
        const bool interior = x > 0 && y > 0 && x < m && y < m;
        const int v = y * (m + 1) + x;
        points.V.row(v) << x + (interior ? 0.6 * (unit(random) - 0.5) : 0), y + (interior ? 0.6 * (unit(random) - 0.5) : 0);
        if (interior) points.w(v) = (trial % 2 ? 0.8 : 0.1) * unit(random);
      }
    Eigen::MatrixX3i F(2 * m * m, 3);
    int f = 0;
    for (int y = 0; y < m; ++y)
      for (int x = 0; x < m; ++x) {
        const int a = y * (m + 1) + x, b = a + 1, c = a + m + 2, d = a + m + 1;
        if (unit(random) < 0.5) { F.row(f++) << a, b, c; F.row(f++) << a, c, d; }
        else { F.row(f++) << a, b, d; F.row(f++) << b, c, d; }
      }
    const LocallyRegularResult flipped = locally_regular_triangulation(points.V, points.w, F);
    ASSERT_TRUE(flipped.success) << flipped.message;
    const RegularTriangulationResult cgal = regular_triangulation(points.V, points.w);
    ASSERT_TRUE(cgal.success);
    EXPECT_EQ(canonical(flipped.triangles), canonical(cgal.triangles)) << "trial " << trial;
    EXPECT_EQ(flipped.hidden_vertices, cgal.hidden_vertices);
  }
}

TEST(RegularTriangulation, HiddenVerticesHaveEmptyCellsAndEveryStarIsNonNegative) {
  std::mt19937 random(3);
  for (int trial = 0; trial < 10; ++trial) {
    const WeightedPoints points = random_weighted_points(150, 1.0, 4.0, random);
    const RegularTriangulationResult cgal = regular_triangulation(points.V, points.w);
    ASSERT_TRUE(cgal.success);
    ASSERT_FALSE(cgal.hidden_vertices.empty());
    // Vertex count: every visible vertex is in a triangle, no hidden one is.
    std::vector<bool> used(static_cast<size_t>(points.V.rows()), false);
    for (Eigen::Index f = 0; f < cgal.triangles.rows(); ++f)
      for (int c = 0; c < 3; ++c) used[static_cast<size_t>(cgal.triangles(f, c))] = true;
    EXPECT_EQ(static_cast<size_t>(std::count(used.begin(), used.end(), false)), cgal.hidden_vertices.size());
    for (int v : cgal.hidden_vertices) {
      EXPECT_FALSE(used[static_cast<size_t>(v)]);
      // A hidden point's lifted point is above the lower hull of the others.
      bool found = false;
      const double surface = lifted_surface_height(points, cgal.triangles, points.V.row(v).transpose(), found);
      ASSERT_TRUE(found);
      EXPECT_GE(0.5 * (points.V.row(v).squaredNorm() - points.w(v)), surface - 1e-12);
    }
    const TriangleEdgeTopology topology = triangle_edge_topology(cgal.triangles, static_cast<int>(points.V.rows()));
    const Eigen::VectorXd star = hodge_star_cotan(points.V, cgal.triangles, points.w, topology);
    for (Eigen::Index e = 0; e < star.size(); ++e)
      if (!topology.is_boundary(e)) EXPECT_GE(star(e), -1e-9) << "edge " << e;
  }
}

TEST(RegularTriangulation, EqualWeightsGiveDelaunayAndShiftInvariance) {
  std::mt19937 random(5);
  const WeightedPoints points = random_weighted_points(300, 1.0, 1.0, random);
  const RegularTriangulationResult base = regular_triangulation(points.V, points.w);
  const RegularTriangulationResult shifted =
      regular_triangulation(points.V, (points.w.array() + 17.0).matrix());
  EXPECT_EQ(canonical(base.triangles), canonical(shifted.triangles));
  EXPECT_EQ(base.hidden_vertices, shifted.hidden_vertices);
  const RegularTriangulationResult delaunay_rt = regular_triangulation(points.V, Eigen::VectorXd::Zero(300));
  const ConstrainedDelaunayResult delaunay = constrained_delaunay(points.V, {}, {});
  EXPECT_EQ(canonical(delaunay_rt.triangles), canonical(delaunay.triangles));
  EXPECT_TRUE(delaunay_rt.hidden_vertices.empty());
}

TEST(RegularTriangulation, TopologyFromCgalEqualsTriangleEdgeTopology) {
  std::mt19937 random(9);
  for (int trial = 0; trial < 10; ++trial) {
    const WeightedPoints points = random_weighted_points(100 + 40 * trial, 1.0, 2.0, random);
    RegularTriangulationOptions options;
    options.build_topology = true;
    const RegularTriangulationResult cgal = regular_triangulation(points.V, points.w, options);
    ASSERT_TRUE(cgal.success) << cgal.message;
    const TriangleEdgeTopology& fast = cgal.topology;
    const TriangleEdgeTopology reference = triangle_edge_topology(cgal.triangles, static_cast<int>(points.V.rows()));
    ASSERT_EQ(fast.edges.rows(), reference.edges.rows());
    // The same numbering, not only the same edges: the output must not depend
    // on CGAL's memory layout.
    EXPECT_EQ(fast.edges, reference.edges);
    EXPECT_EQ(fast.triangle_edges, reference.triangle_edges);
    std::map<std::pair<int, int>, Eigen::Index> row_of;
    for (Eigen::Index e = 0; e < reference.edges.rows(); ++e) row_of[{reference.edges(e, 0), reference.edges(e, 1)}] = e;
    std::vector<int> fast_to_reference(static_cast<size_t>(fast.edges.rows()));
    for (Eigen::Index e = 0; e < fast.edges.rows(); ++e) {
      const auto it = row_of.find({fast.edges(e, 0), fast.edges(e, 1)});
      ASSERT_NE(it, row_of.end());
      fast_to_reference[static_cast<size_t>(e)] = static_cast<int>(it->second);
      EXPECT_EQ(fast.edge_triangles.row(e), reference.edge_triangles.row(it->second));
      EXPECT_EQ(fast.edge_opposite.row(e), reference.edge_opposite.row(it->second));
    }
    for (Eigen::Index f = 0; f < fast.triangle_edges.rows(); ++f)
      for (int c = 0; c < 3; ++c)
        EXPECT_EQ(fast_to_reference[static_cast<size_t>(fast.triangle_edges(f, c))], reference.triangle_edges(f, c));
    // Hidden vertices lie in the triangle CGAL keeps them in.
    ASSERT_EQ(cgal.hidden_containing_triangles.size(), cgal.hidden_vertices.size());
    for (size_t k = 0; k < cgal.hidden_vertices.size(); ++k) {
      const int f = cgal.hidden_containing_triangles[k];
      ASSERT_GE(f, 0);
      const Eigen::Vector2d p = points.V.row(cgal.hidden_vertices[k]).transpose();
      for (int c = 0; c < 3; ++c) {
        const Eigen::Vector2d a = points.V.row(cgal.triangles(f, c)).transpose();
        const Eigen::Vector2d b = points.V.row(cgal.triangles(f, (c + 1) % 3)).transpose();
        EXPECT_GE((b - a).x() * (p - a).y() - (b - a).y() * (p - a).x(), -1e-14);
      }
    }
  }
}

TEST(RegularTriangulation, CollinearInputFails) {
  Eigen::MatrixX2d V(4, 2);
  V << 0, 0, 1, 1, 2, 2, 3, 3;
  const RegularTriangulationResult result = regular_triangulation(V, Eigen::VectorXd::Zero(4));
  EXPECT_FALSE(result.success);
  EXPECT_FALSE(result.message.empty());
}

}  // namespace
}  // namespace voussoir
