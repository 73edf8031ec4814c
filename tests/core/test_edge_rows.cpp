// core/edge_rows.h: rows of one edge list in another, either orientation;
// -1 for an edge the other list lacks.

#include "core/edge_rows.h"

#include <gtest/gtest.h>

namespace voussoir {
namespace {

TEST(EdgeRows, FindsEitherOrientationAndMissingEdges) {
  Eigen::MatrixX2i reference(4, 2);
  reference << 0, 1, 2, 1, 3, 0, 2, 3;
  Eigen::MatrixX2i edges(5, 2);
  edges << 1, 0, 1, 2, 2, 3, 0, 2, 0, 3;
  const std::vector<int> rows = edge_rows_in(edges, reference, 4);
  EXPECT_EQ(rows, (std::vector<int>{0, 1, 3, -1, 2}));
  EXPECT_TRUE(edge_rows_in(Eigen::MatrixX2i(0, 2), reference, 4).empty());
  EXPECT_EQ(edge_rows_in(edges, Eigen::MatrixX2i(0, 2), 4), std::vector<int>(5, -1));
}

TEST(EdgeRows, RoundTripOnAPermutation) {
  // Every edge of a fan, listed again reversed and in reverse order.
  const int n = 50;
  Eigen::MatrixX2i reference(n - 1, 2), edges(n - 1, 2);
  for (int k = 0; k < n - 1; ++k) {
    reference.row(k) << 0, k + 1;
    edges.row(n - 2 - k) << k + 1, 0;
  }
  const std::vector<int> rows = edge_rows_in(edges, reference, n);
  for (int e = 0; e < n - 1; ++e) EXPECT_EQ(rows[static_cast<size_t>(e)], n - 2 - e);
}

}  // namespace
}  // namespace voussoir
