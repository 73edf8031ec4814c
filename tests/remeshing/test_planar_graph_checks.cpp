// The exact checks behind Gamma_+: edge pairs that cross, touch or overlap
// (segment_crossings.h) and faces of a planar straight-line graph
// (planar_faces.h), on small graphs whose answers are known.

#include "core/remeshing/planar_faces.h"
#include "core/remeshing/segment_crossings.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace voussoir {
namespace {

using Points = std::vector<Eigen::Vector2d>;
using Edges = std::vector<std::array<int, 2>>;

TEST(SegmentCrossings, CrossingTouchingOverlapAndRepeat) {
  const Points p = {{0, 0}, {2, 0}, {1, -1}, {1, 1}, {1, 0}, {3, 0}, {4, 0}, {0, 1}};
  EXPECT_EQ(crossing_edge_pairs(p, Edges{{0, 1}, {2, 3}}).size(), 1u);  // proper crossing
  EXPECT_EQ(crossing_edge_pairs(p, Edges{{0, 1}, {4, 3}}).size(), 1u);  // T: an end on the other's inside
  EXPECT_EQ(crossing_edge_pairs(p, Edges{{0, 1}, {4, 5}}).size(), 1u);  // collinear overlap
  EXPECT_EQ(crossing_edge_pairs(p, Edges{{0, 1}, {1, 0}}).size(), 1u);  // repeated edge
  EXPECT_EQ(crossing_edge_pairs(p, Edges{{0, 4}, {0, 1}}).size(), 1u);  // overlap from a shared end
  EXPECT_EQ(crossing_edge_pairs(p, Edges{{0, 1}, {1, 5}}).size(), 0u);  // collinear, sharing an end only
  EXPECT_EQ(crossing_edge_pairs(p, Edges{{0, 1}, {5, 6}}).size(), 0u);  // collinear, apart
  EXPECT_EQ(crossing_edge_pairs(p, Edges{{0, 1}, {0, 7}}).size(), 0u);  // sharing an end at an angle
}

TEST(SegmentCrossings, ExactAtTheLastBit) {
  // (1, 1 + 2^-52) lies strictly above the line through (0, 0) and (2, 2): no crossing of the segments
  // (0, 0)-(2, 2) and (1, 1 + eps)-(0, 3); moving the first end down to (1, 1 - eps) makes them cross.
  const double eps = std::ldexp(1.0, -52);
  EXPECT_EQ(crossing_edge_pairs({{0, 0}, {2, 2}, {1, 1 + eps}, {0, 3}}, Edges{{0, 1}, {2, 3}}).size(), 0u);
  EXPECT_EQ(crossing_edge_pairs({{0, 0}, {2, 2}, {1, 1 - eps}, {0, 3}}, Edges{{0, 1}, {2, 3}}).size(), 1u);
  EXPECT_EQ(crossing_edge_pairs({{0, 0}, {2, 2}, {1, 1}, {0, 3}}, Edges{{0, 1}, {2, 3}}).size(), 1u);
}

// A 3 by 3 grid of unit squares with the boundary as a chain (domain on the left of the CCW loop).
PlanGraph grid_graph(int n) {
  PlanGraph g;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) g.points.emplace_back(i, j);
  g.corner.assign(g.points.size(), 0);
  auto id = [&](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      if (i < n) {
        g.edges.push_back({id(i, j), id(i + 1, j)});
        const bool boundary = j == 0 || j == n;
        g.edge_chain.push_back(boundary ? 0 : -1);
        g.edge_side.push_back(j == 0 ? 1 : j == n ? -1 : 0);
      }
      if (j < n) {
        g.edges.push_back({id(i, j), id(i, j + 1)});
        const bool boundary = i == 0 || i == n;
        g.edge_chain.push_back(boundary ? 0 : -1);
        g.edge_side.push_back(i == n ? 1 : i == 0 ? -1 : 0);
      }
    }
  return g;
}

// alive_edges_planar tests the affected edges directly: it must agree with
// crossing_edge_pairs over the alive edges with the affected ones marked, on
// random graphs on a small integer lattice (many collinear overlaps, shared
// ends, repeats and touches), some edges dead.
TEST(SegmentCrossings, AliveEdgesPlanarAgreesWithThePairsOfTheAffectedEdges) {
  std::mt19937 random(3);
  std::uniform_int_distribution<int> coordinate(0, 4), vertex(0, 11), coin(0, 3);
  int planar = 0, not_planar = 0;
  for (int trial = 0; trial < 400; ++trial) {
    Points p;
    for (int v = 0; v < 12; ++v) p.emplace_back(coordinate(random), coordinate(random));
    Edges edges;
    std::vector<char> alive;
    for (int e = 0; e < 8; ++e) edges.push_back({vertex(random), vertex(random)}), alive.push_back(coin(random) > 0);
    std::vector<int> affected;
    Edges kept;
    std::vector<int> index(edges.size(), -1), only;
    for (size_t e = 0; e < edges.size(); ++e)
      if (alive[e]) {
        index[e] = static_cast<int>(kept.size());
        kept.push_back(edges[e]);
        if (coin(random) == 0) affected.push_back(static_cast<int>(e)), only.push_back(index[e]);
      }
    const bool expected = crossing_edge_pairs(p, kept, only).empty();  // none marked: every pair
    ASSERT_EQ(alive_edges_planar(p, edges, alive, affected), expected) << trial;
    (expected ? planar : not_planar) += 1;
  }
  EXPECT_GT(planar, 20);
  EXPECT_GT(not_planar, 20);
}

TEST(PlanarFaces, GridHasItsSquaresAndOneOuterCycle) {
  const PlanGraph g = grid_graph(3);
  const PlanarFaces f = trace_planar_faces(g);
  EXPECT_EQ(f.faces.size(), 9u);
  EXPECT_EQ(f.exterior.size(), 1u);
  EXPECT_EQ(f.exterior[0].size(), 12u);
  EXPECT_EQ(f.components, 1);
  EXPECT_EQ(f.nonpositive_faces, 0);
  EXPECT_EQ(f.nonsimple_faces, 0);
  EXPECT_DOUBLE_EQ(f.smallest_area, 1.0);
  for (const auto& face : f.faces) {
    EXPECT_EQ(face.size(), 4u);
    EXPECT_DOUBLE_EQ(polygon_area(g.points, face), 1.0);
  }
  // Euler characteristic of a disk.
  EXPECT_EQ(static_cast<long>(g.points.size()) - static_cast<long>(g.edges.size()) + static_cast<long>(f.faces.size()), 1);
}

TEST(PlanarFaces, DanglingEdgeMakesANonSimpleFace) {
  PlanGraph g = grid_graph(1);
  g.points.emplace_back(0.5, 0.5);
  g.corner.push_back(0);
  g.edges.push_back({0, 4});
  g.edge_chain.push_back(-1);
  g.edge_side.push_back(0);
  const PlanarFaces f = trace_planar_faces(g);
  ASSERT_EQ(f.faces.size(), 1u);
  EXPECT_EQ(f.faces[0].size(), 6u);  // 0 -> 4 -> 0 visits the corner twice
  EXPECT_EQ(f.nonsimple_faces, 1);
}

}  // namespace
}  // namespace voussoir
