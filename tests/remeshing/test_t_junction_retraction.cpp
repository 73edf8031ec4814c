// Lines retracted from T-junctions (core/remeshing/t_junction_retraction.h)
// on small hand-made graphs, h = 1: a line between two T-junctions in a
// thin strip goes whole and both pentagons become quads; a line whose last
// edge lies in a strip that narrows is moved back by one crossing, which
// joins the short piece beside it into an edge in range; a line in a strip
// of full width stays.

#include "core/remeshing/t_junction_retraction.h"
#include "tests/remeshing/plan_graph_builder.h"

#include <gtest/gtest.h>

#include <map>
#include <string>

namespace voussoir {
namespace {

// With paths of edges, for lines.
struct PathBuilder : test_support::Builder {
  void path(const std::vector<std::string>& names, int chain) {
    for (size_t k = 0; k + 1 < names.size(); ++k) edge(names[k], names[k + 1], chain);
  }
};

TJunctionRetractionOptions at_h_one() {
  TJunctionRetractionOptions options;
  options.edge_length = 1;
  return options;
}

const std::vector<char> kOpen = {0};  // the boundary chain is an open edge

using test_support::expect_valid;
using test_support::non_quads;

int out_of_range(const PlanGraph& g) {
  int count = 0;
  for (const auto& e : g.edges) {
    const double l = (g.points[e[0]] - g.points[e[1]]).norm();
    count += l < 0.6 || l > 1.5;
  }
  return count;
}

// A 3 x 2 grid of unit cells with a line at y = 1.35 from x = 1 to x = 2.
PathBuilder grid_with_line_between_t_junctions() {
  PathBuilder b;
  for (int x = 0; x <= 3; ++x)
    for (int y = 0; y <= 2; ++y) b.point("p" + std::to_string(x) + std::to_string(y), x, y, (x % 3 == 0) && (y % 2 == 0));
  b.point("s", 1, 1.35), b.point("t", 2, 1.35);
  b.boundary({"p00", "p10", "p20", "p30", "p31", "p32", "p22", "p12", "p02", "p01"});
  b.path({"p10", "p11", "s", "p12"}, -1);
  b.path({"p20", "p21", "t", "p22"}, -1);
  b.path({"p01", "p11", "p21", "p31"}, -1);
  b.edge("s", "t", -1);
  return b;
}

TEST(TJunctionRetraction, ALineBetweenTwoTJunctionsInAThinStripGoesWhole) {
  PathBuilder b = grid_with_line_between_t_junctions();
  ASSERT_EQ(non_quads(trace_planar_faces(b.g)), 2);
  ASSERT_EQ(out_of_range(b.g), 2);  // s and t sit 0.35 above the crossings below them

  const TJunctionRetractions counts = retract_t_junction_lines(b.g, kOpen, at_h_one());
  const PlanarFaces after = trace_planar_faces(b.g);
  expect_valid(b.g, after);
  EXPECT_EQ(counts.retractions, 1);
  EXPECT_EQ(counts.lines_removed, 1);
  EXPECT_EQ(counts.edges_removed, 1);
  EXPECT_EQ(after.faces.size(), 6u);
  EXPECT_EQ(non_quads(after), 0);
  EXPECT_EQ(out_of_range(b.g), 0);
  EXPECT_EQ(b.g.points.size(), 12u);  // s and t dissolved
}

// Columns x = 0..4 under a boundary that drops from y = 2 (x <= 2) to
// y = 1.3 (x >= 3); the line y = 1 runs from the left boundary to its
// T-junction at x = 3, where the piece above it is 0.3 long.
PathBuilder narrowing_strip(double top_right) {
  PathBuilder b;
  b.point("sw", 0, 0, true), b.point("se", 4, 0, true), b.point("ne", 4, top_right, true), b.point("nw", 0, 2, true);
  for (int x = 1; x <= 3; ++x) b.point("b" + std::to_string(x), x, 0), b.point("m" + std::to_string(x), x, 1);
  b.point("t1", 1, 2), b.point("t2", 2, 2, true), b.point("t3", 3, top_right, true), b.point("l", 0, 1);
  b.boundary({"sw", "b1", "b2", "b3", "se", "ne", "t3", "t2", "t1", "nw", "l"});
  for (int x = 1; x <= 3; ++x) {
    const std::string k = std::to_string(x);
    b.path({"b" + k, "m" + k, "t" + k}, -1);
  }
  b.path({"l", "m1", "m2", "m3"}, -1);
  return b;
}

TEST(TJunctionRetraction, ALineEndingInANarrowingStripMovesBackOneCrossing) {
  PathBuilder b = narrowing_strip(1.3);
  const PlanarFaces before = trace_planar_faces(b.g);
  ASSERT_EQ(non_quads(before), 1);
  ASSERT_EQ(out_of_range(b.g), 1);

  const TJunctionRetractions counts = retract_t_junction_lines(b.g, kOpen, at_h_one());
  const PlanarFaces after = trace_planar_faces(b.g);
  expect_valid(b.g, after);
  EXPECT_EQ(counts.retractions, 1);
  EXPECT_EQ(counts.lines_removed, 0);
  EXPECT_EQ(counts.edges_removed, 1);  // not two: at x = 2 the join would be 2 long
  EXPECT_EQ(out_of_range(b.g), 0);
  EXPECT_EQ(non_quads(after), 1);  // the T-junction moved to x = 2
  EXPECT_EQ(after.faces.size(), before.faces.size() - 1);
}

TEST(TJunctionRetraction, ALineInAStripOfFullWidthStays) {
  PathBuilder b = narrowing_strip(2);
  const size_t edges = b.g.edges.size();
  const TJunctionRetractions counts = retract_t_junction_lines(b.g, kOpen, at_h_one());
  EXPECT_EQ(counts.retractions, 0);
  EXPECT_EQ(b.g.edges.size(), edges);
}

}  // namespace
}  // namespace voussoir
