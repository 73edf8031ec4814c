#include "core/fields/mesh_edges.h"

#include <gtest/gtest.h>

#include "core/input_error.h"

namespace voussoir {
namespace {

// A unit square split into four triangles around its centre (vertex 4).
Eigen::MatrixX3i fan() {
  Eigen::MatrixX3i t(4, 3);
  t << 0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4;
  return t;
}

TEST(MeshEdges, FacesOnEitherSideAndBoundary) {
  const MeshEdges e = mesh_edges(fan(), 5);
  EXPECT_EQ(e.vertices.rows(), 8);  // 4 sides + 4 spokes; V - E + F = 5 - 8 + 4 = 1
  for (Eigen::Index k = 0; k < e.vertices.rows(); ++k) {
    EXPECT_LT(e.vertices(k, 0), e.vertices(k, 1));
    if (k > 0) EXPECT_TRUE(e.vertices(k - 1, 0) < e.vertices(k, 0) ||
                           (e.vertices(k - 1, 0) == e.vertices(k, 0) && e.vertices(k - 1, 1) < e.vertices(k, 1)));
  }
  // Spoke 0-4 runs 0 -> 4 in triangle 3 (3, 0, 4) and 4 -> 0 in triangle 0 (0, 1, 4).
  const int spoke = find_edge(e, 4, 0);
  ASSERT_GE(spoke, 0);
  EXPECT_EQ(e.faces(spoke, 0), 3);  // 0 -> 4 counter-clockwise in (3, 0, 4)
  EXPECT_EQ(e.faces(spoke, 1), 0);
  const int side = find_edge(e, 0, 1);
  EXPECT_EQ(e.faces(side, 0), 0);
  EXPECT_EQ(e.faces(side, 1), -1);
  EXPECT_EQ(find_edge(e, 0, 2), -1);
  for (int v = 0; v < 4; ++v) EXPECT_TRUE(e.boundary_vertex[v]);
  EXPECT_FALSE(e.boundary_vertex[4]);
  // triangle_edges: the edge opposite corner k.
  for (int t = 0; t < 4; ++t)
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(e.triangle_edges(t, k), find_edge(e, fan()(t, (k + 1) % 3), fan()(t, (k + 2) % 3)));
}

TEST(MeshEdges, NonManifoldAndMisorientedAreInputErrors) {
  Eigen::MatrixX3i three(3, 3);
  three << 0, 1, 2, 1, 0, 3, 0, 1, 4;
  EXPECT_THROW(mesh_edges(three, 5), InputError);
  Eigen::MatrixX3i flipped(2, 3);
  flipped << 0, 1, 2, 0, 1, 3;
  EXPECT_THROW(mesh_edges(flipped, 4), InputError);
}

}  // namespace
}  // namespace voussoir
