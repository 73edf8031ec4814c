// Boundary conditions (Liu et al. 2013 Sec. 3.4, Fig. 4): classification on
// a concave L-shaped domain and on a domain with a hole, segment tuples, the
// shared offset at a supported vertex, the unsupported-convex error, and the
// dual edges of open boundary edges ending at (a_k, b_k).

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "core/input_error.h"
#include "core/power/boundary_conditions.h"
#include "core/power/constrained_delaunay.h"
#include "core/power/hodge_star.h"
#include "core/power/power_diagram.h"

namespace voussoir {
namespace {

struct MeshedDomain {
  Eigen::MatrixX2d V;
  std::vector<int> outer;
  std::vector<std::vector<int>> holes;
  Eigen::MatrixX3i F;
};

// L-shape: [0,2]^2 minus [1,2]^2, boundary points every 0.5, interior grid points.
MeshedDomain l_shape() {
  MeshedDomain d;
  std::vector<Eigen::Vector2d> points;
  const std::vector<Eigen::Vector2d> corners = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  for (size_t c = 0; c < corners.size(); ++c) {
    const Eigen::Vector2d a = corners[c], b = corners[(c + 1) % corners.size()];
    const int steps = static_cast<int>(std::round((b - a).norm() / 0.5));
    for (int s = 0; s < steps; ++s) {
      d.outer.push_back(static_cast<int>(points.size()));
      points.push_back(a + (b - a) * s / steps);
    }
  }
  for (double x = 0.25; x < 2; x += 0.5)
    for (double y = 0.25; y < 2; y += 0.5)
      if (x < 1 || y < 1) points.emplace_back(x + 0.01 * y, y);
  d.V.resize(static_cast<Eigen::Index>(points.size()), 2);
  for (size_t i = 0; i < points.size(); ++i) d.V.row(static_cast<Eigen::Index>(i)) = points[i].transpose();
  const ConstrainedDelaunayResult cdt = constrained_delaunay(d.V, d.outer, {});
  EXPECT_TRUE(cdt.success);
  EXPECT_TRUE(cdt.uncovered_vertices.empty());
  d.F = cdt.triangles;
  return d;
}

// Square [0,3]^2 with a regular 16-gon hole of radius 0.6 at (1.5, 1.5),
// listed clockwise (every hole vertex is concave).
MeshedDomain square_with_hole() {
  MeshedDomain d;
  std::vector<Eigen::Vector2d> points;
  auto add_loop = [&](const std::vector<Eigen::Vector2d>& corners, int per_side, std::vector<int>& loop) {
    for (size_t c = 0; c < corners.size(); ++c)
      for (int s = 0; s < per_side; ++s) {
        loop.push_back(static_cast<int>(points.size()));
        points.push_back(corners[c] + (corners[(c + 1) % corners.size()] - corners[c]) * s / per_side);
      }
  };
  add_loop({{0, 0}, {3, 0}, {3, 3}, {0, 3}}, 6, d.outer);
  d.holes.emplace_back();
  for (int k = 0; k < 16; ++k) {
    const double angle = -2 * M_PI * k / 16;
    d.holes[0].push_back(static_cast<int>(points.size()));
    points.emplace_back(1.5 + 0.6 * std::cos(angle), 1.5 + 0.6 * std::sin(angle));
  }
  for (double x = 0.25; x < 3; x += 0.5)
    for (double y = 0.25; y < 3; y += 0.5)
      if (std::hypot(x - 1.5, y - 1.5) > 0.75) points.emplace_back(x, y + 0.01 * x);
  d.V.resize(static_cast<Eigen::Index>(points.size()), 2);
  for (size_t i = 0; i < points.size(); ++i) d.V.row(static_cast<Eigen::Index>(i)) = points[i].transpose();
  const ConstrainedDelaunayResult cdt = constrained_delaunay(d.V, d.outer, d.holes);
  EXPECT_TRUE(cdt.success);
  d.F = cdt.triangles;
  return d;
}

std::vector<bool> mask(int n, const std::vector<int>& supported) {
  std::vector<bool> flags(static_cast<size_t>(n), false);
  for (int v : supported) flags[static_cast<size_t>(v)] = true;
  return flags;
}

TEST(BoundaryConditions, LShapeClassificationAndSegment) {
  const MeshedDomain d = l_shape();
  const int n = static_cast<int>(d.V.rows());
  const TriangleEdgeTopology topology = triangle_edge_topology(d.F, n);
  const int reflex = d.outer[static_cast<size_t>(8)];  // corner (1, 1): 4 + 2 + 2 boundary points before it
  ASSERT_NEAR(d.V(reflex, 0), 1.0, 1e-15);
  ASSERT_NEAR(d.V(reflex, 1), 1.0, 1e-15);
  std::vector<int> supports;
  for (int v : d.outer)
    if (v != reflex) supports.push_back(v);
  Eigen::VectorXd w = Eigen::VectorXd::Zero(n);
  w(reflex) = 0.03;
  const BoundaryConditions conditions = boundary_conditions(d.V, w, topology, mask(n, supports), "L");
  ASSERT_EQ(conditions.loops.size(), 1u);
  EXPECT_TRUE(conditions.loops[0].outer);
  for (int v : d.outer)
    EXPECT_EQ(conditions.kind[static_cast<size_t>(v)], v == reflex ? BoundaryVertexKind::Concave : BoundaryVertexKind::Convex)
        << "vertex " << v;
  ASSERT_EQ(conditions.segments.size(), 1u);
  const BoundarySegment& segment = conditions.segments[0];
  ASSERT_EQ(segment.vertices.size(), 3u);
  EXPECT_EQ(segment.vertices[1], reflex);
  EXPECT_FALSE(segment.closed);
  EXPECT_LT(segment.plane_misfit, 1e-14);  // three lifted points always fit a plane
  // (a, b) is on the power bisectors of both segment edges.
  const Eigen::Vector2d c(segment.a, segment.b);
  for (int end : {segment.vertices[0], segment.vertices[2]}) {
    const double power_reflex = (c - d.V.row(reflex).transpose()).squaredNorm() - w(reflex);
    const double power_end = (c - d.V.row(end).transpose()).squaredNorm() - w(end);
    EXPECT_NEAR(power_reflex, power_end, 1e-12);
  }
  // The dual edges of the two open boundary edges end at (a, b).
  const PowerDiagram diagram = power_diagram(d.V, w, d.F, topology, &conditions);
  int open_edges = 0;
  for (Eigen::Index e = 0; e < topology.edges.rows(); ++e) {
    if (conditions.edge_segment[static_cast<size_t>(e)] < 0) continue;
    ++open_edges;
    const bool left = topology.edge_triangles(e, 0) >= 0;
    EXPECT_EQ(diagram.edges(e, left ? 0 : 1), d.F.rows());  // the segment's power vertex
    EXPECT_GT(diagram.signed_dual_ratio(e), 0.0);
  }
  EXPECT_EQ(open_edges, 2);
  EXPECT_TRUE(diagram.closed[static_cast<size_t>(reflex)]);
  EXPECT_GT(diagram.cell_areas(reflex), 0.0);
}

TEST(BoundaryConditions, UnsupportedConvexVertexIsAnErrorNamingIt) {
  const MeshedDomain d = l_shape();
  const int n = static_cast<int>(d.V.rows());
  const TriangleEdgeTopology topology = triangle_edge_topology(d.F, n);
  const int straight = d.outer[1];  // (0.5, 0): on a straight side, outside angle pi: convex
  std::vector<int> supports;
  for (int v : d.outer)
    if (v != straight) supports.push_back(v);
  try {
    boundary_conditions(d.V, Eigen::VectorXd::Zero(n), topology, mask(n, supports), "L.json");
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.element(), "vertices[" + std::to_string(straight) + "]");
    EXPECT_NE(std::string(error.what()).find("unsupported convex boundary vertex " + std::to_string(straight)),
              std::string::npos);
    EXPECT_EQ(error.source(), "L.json");
  }
}

TEST(BoundaryConditions, HoleWithZeroOneAndTwoSupports) {
  const MeshedDomain d = square_with_hole();
  const int n = static_cast<int>(d.V.rows());
  const TriangleEdgeTopology topology = triangle_edge_topology(d.F, n);
  const std::vector<int>& hole = d.holes[0];
  const std::vector<BoundaryLoop> loops = boundary_loops(d.V, topology);
  ASSERT_EQ(loops.size(), 2u);
  EXPECT_NE(loops[0].outer, loops[1].outer);

  // Weights on one plane (a, b, h) for the whole hole.
  const double a = 1.4, b = 1.6, h = -0.7;
  Eigen::VectorXd w = Eigen::VectorXd::Zero(n);
  for (int v : hole) w(v) = weight_on_segment_plane(d.V.row(v).transpose(), a, b, h);

  for (int supports_on_hole : {0, 1}) {
    std::vector<int> supports = d.outer;
    if (supports_on_hole == 1) supports.push_back(hole[3]);
    const BoundaryConditions conditions = boundary_conditions(d.V, w, topology, mask(n, supports), "hole");
    for (int v : hole) EXPECT_EQ(conditions.kind[static_cast<size_t>(v)], BoundaryVertexKind::Concave);
    ASSERT_EQ(conditions.segments.size(), 1u) << supports_on_hole << " supports: one tuple for the hole";
    const BoundarySegment& segment = conditions.segments[0];
    EXPECT_TRUE(segment.closed);
    EXPECT_EQ(segment.vertices.size(), hole.size());
    if (supports_on_hole == 1) EXPECT_EQ(segment.vertices.front(), hole[3]);
    EXPECT_NEAR(segment.a, a, 1e-12);
    EXPECT_NEAR(segment.b, b, 1e-12);
    EXPECT_NEAR(segment.h, h, 1e-12);
    EXPECT_LT(segment.plane_misfit, 1e-12);
    int open = 0;
    for (int k : conditions.edge_segment) open += k == 0;
    EXPECT_EQ(open, static_cast<int>(hole.size()));  // every hole edge's dual ends at (a, b)
  }

  // Two supports s1, s2: two segments with different planes through the
  // same lifted s1, s2 (the shared offset at a supported vertex).
  const int s1 = hole[2], s2 = hole[9];
  const Eigen::Vector2d p1 = d.V.row(s1).transpose(), p2 = d.V.row(s2).transpose();
  const Eigen::Vector2d normal(-(p2 - p1).y(), (p2 - p1).x());
  // Plane 2 = plane 1 + t normal . (x - p1): equal at p1 and p2.
  const double t = 0.3;
  const double a2 = a + t * normal.x(), b2 = b + t * normal.y(), h2 = h - t * normal.dot(p1);
  std::vector<int> supports = d.outer;
  supports.push_back(s1);
  supports.push_back(s2);
  for (int m = 3; m < 9; ++m) w(hole[m]) = weight_on_segment_plane(d.V.row(hole[m]).transpose(), a2, b2, h2);
  const BoundaryConditions conditions = boundary_conditions(d.V, w, topology, mask(n, supports), "hole");
  ASSERT_EQ(conditions.segments.size(), 2u);
  std::map<int, const BoundarySegment*> by_size;
  for (const BoundarySegment& segment : conditions.segments) {
    EXPECT_FALSE(segment.closed);
    EXPECT_LT(segment.plane_misfit, 1e-12);
    const bool ends_ok = (segment.vertices.front() == s1 && segment.vertices.back() == s2) ||
                         (segment.vertices.front() == s2 && segment.vertices.back() == s1);
    EXPECT_TRUE(ends_ok);
    by_size[static_cast<int>(segment.vertices.size())] = &segment;
  }
  ASSERT_EQ(by_size.size(), 2u);
  const BoundarySegment& second = *by_size.begin()->second;  // hole[2..9]: 8 vertices
  EXPECT_EQ(second.vertices.size(), 8u);
  EXPECT_NEAR(second.a, a2, 1e-10);
  EXPECT_NEAR(second.b, b2, 1e-10);
  for (int s : {s1, s2}) {
    const Eigen::Vector2d p = d.V.row(s).transpose();
    EXPECT_NEAR(conditions.segments[0].a * p.x() + conditions.segments[0].b * p.y() + conditions.segments[0].h,
                conditions.segments[1].a * p.x() + conditions.segments[1].b * p.y() + conditions.segments[1].h, 1e-10);
  }
}

}  // namespace
}  // namespace voussoir
