// Crossings snapped onto straight supported boundaries
// (core/remeshing/boundary_snapping.h): on a small hand-made Gamma_+ with a
// clipped triangle between two pentagons, the snap leaves only quads; it is
// not made when the crossing is too far, or the boundary bends at p1.

#include "core/remeshing/boundary_snapping.h"
#include "core/remeshing/planar_faces.h"
#include "core/remeshing/segment_crossings.h"

#include <gtest/gtest.h>

#include <map>
#include <string>

namespace voussoir {
namespace {

// A 4 x 2 rectangle, its boundary one supported chain (CCW, domain on the
// left). Inside: the triangle T = (p1, p2, c) with c 0.2 above the bottom,
// between the pentagons X = (p0, p1, c, u1, w) and Y = (c, p2, p3, v, u2),
// and three quads.
PlanGraph clipped_triangle(double p0_height = 0) {
  PlanGraph g;
  std::map<std::string, int> at;
  auto point = [&](const std::string& name, double x, double y, bool corner = false) {
    at[name] = static_cast<int>(g.points.size());
    g.points.emplace_back(x, y);
    g.corner.push_back(corner);
  };
  point("sw", 0, 0, true), point("se", 4, 0, true), point("ne", 4, 2, true), point("nw", 0, 2, true);
  point("p0", 0.6, p0_height), point("p1", 1.2, 0), point("p2", 2.0, 0), point("p3", 2.8, 0), point("c", 1.6, 0.2);
  point("w", 0.4, 2), point("u1", 1.0, 2), point("m", 1.6, 2), point("u2", 2.2, 2), point("v", 3.0, 2);
  auto edge = [&](const std::string& a, const std::string& b, int chain) {
    g.edges.push_back({at[a], at[b]});
    g.edge_chain.push_back(chain);
    g.edge_side.push_back(chain >= 0 ? 1 : 0);
  };
  const char* boundary[] = {"sw", "p0", "p1", "p2", "p3", "se", "ne", "v", "u2", "m", "u1", "w", "nw"};
  for (int k = 0; k < 13; ++k) edge(boundary[k], boundary[(k + 1) % 13], 0);
  for (const auto& [a, b] : std::vector<std::pair<std::string, std::string>>{
           {"p0", "w"}, {"p1", "c"}, {"p2", "c"}, {"c", "u1"}, {"c", "u2"}, {"p3", "v"}})
    edge(a, b, -1);
  return g;
}

BoundarySnapOptions within(double distance) {
  BoundarySnapOptions options;
  options.max_distance = distance;
  return options;
}

TEST(BoundarySnapping, ClippedTriangleBetweenPentagonsLeavesOnlyQuads) {
  PlanGraph g = clipped_triangle();
  const PlanarFaces before = trace_planar_faces(g);
  ASSERT_EQ(before.faces.size(), 6u);
  ASSERT_EQ(g.points.size() - g.edges.size() + before.faces.size(), 1u);

  EXPECT_EQ(snap_boundary_crossings(g, {1}, within(0.5)), 1);
  const PlanarFaces after = trace_planar_faces(g);
  EXPECT_EQ(after.faces.size(), 5u);
  for (const auto& face : after.faces) EXPECT_EQ(face.size(), 4u);
  EXPECT_EQ(after.nonpositive_faces, 0);
  EXPECT_EQ(after.components, 1);
  EXPECT_EQ(g.points.size(), 12u);  // p1 and p2 are gone
  EXPECT_EQ(static_cast<long>(g.points.size()) - static_cast<long>(g.edges.size()) +
                static_cast<long>(after.faces.size()),
            1);
  EXPECT_TRUE(crossing_edge_pairs(g.points, g.edges).empty());
  // c lies exactly on the boundary, below where it was, and its boundary edges are chain edges.
  int c = -1;
  for (size_t v = 0; v < g.points.size(); ++v)
    if (g.points[v] == Eigen::Vector2d(1.6, 0)) c = static_cast<int>(v);
  ASSERT_GE(c, 0);
  int chain_edges = 0, interior_edges = 0;
  for (size_t e = 0; e < g.edges.size(); ++e)
    if (g.edges[e][0] == c || g.edges[e][1] == c) (g.edge_chain[e] == 0 ? chain_edges : interior_edges)++;
  EXPECT_EQ(chain_edges, 2);
  EXPECT_EQ(interior_edges, 2);
}

TEST(BoundarySnapping, NoSnapBeyondTheDistanceOnABendOrOffSupportedChains) {
  PlanGraph far = clipped_triangle();
  EXPECT_EQ(snap_boundary_crossings(far, {1}, within(0.1)), 0);  // c is 0.2 from the boundary
  EXPECT_EQ(far.points.size(), 14u);

  PlanGraph bent = clipped_triangle(0.05);  // the boundary turns at p1
  EXPECT_EQ(snap_boundary_crossings(bent, {1}, within(0.5)), 0);

  PlanGraph open = clipped_triangle();
  EXPECT_EQ(snap_boundary_crossings(open, {0}, within(0.5)), 0);  // an open edge: the chain is exact, not moved
}

}  // namespace
}  // namespace voussoir
