// GroupedClpMatrix (core/stability/clp_grouped_matrix.h): its products by
// column group must be CLP's own to the last bit, on groups of the sizes
// the rigid-block LPs have (12 and 6 rows) and of any other size.

#include <gtest/gtest.h>

#include <coin/ClpPackedMatrix.hpp>
#include <coin/CoinPackedMatrix.hpp>

#include <cmath>
#include <vector>

#include "core/stability/clp_grouped_matrix.h"

namespace voussoir {
namespace {

// Columns in runs with the same rows: 4 of 12 rows, 3 of 6, an empty
// column, 2 of 3 rows, then single-entry columns (the relaxed LP's slacks).
ClpPackedMatrix grouped_test_matrix(int rows) {
  std::vector<CoinBigIndex> start{0};
  std::vector<int> index;
  std::vector<double> value;
  auto add_run = [&](int columns, const std::vector<int>& run_rows) {
    for (int c = 0; c < columns; ++c) {
      for (int r : run_rows) {
        index.push_back(r);
        value.push_back(std::sin(1.0 + index.size()) * (1 + r % 5));
      }
      start.push_back(static_cast<CoinBigIndex>(index.size()));
    }
  };
  add_run(4, {0, 1, 2, 3, 4, 5, 12, 13, 14, 15, 16, 17});
  add_run(4, {6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17});
  add_run(3, {6, 7, 8, 9, 10, 11});
  add_run(1, {});
  add_run(2, {1, 9, 17});
  for (int r = 0; r < rows; ++r) add_run(1, {r});
  const int columns = static_cast<int>(start.size()) - 1;
  std::vector<int> length(columns);
  for (int c = 0; c < columns; ++c) length[c] = start[c + 1] - start[c];
  return ClpPackedMatrix(new CoinPackedMatrix(true, rows, columns, static_cast<CoinBigIndex>(index.size()),
                                              value.data(), index.data(), start.data(), length.data()));
}

TEST(ClpGroupedMatrix, FindsRunsOfColumnsWithTheSameRows) {
  const ClpPackedMatrix a = grouped_test_matrix(18);
  const ColumnGroups found = find_column_groups(a);
  // 4 runs, then 18 single columns; the empty column belongs to none.
  ASSERT_EQ(found.groups.size(), 4u + 18u);
  EXPECT_EQ(found.groups[0].end_column - found.groups[0].first_column, 4);
  EXPECT_EQ(found.groups[0].row_count, 12);
  EXPECT_EQ(found.groups[2].row_count, 6);
  EXPECT_EQ(found.groups[3].first_column, 12);
  EXPECT_EQ(found.groups[3].row_count, 3);
  EXPECT_EQ(found.largest, 12);
}

TEST(ClpGroupedMatrix, ProductsAreClpsToTheLastBit) {
  const ClpPackedMatrix clp = grouped_test_matrix(18);
  const GroupedClpMatrix grouped(clp);
  const int rows = clp.getNumRows(), columns = clp.getNumCols();
  std::vector<double> x(columns), y(rows);
  for (int c = 0; c < columns; ++c) x[c] = c % 4 == 1 ? 0.0 : std::cos(0.3 * c);  // zeros, which CLP skips
  for (int r = 0; r < rows; ++r) y[r] = std::sin(0.7 * r + 0.1);
  for (double scalar : {1.0, -1.0, 0.37}) {
    std::vector<double> by_clp(rows, 0.25), by_groups(rows, 0.25);
    clp.times(scalar, x.data(), by_clp.data());
    grouped.times(scalar, x.data(), by_groups.data());
    for (int r = 0; r < rows; ++r) EXPECT_EQ(by_groups[r], by_clp[r]) << "A x, row " << r << ", scalar " << scalar;
    std::vector<double> t_clp(columns, -0.5), t_groups(columns, -0.5);
    clp.transposeTimes(scalar, y.data(), t_clp.data());
    grouped.transposeTimes(scalar, y.data(), t_groups.data());
    for (int c = 0; c < columns; ++c)
      EXPECT_EQ(t_groups[c], t_clp[c]) << "A^T y, column " << c << ", scalar " << scalar;
  }
}

// A column that lists a row twice: the groups' kernels would store that
// row's sum once and lose a term, so the products are CLP's own.
TEST(ClpGroupedMatrix, ARowListedTwiceInAColumnFallsBackToClpsProducts) {
  const std::vector<CoinBigIndex> start{0, 3, 6};
  const std::vector<int> index{0, 1, 1, 0, 1, 1}, length{3, 3};
  const std::vector<double> value{1.5, 2.0, -0.75, 0.5, 3.0, 1.25};
  const ClpPackedMatrix clp(new CoinPackedMatrix(true, 2, 2, 6, value.data(), index.data(), start.data(), length.data()));
  EXPECT_FALSE(find_column_groups(clp).rows_ascending);
  const GroupedClpMatrix grouped(clp);
  const double x[2] = {0.7, -1.3};
  double by_clp[2] = {0.25, 0.25}, by_groups[2] = {0.25, 0.25};
  clp.times(1.0, x, by_clp);
  grouped.times(1.0, x, by_groups);
  EXPECT_EQ(by_groups[0], by_clp[0]);
  EXPECT_EQ(by_groups[1], by_clp[1]);
  // Row 1 of A x has all four of its terms: 0.7 (2.0 - 0.75) - 1.3 (3.0 + 1.25).
  EXPECT_NEAR(by_groups[1], 0.25 + 0.7 * 1.25 - 1.3 * 4.25, 1e-12);
}

}  // namespace
}  // namespace voussoir
