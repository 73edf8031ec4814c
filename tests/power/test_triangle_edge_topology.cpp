// Connectivity of CCW triangle meshes (core/power/triangle_edge_topology.h):
// Euler's count, the left triangle lists i then j counter-clockwise, the
// numbering is the order of first appearance over the triangles' corners,
// and a mesh with two triangles on one side of an edge is refused.

#include "core/power/triangle_edge_topology.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <stdexcept>

#include "tests/support/plan_lattice.h"

namespace voussoir {
namespace {

TEST(TriangleEdgeTopology, CountsAndSides) {
  std::mt19937 random(1);
  const test_support::PlanMesh mesh = test_support::square_grid(6, 1.0, 0.2, random);
  const TriangleEdgeTopology topology = triangle_edge_topology(mesh.F, static_cast<int>(mesh.V.rows()));
  // Euler: V - E + F = 1 for a disk.
  EXPECT_EQ(mesh.V.rows() - topology.edges.rows() + mesh.F.rows(), 1);
  int boundary = 0;
  for (Eigen::Index e = 0; e < topology.edges.rows(); ++e) {
    boundary += topology.is_boundary(e);
    // The left triangle lists i then j counter-clockwise.
    const int left = topology.edge_triangles(e, 0);
    if (left < 0) continue;
    bool found = false;
    for (int c = 0; c < 3; ++c)
      found |= mesh.F(left, c) == topology.edges(e, 0) && mesh.F(left, (c + 1) % 3) == topology.edges(e, 1);
    EXPECT_TRUE(found);
  }
  EXPECT_EQ(boundary, 4 * 6);
}

TEST(TriangleEdgeTopology, NumberedInOrderOfFirstAppearance) {
  std::mt19937 random(2);
  const test_support::PlanMesh mesh = test_support::square_grid(4, 1.0, 0.2, random);
  const TriangleEdgeTopology topology = triangle_edge_topology(mesh.F, static_cast<int>(mesh.V.rows()));
  int next = 0;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int c = 0; c < 3; ++c) {
      const int e = topology.triangle_edges(f, c);
      const int a = mesh.F(f, (c + 1) % 3), b = mesh.F(f, (c + 2) % 3);
      EXPECT_EQ(topology.edges(e, 0), std::min(a, b));
      EXPECT_EQ(topology.edges(e, 1), std::max(a, b));
      EXPECT_EQ(topology.edge_opposite(e, a < b ? 0 : 1), mesh.F(f, c));
      EXPECT_LE(e, next);  // an edge seen for the first time gets the next number
      if (e == next) ++next;
    }
  EXPECT_EQ(next, topology.edges.rows());
}

TEST(TriangleEdgeTopology, RefusesTwoTrianglesOnOneSide) {
  Eigen::MatrixX3i F(2, 3);
  F << 0, 1, 2, 0, 1, 3;  // both list 0 -> 1: one of them is clockwise
  EXPECT_THROW(triangle_edge_topology(F, 4), std::invalid_argument);
  F << 0, 1, 2, 0, 1, 9;
  EXPECT_THROW(triangle_edge_topology(F, 4), std::invalid_argument);  // index out of range
}

}  // namespace
}  // namespace voussoir
