// Short edges collapsed (core/remeshing/short_edge_collapse.h) on small
// hand-made graphs: a line split into short pieces between two hexagons
// leaves two quads; a clipped triangle between two pentagons goes and one
// pentagon becomes a quad; a short edge between two quads stays; two
// T-junctions facing each other 0.2 apart merge with their lines moved onto
// the field rather than dragged off it.

#include "core/remeshing/short_edge_collapse.h"
#include "tests/remeshing/plan_graph_builder.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include <map>
#include <string>

namespace voussoir {
namespace {

using test_support::Builder;

ShortEdgeCollapseOptions shorter_than(double length) {
  ShortEdgeCollapseOptions options;
  options.min_length = length;
  return options;
}

using test_support::expect_valid;
using test_support::non_quads;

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

// Two triangles covering [0, 4] x [0, 3].
PlanTriangleMesh rectangle_4x3() {
  PlanTriangleMesh mesh;
  mesh.vertices.resize(4, 2);
  mesh.vertices << 0, 0, 4, 0, 4, 3, 0, 3;
  mesh.triangles.resize(2, 3);
  mesh.triangles << 0, 1, 2, 0, 2, 3;
  return mesh;
}

// Largest angle between an edge and the nearest axis.
double largest_axis_angle_degrees(const PlanGraph& g) {
  double worst = 0;
  for (const auto& e : g.edges) {
    const Eigen::Vector2d d = g.points[e[1]] - g.points[e[0]];
    worst = std::max(worst, std::abs(std::remainder(std::atan2(d.y(), d.x()), M_PI / 2)));
  }
  return worst * 180 / M_PI;
}

TEST(ShortEdgeCollapse, FacingTJunctionsMergeWithTheirLinesMovedOntoTheField) {
  // A 4 x 3 rectangle, lines y = 1, y = 2, x = 1, x = 3 across it; the line
  // x = 1.9 runs up from the bottom and ends on y = 2 at t1, the line x = 2.1
  // runs down from the top and ends on y = 2 at t2: t1 t2 (0.2 long) lies
  // between two pentagons. Merged at its midpoint, the two lines' edges
  // beside it turn 5.7 degrees off the field (the axes).
  Builder b;
  b.point("sw", 0, 0, true), b.point("se", 4, 0, true), b.point("ne", 4, 3, true), b.point("nw", 0, 3, true);
  b.point("b1", 1, 0), b.point("bc", 1.9, 0), b.point("b3", 3, 0), b.point("r1", 4, 1), b.point("r2", 4, 2);
  b.point("t3", 3, 3), b.point("tc", 2.1, 3), b.point("t1'", 1, 3), b.point("l2", 0, 2), b.point("l1", 0, 1);
  b.boundary({"sw", "b1", "bc", "b3", "se", "r1", "r2", "ne", "t3", "tc", "t1'", "nw", "l2", "l1"});
  b.point("a1", 1, 1), b.point("p", 1.9, 1), b.point("c1", 3, 1), b.point("a2", 1, 2), b.point("t1", 1.9, 2);
  b.point("t2", 2.1, 2), b.point("c2", 3, 2);
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"l1", "a1"}, {"a1", "p"}, {"p", "c1"}, {"c1", "r1"}, {"l2", "a2"}, {"a2", "t1"}, {"t1", "t2"},
           {"t2", "c2"}, {"c2", "r2"}, {"b1", "a1"}, {"a1", "a2"}, {"a2", "t1'"}, {"b3", "c1"}, {"c1", "c2"},
           {"c2", "t3"}, {"bc", "p"}, {"p", "t1"}, {"tc", "t2"}})
    b.edge(from, to, -1);
  const PlanarFaces before = trace_planar_faces(b.g);
  ASSERT_EQ(non_quads(before), 2);
  const PlanTriangleMesh mesh = rectangle_4x3();
  const CrossFieldSampler field(mesh, Eigen::VectorXd::Zero(2));
  ShortEdgeCollapseOptions options = shorter_than(0.6);
  options.field = &field;

  options.relax_onto_field = false;
  PlanGraph dragged = b.g;
  const ShortEdgeCollapses refused = collapse_short_edges(dragged, before.faces, options);
  EXPECT_EQ(refused.collapses, 0);
  EXPECT_EQ(refused.refused_off_field, 1);

  options.relax_onto_field = true;
  const ShortEdgeCollapses counts = collapse_short_edges(b.g, before.faces, options);
  const PlanarFaces after = trace_planar_faces(b.g);
  expect_valid(b.g, after);
  EXPECT_EQ(counts.collapses, 1);
  EXPECT_EQ(counts.relaxed, 1);
  EXPECT_EQ(counts.pentagons_made_quads, 2);
  EXPECT_EQ(non_quads(after), 0);
  EXPECT_LE(largest_axis_angle_degrees(b.g), 5.0);
  // Only free vertices moved: every boundary vertex is where it was.
  for (size_t v = 0; v < 14; ++v)
    EXPECT_NE(std::find(b.g.points.begin(), b.g.points.end(), dragged.points[v]), b.g.points.end()) << v;
}

}  // namespace
}  // namespace voussoir
