// Short edges collapsed (core/remeshing/short_edge_collapse.h) on small
// hand-made graphs: a line split into short pieces between two hexagons
// leaves two quads; a clipped triangle between two pentagons goes and one
// pentagon becomes a quad; a short edge between two quads stays.

#include "core/remeshing/short_edge_collapse.h"
#include "core/remeshing/planar_faces.h"
#include "core/remeshing/segment_crossings.h"

#include <gtest/gtest.h>

#include <map>
#include <string>

namespace voussoir {
namespace {

struct Builder {
  PlanGraph g;
  std::map<std::string, int> at;
  void point(const std::string& name, double x, double y, bool corner = false) {
    at[name] = static_cast<int>(g.points.size());
    g.points.emplace_back(x, y);
    g.corner.push_back(corner);
  }
  void edge(const std::string& a, const std::string& b, int chain) {
    g.edges.push_back({at[a], at[b]});
    g.edge_chain.push_back(chain);
    g.edge_side.push_back(chain >= 0 ? 1 : 0);
  }
  // The boundary as one chain, CCW (domain on the left).
  void boundary(const std::vector<std::string>& loop) {
    for (size_t k = 0; k < loop.size(); ++k) edge(loop[k], loop[(k + 1) % loop.size()], 0);
  }
};

ShortEdgeCollapseOptions shorter_than(double length) {
  ShortEdgeCollapseOptions options;
  options.min_length = length;
  return options;
}

// Planar, every face CCW and simple, V - E + F = 1.
void expect_valid(const PlanGraph& g, const PlanarFaces& faces) {
  EXPECT_TRUE(crossing_edge_pairs(g.points, g.edges).empty());
  EXPECT_EQ(faces.nonpositive_faces, 0);
  EXPECT_EQ(faces.nonsimple_faces, 0);
  EXPECT_EQ(faces.components, 1);
  EXPECT_EQ(static_cast<long>(g.points.size()) - static_cast<long>(g.edges.size()) + static_cast<long>(faces.faces.size()), 1);
}

int non_quads(const PlanarFaces& faces) {
  int count = 0;
  for (const auto& face : faces.faces) count += face.size() != 4;
  return count;
}

TEST(ShortEdgeCollapse, ShortPiecesOfALineBetweenHexagonsLeaveTwoQuads) {
  // A 2 x 1 rectangle cut by the line x = 1, which has vertices at y = 0.45 and 0.55.
  Builder b;
  b.point("sw", 0, 0, true), b.point("se", 2, 0, true), b.point("ne", 2, 1, true), b.point("nw", 0, 1, true);
  b.point("bottom", 1, 0), b.point("top", 1, 1), b.point("p", 1, 0.45), b.point("q", 1, 0.55);
  b.boundary({"sw", "bottom", "se", "ne", "top", "nw"});
  b.edge("bottom", "p", -1), b.edge("p", "q", -1), b.edge("q", "top", -1);
  ASSERT_EQ(non_quads(trace_planar_faces(b.g)), 2);

  const ShortEdgeCollapses counts = collapse_short_edges(b.g, trace_planar_faces(b.g).faces, shorter_than(0.6));
  const PlanarFaces after = trace_planar_faces(b.g);
  expect_valid(b.g, after);
  EXPECT_EQ(counts.collapses, 2);
  EXPECT_EQ(counts.pentagons_made_quads, 2);
  ASSERT_EQ(after.faces.size(), 2u);
  EXPECT_EQ(non_quads(after), 0);
  // The line is one edge between its two boundary vertices, which did not move.
  ASSERT_EQ(b.g.points.size(), 6u);
  for (const Eigen::Vector2d& p : b.g.points) EXPECT_TRUE(p.y() == 0 || p.y() == 1) << p.transpose();
}

TEST(ShortEdgeCollapse, ClippedTriangleGoesAndAPentagonBecomesAQuad) {
  // A 4 x 2 rectangle; the triangle (p1, p2, c), c 0.2 above the bottom,
  // between the pentagons (p0, p1, c, u1, w) and (c, p2, p3, v, u2).
  Builder b;
  b.point("sw", 0, 0, true), b.point("se", 4, 0, true), b.point("ne", 4, 2, true), b.point("nw", 0, 2, true);
  b.point("p0", 0.6, 0), b.point("p1", 1.2, 0), b.point("p2", 2.0, 0), b.point("p3", 2.8, 0), b.point("c", 1.6, 0.2);
  b.point("w", 0.4, 2), b.point("u1", 1.0, 2), b.point("m", 1.6, 2), b.point("u2", 2.2, 2), b.point("v", 3.0, 2);
  b.boundary({"sw", "p0", "p1", "p2", "p3", "se", "ne", "v", "u2", "m", "u1", "w", "nw"});
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"p0", "w"}, {"p1", "c"}, {"p2", "c"}, {"c", "u1"}, {"c", "u2"}, {"p3", "v"}})
    b.edge(from, to, -1);
  const PlanarFaces before = trace_planar_faces(b.g);
  ASSERT_EQ(non_quads(before), 3);

  const ShortEdgeCollapses counts = collapse_short_edges(b.g, before.faces, shorter_than(0.6));
  const PlanarFaces after = trace_planar_faces(b.g);
  expect_valid(b.g, after);
  EXPECT_EQ(counts.collapses, 1);
  EXPECT_EQ(counts.triangles_removed, 1);
  EXPECT_EQ(counts.pentagons_made_quads, 1);
  EXPECT_EQ(after.faces.size(), before.faces.size() - 1);
  EXPECT_EQ(non_quads(after), 1);
  // The crossing went onto a boundary vertex: every vertex is still on the boundary
  // or where it was.
  for (const Eigen::Vector2d& p : b.g.points) EXPECT_TRUE(p.y() == 0 || p.y() == 2 || p.x() == 0 || p.x() == 4);
}

TEST(ShortEdgeCollapse, ShortEdgeBetweenQuadsStays) {
  // A 1 x 0.3 strip cut at x = 0.5: the cut (0.3 long) lies between two quads.
  Builder b;
  b.point("sw", 0, 0, true), b.point("se", 1, 0, true), b.point("ne", 1, 0.3, true), b.point("nw", 0, 0.3, true);
  b.point("bottom", 0.5, 0), b.point("top", 0.5, 0.3);
  b.boundary({"sw", "bottom", "se", "ne", "top", "nw"});
  b.edge("bottom", "top", -1);
  const PlanGraph before = b.g;
  const ShortEdgeCollapses counts = collapse_short_edges(b.g, trace_planar_faces(b.g).faces, shorter_than(0.6));
  EXPECT_EQ(counts.collapses, 0);
  EXPECT_EQ(b.g.edges, before.edges);
  EXPECT_EQ(b.g.points, before.points);
}

}  // namespace
}  // namespace voussoir
