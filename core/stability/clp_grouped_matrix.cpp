#include "core/stability/clp_grouped_matrix.h"

#include <algorithm>

namespace voussoir {

ColumnGroups find_column_groups(const ClpMatrixBase& a) {
  const CoinBigIndex* start = a.getVectorStarts();
  const int* length = a.getVectorLengths();
  const int* row = a.getIndices();
  ColumnGroups found;
  for (int c = 0; c < a.getNumCols(); ++c) {
    const int m = length[c];
    if (m == 0) continue;
    const int* r = row + start[c];
    if (std::adjacent_find(r, r + m, [](int a, int b) { return a >= b; }) != r + m) found.rows_ascending = false;
    if (!found.groups.empty()) {
      ColumnGroup& last = found.groups.back();
      if (last.end_column == c && last.row_count == m &&
          std::equal(r, r + m, found.rows.begin() + last.row_offset)) {
        last.end_column = c + 1;
        continue;
      }
    }
    ColumnGroup g;
    g.first_column = c;
    g.end_column = c + 1;
    g.row_count = m;
    g.row_offset = static_cast<int>(found.rows.size());
    found.rows.insert(found.rows.end(), r, r + m);
    found.groups.push_back(g);
    found.largest = std::max(found.largest, m);
  }
  return found;
}

namespace {

// One group of M rows (12 and 6, the common sizes, fixed so that the
// compiler unrolls them): y[r] is loaded once, every column added in order,
// stored once, which is CLP's sequence of additions into y[r].
template <int M>
void group_times(const ColumnGroup& g, const int* r, const CoinBigIndex* start, const double* element,
                 double scalar, const double* x, double* y) {
  double acc[M];
  for (int u = 0; u < M; ++u) acc[u] = y[r[u]];
  for (int c = g.first_column; c < g.end_column; ++c) {
    // CLP skips zero entries of x (adding 0 e would change only a zero's sign).
    if (x[c] == 0) continue;
    const double v = x[c] * scalar;
    const double* e = element + start[c];
    for (int u = 0; u < M; ++u) acc[u] += v * e[u];
  }
  for (int u = 0; u < M; ++u) y[r[u]] = acc[u];
}

// x[r] gathered once for the group's columns; each column's dot product in
// CLP's order (for scalar -1 subtracted from y[c] term by term, as CLP does).
template <int M>
void group_transpose_times(const ColumnGroup& g, const int* r, const CoinBigIndex* start, const double* element,
                           double scalar, const double* x, double* y) {
  double xr[M];
  for (int u = 0; u < M; ++u) xr[u] = x[r[u]];
  for (int c = g.first_column; c < g.end_column; ++c) {
    const double* e = element + start[c];
    if (scalar == -1.0) {
      double value = y[c];
      for (int u = 0; u < M; ++u) value -= xr[u] * e[u];
      y[c] = value;
    } else {
      double value = 0.0;
      for (int u = 0; u < M; ++u) value += xr[u] * e[u];
      y[c] += value * scalar;
    }
  }
}

// Any other size: CLP's loops, column by column.
void columns_times(const ColumnGroup& g, const int* r, const CoinBigIndex* start, const double* element,
                   double scalar, const double* x, double* y) {
  for (int c = g.first_column; c < g.end_column; ++c) {
    if (x[c] == 0) continue;
    const double v = x[c] * scalar;
    for (int u = 0; u < g.row_count; ++u) y[r[u]] += v * element[start[c] + u];
  }
}

void columns_transpose_times(const ColumnGroup& g, const int* r, const CoinBigIndex* start, const double* element,
                             double scalar, const double* x, double* y) {
  for (int c = g.first_column; c < g.end_column; ++c) {
    double value = scalar == -1.0 ? y[c] : 0.0;
    for (int u = 0; u < g.row_count; ++u) {
      if (scalar == -1.0) value -= x[r[u]] * element[start[c] + u];
      else value += x[r[u]] * element[start[c] + u];
    }
    if (scalar == -1.0) y[c] = value;
    else y[c] += value * scalar;
  }
}

// y += scalar A x (or A^T x) over every group, by the kernel for its size.
template <bool Transposed>
void grouped_product(const ColumnGroups& groups, const CoinBigIndex* start, const double* element, double scalar,
                     const double* x, double* y) {
  for (const ColumnGroup& g : groups.groups) {
    const int* r = groups.rows.data() + g.row_offset;
    if constexpr (Transposed) {
      if (g.row_count == 12) group_transpose_times<12>(g, r, start, element, scalar, x, y);
      else if (g.row_count == 6) group_transpose_times<6>(g, r, start, element, scalar, x, y);
      else columns_transpose_times(g, r, start, element, scalar, x, y);
    } else {
      if (g.row_count == 12) group_times<12>(g, r, start, element, scalar, x, y);
      else if (g.row_count == 6) group_times<6>(g, r, start, element, scalar, x, y);
      else columns_times(g, r, start, element, scalar, x, y);
    }
  }
}

}  // namespace

// The groups are found on the copy, which the products read: CLP's copy
// drops tiny entries and gaps, so `a`'s offsets need not be the copy's.
GroupedClpMatrix::GroupedClpMatrix(const ClpPackedMatrix& a)
    : ClpPackedMatrix(a),
      groups_(find_column_groups(*this)),
      grouped_(groups_.rows_ascending && !getPackedMatrix()->hasGaps() && getNumCols() == numberActiveColumns()) {}

void GroupedClpMatrix::times(double scalar, const double* x, double* y) const {
  if (!grouped_) return ClpPackedMatrix::times(scalar, x, y);
  grouped_product<false>(groups_, getVectorStarts(), getElements(), scalar, x, y);
}

void GroupedClpMatrix::transposeTimes(double scalar, const double* x, double* y) const {
  if (!grouped_) return ClpPackedMatrix::transposeTimes(scalar, x, y);
  grouped_product<true>(groups_, getVectorStarts(), getElements(), scalar, x, y);
}

}  // namespace voussoir
