#pragma once
// CLP's column-packed matrix with its products A x and A^T y done per
// column group: consecutive columns with the same rows (a contact's 4
// pyramid edges, and the contacts of one interface, between the same two
// blocks). Each group reads and writes its 12 rows (6 against a support)
// once instead of once per column; the sums are taken in CLP's order
// (ClpPackedMatrix::times and transposeTimes), so the products are CLP's
// to the last bit (but for the sign of a zero in A^T y's empty columns). CLP's barrier spends a sixth of its time in these two
// products on the 1,214-block vault (docs/stability.md). Internal to
// core/stability.

#include <coin/ClpPackedMatrix.hpp>

#include <vector>

namespace voussoir {

// Consecutive columns [first_column, end_column) of A with the same `rows`
// row indices, listed at row_offset in ColumnGroups::rows.
struct ColumnGroup {
  int first_column = 0, end_column = 0;
  int row_count = 0;
  int row_offset = 0;
};

struct ColumnGroups {
  std::vector<ColumnGroup> groups;
  std::vector<int> rows;
  int largest = 0;  // rows of the largest group
  // False when a column lists a row twice or out of order: a group's kernel
  // stores each row's sum once, so a repeated row would lose a term.
  bool rows_ascending = true;
};

// The groups of A's columns in order; empty columns belong to none.
ColumnGroups find_column_groups(const ClpMatrixBase& a);

// A ClpPackedMatrix (a copy of `a`) whose two vector products run by group.
class GroupedClpMatrix : public ClpPackedMatrix {
 public:
  explicit GroupedClpMatrix(const ClpPackedMatrix& a);
  ClpMatrixBase* clone() const override { return new GroupedClpMatrix(*this); }
  using ClpPackedMatrix::times;
  using ClpPackedMatrix::transposeTimes;
  // y += scalar A x
  void times(double scalar, const double* x, double* y) const override;
  // y += scalar A^T x
  void transposeTimes(double scalar, const double* x, double* y) const override;

 private:
  ColumnGroups groups_;
  // False when A has gaps, inactive columns or rows not ascending in a
  // column: CLP's own products then.
  bool grouped_ = false;
};

}  // namespace voussoir
