#include "core/network.h"

#include <gtest/gtest.h>

namespace voussoir {
namespace {

TEST(Network, EdgesFromFacesAreUniqueAndSorted) {
  const std::vector<std::vector<int>> faces = {{0, 1, 2}, {0, 2, 3}, {2, 1, 4, 5}};
  const Eigen::MatrixX2i edges = edges_from_faces(faces);
  ASSERT_EQ(edges.rows(), 8);  // 3 + 2 + 3 new
  for (Eigen::Index e = 0; e < edges.rows(); ++e) {
    EXPECT_LT(edges(e, 0), edges(e, 1));
    for (Eigen::Index other = e + 1; other < edges.rows(); ++other)
      EXPECT_FALSE(edges.row(e) == edges.row(other));
  }
  // Euler for a disk of 3 faces, 6 vertices: V - E + F = 1.
  EXPECT_EQ(6 - edges.rows() + 3, 1);
}

TEST(Network, ConnectedComponentsRespectInactiveEdges) {
  Eigen::MatrixX2i edges(3, 2);
  edges << 0, 1, 1, 2, 3, 4;
  const std::vector<int> all = connected_components(6, edges);
  EXPECT_EQ(all[0], all[2]);
  EXPECT_NE(all[0], all[3]);
  EXPECT_NE(all[3], all[5]);
  const std::vector<int> partial = connected_components(6, edges, {true, false, true});
  EXPECT_EQ(partial[0], partial[1]);
  EXPECT_NE(partial[1], partial[2]);
  EXPECT_EQ(isolated_vertices(6, edges), std::vector<int>{5});
}

}  // namespace
}  // namespace voussoir
