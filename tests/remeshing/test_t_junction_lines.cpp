// Lines continued across T-junctions (core/remeshing/t_junction_lines.h), on
// small hand-made Gamma_+: a line that stops at a crossing is continued to
// the supported boundary or to the T-junction facing it, and every face is
// then a quad; too short an edge, or an end on an open edge, makes no line.

#include "core/remeshing/t_junction_lines.h"
#include "core/remeshing/planar_faces.h"
#include "core/remeshing/segment_crossings.h"

#include <gtest/gtest.h>

#include <map>
#include <utility>

namespace voussoir {
namespace {

// A `width` x 2 rectangle, its boundary chain 0 (CCW, domain on the left),
// full vertical lines at x = 1 .. width - 1, and the horizontal line y = 1
// only from x = 0 to 1 and, when `both_ends`, from x = width - 1 to width:
// a T-junction at (1, 1) and one at (width - 1, 1) facing it.
PlanGraph strip_with_t_junctions(int width, bool both_ends) {
  PlanGraph g;
  std::map<std::pair<int, int>, int> at;
  auto point = [&](int x, int y) {
    const auto key = std::make_pair(x, y);
    if (!at.count(key)) {
      at[key] = static_cast<int>(g.points.size());
      g.points.emplace_back(x, y);
      g.corner.push_back((x == 0 || x == width) && y != 1);
    }
    return at[key];
  };
  auto edge = [&](std::pair<int, int> a, std::pair<int, int> b, int chain) {
    g.edges.push_back({point(a.first, a.second), point(b.first, b.second)});
    g.edge_chain.push_back(chain);
    g.edge_side.push_back(chain >= 0 ? 1 : 0);
  };
  for (int x = 0; x < width; ++x) edge({x, 0}, {x + 1, 0}, 0);
  if (both_ends) edge({width, 0}, {width, 1}, 0), edge({width, 1}, {width, 2}, 0);
  else edge({width, 0}, {width, 2}, 0);
  for (int x = width; x > 0; --x) edge({x, 2}, {x - 1, 2}, 0);
  edge({0, 2}, {0, 1}, 0), edge({0, 1}, {0, 0}, 0);
  for (int x = 1; x < width; ++x) {
    const bool t_junction = x == 1 || (both_ends && x == width - 1);
    if (t_junction) edge({x, 0}, {x, 1}, -1), edge({x, 1}, {x, 2}, -1);
    else edge({x, 0}, {x, 2}, -1);
  }
  edge({0, 1}, {1, 1}, -1);
  if (both_ends) edge({width - 1, 1}, {width, 1}, -1);
  return g;
}

void expect_all_quads(const PlanGraph& g, size_t faces) {
  const PlanarFaces f = trace_planar_faces(g);
  EXPECT_EQ(f.faces.size(), faces);
  for (const auto& face : f.faces) EXPECT_EQ(face.size(), 4u);
  EXPECT_EQ(f.nonpositive_faces, 0);
  EXPECT_EQ(f.components, 1);
  EXPECT_EQ(static_cast<long>(g.points.size()) - static_cast<long>(g.edges.size()) + static_cast<long>(f.faces.size()), 1);
  EXPECT_TRUE(crossing_edge_pairs(g.points, g.edges).empty());
}

// The lines of g, its boundary (chain 0) supported, no edge under 0.4.
TJunctionLines continue_on_supported_boundary(PlanGraph& g) {
  TJunctionOptions options;
  options.min_length = 0.4;
  return continue_t_junction_lines(g, {1}, options);
}

TEST(TJunctionLines, ALineEndingInsideIsContinuedToTheSupportedBoundary) {
  PlanGraph g = strip_with_t_junctions(3, false);
  ASSERT_EQ(trace_planar_faces(g).faces.size(), 4u);  // two quads, the pentagon beyond (1, 1), one quad
  const TJunctionLines lines = continue_on_supported_boundary(g);
  EXPECT_EQ(lines.lines, 1);
  EXPECT_EQ(lines.paired, 0);
  EXPECT_EQ(lines.vertices_added, 2);
  expect_all_quads(g, 6);
  // The new points split their edges where y = 1: at (2, 1) and on the boundary at (3, 1).
  EXPECT_EQ(g.points[g.points.size() - 2], Eigen::Vector2d(2, 1));
  EXPECT_EQ(g.points.back(), Eigen::Vector2d(3, 1));
  int boundary_edges = 0;
  for (size_t e = 0; e < g.edges.size(); ++e) boundary_edges += g.edge_chain[e] == 0;
  EXPECT_EQ(boundary_edges, 10);  // the boundary edge at x = 3 split in two
}

TEST(TJunctionLines, TwoTJunctionsFacingEachOtherArePaired) {
  PlanGraph g = strip_with_t_junctions(4, true);
  ASSERT_EQ(trace_planar_faces(g).faces.size(), 6u);  // quads at both ends, two pentagons between
  const TJunctionLines lines = continue_on_supported_boundary(g);
  EXPECT_EQ(lines.lines, 1);
  EXPECT_EQ(lines.paired, 1);
  EXPECT_EQ(lines.vertices_added, 1);
  expect_all_quads(g, 8);
}

TEST(TJunctionLines, NoLineWhereItWouldEndBadlyOrMakeShortEdges) {
  TJunctionOptions options;
  options.min_length = 0.4;
  PlanGraph open = strip_with_t_junctions(3, false);
  const size_t edges = open.edges.size();
  EXPECT_EQ(continue_t_junction_lines(open, {0}, options).lines, 0);  // the boundary is an open edge
  EXPECT_EQ(open.edges.size(), edges);
  options.min_length = 1.2;  // every split would leave 1
  PlanGraph short_edges = strip_with_t_junctions(4, true);
  EXPECT_EQ(continue_t_junction_lines(short_edges, {1}, options).lines, 0);
  options.min_length = 0.4;
  options.max_faces = 1;  // the facing T-junction is two faces away
  PlanGraph far = strip_with_t_junctions(4, true);
  EXPECT_EQ(continue_t_junction_lines(far, {1}, options).lines, 0);
}

}  // namespace
}  // namespace voussoir
