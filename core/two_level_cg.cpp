#include "core/two_level_cg.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace voussoir {
namespace {

// Splits order[begin, end) (unknowns of one cell) in two across the longer
// side of their bounding box until each part holds at most `cap`, appending
// each part's end to `ends`: a cell of a plan whose spacing varies (a dome's
// crown, where its meridians meet) holds far more unknowns than the average.
void split_cell(const Eigen::MatrixX2d& points, std::vector<Eigen::Index>& order, size_t begin, size_t end, size_t cap,
                std::vector<size_t>& ends) {
  if (end - begin > cap) {
    Eigen::Vector2d low = points.row(order[begin]).transpose(), high = low;
    for (size_t k = begin; k < end; ++k) {
      low = low.cwiseMin(points.row(order[k]).transpose());
      high = high.cwiseMax(points.row(order[k]).transpose());
    }
    const int axis = high.x() - low.x() >= high.y() - low.y() ? 0 : 1;
    const double middle = 0.5 * (low[axis] + high[axis]);
    const auto first = order.begin() + static_cast<std::ptrdiff_t>(begin);
    const size_t cut = static_cast<size_t>(
        std::partition(first, order.begin() + static_cast<std::ptrdiff_t>(end),
                       [&](Eigen::Index i) { return points(i, axis) < middle; }) - order.begin());
    if (cut > begin && cut < end) {  // else every point coincides: one aggregate
      split_cell(points, order, begin, cut, cap, ends);
      split_cell(points, order, cut, end, cap, ends);
      return;
    }
  }
  ends.push_back(end);
}

// Aggregates: square cells holding about `size` points each, a cell of more
// than twice that split (split_cell). The unknowns are renumbered aggregate
// by aggregate (`position`: old -> new) so that neighbours are near in
// memory, and aggregates numbered in that order.
void grid_aggregates(const Eigen::MatrixX2d& points, int size, Eigen::VectorXi& position, Eigen::VectorXi& aggregate,
                     int& count) {
  const Eigen::Index n = points.rows();
  const Eigen::Vector2d low = points.colwise().minCoeff().transpose();
  const Eigen::Vector2d extent = (points.colwise().maxCoeff().transpose() - low).cwiseMax(1e-300);
  // Cells of the bounding box's area times size / n: holes and an uneven
  // outline only leave some cells emptier. At least the long side times
  // size / n, so a plan on (or near) a line has about n / size cells, not
  // one per point or more.
  const double per_cell = std::max(size, 1) / static_cast<double>(n);
  const double cell = std::max(std::sqrt(extent.x() * extent.y() * per_cell), extent.maxCoeff() * per_cell);
  const long columns = std::max(1L, static_cast<long>(std::ceil(extent.x() / cell)));
  const long rows = std::max(1L, static_cast<long>(std::ceil(extent.y() / cell)));
  std::vector<long> key(static_cast<size_t>(n));
  std::vector<size_t> start(static_cast<size_t>(columns * rows + 1), 0);
  for (Eigen::Index i = 0; i < n; ++i) {
    const long cx = std::min(columns - 1, static_cast<long>((points(i, 0) - low.x()) / cell));
    const long cy = std::min(rows - 1, static_cast<long>((points(i, 1) - low.y()) / cell));
    key[i] = cy * columns + cx;
    ++start[key[i] + 1];
  }
  for (size_t k = 0; k + 1 < start.size(); ++k) start[k + 1] += start[k];
  std::vector<Eigen::Index> order(static_cast<size_t>(n));  // new -> old, cell by cell
  std::vector<size_t> fill(start.begin(), start.end() - 1);
  for (Eigen::Index i = 0; i < n; ++i) order[fill[key[i]]++] = i;
  std::vector<size_t> ends;
  const size_t cap = 2 * static_cast<size_t>(std::max(size, 1));
  for (size_t k = 0; k + 1 < start.size(); ++k)
    if (start[k + 1] > start[k]) split_cell(points, order, start[k], start[k + 1], cap, ends);
  count = static_cast<int>(ends.size());
  position.resize(n);
  aggregate.resize(n);
  for (size_t a = 0, p = 0; a < ends.size(); ++a)
    for (; p < ends[a]; ++p) {
      position[order[p]] = static_cast<int>(p);
      aggregate[static_cast<Eigen::Index>(p)] = static_cast<int>(a);
    }
}

}  // namespace

void TwoLevelCg::build_rows(const Eigen::SparseMatrix<double>& lower, const Eigen::VectorXi& position) {
  const int n = static_cast<int>(lower.rows());
  diagonal_.setZero(n);
  row_start_.assign(static_cast<size_t>(n) + 1, 0);
  for (int j = 0; j < lower.outerSize(); ++j)
    for (Eigen::SparseMatrix<double>::InnerIterator it(lower, j); it; ++it)
      if (it.row() > j) {
        ++row_start_[position[it.row()] + 1];
        ++row_start_[position[j] + 1];
      }
  for (int i = 0; i < n; ++i) row_start_[i + 1] += row_start_[i];
  column_.resize(static_cast<size_t>(row_start_[n]));
  value_.resize(column_.size());
  std::vector<int> fill(row_start_.begin(), row_start_.end() - 1);
  for (int j = 0; j < lower.outerSize(); ++j)
    for (Eigen::SparseMatrix<double>::InnerIterator it(lower, j); it; ++it) {
      const int a = position[it.row()], b = position[j];
      if (it.row() == j) {
        diagonal_[a] += it.value();
      } else if (it.row() > j) {
        column_[fill[a]] = b;
        value_[fill[a]++] = it.value();
        column_[fill[b]] = a;
        value_[fill[b]++] = it.value();
      }
    }
  // Each row by column, and where its upper part (columns > row) starts.
  upper_start_.resize(static_cast<size_t>(n));
  std::vector<std::pair<int, double>> row;
  for (int i = 0; i < n; ++i) {
    row.clear();
    for (int k = row_start_[i]; k < row_start_[i + 1]; ++k) row.emplace_back(column_[k], value_[k]);
    std::sort(row.begin(), row.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    int k = row_start_[i];
    upper_start_[i] = row_start_[i + 1];
    for (const auto& [column, value] : row) {
      if (column > i && upper_start_[i] == row_start_[i + 1]) upper_start_[i] = k;
      column_[k] = column;
      value_[k++] = value;
    }
  }
}

// A_c = P^T A P, lower triangle, column by column: the unknowns of one
// aggregate are consecutive, so column J sums their rows into aggregates >= J.
Eigen::SparseMatrix<double> TwoLevelCg::galerkin_lower() const {
  const int n = static_cast<int>(diagonal_.size());
  std::vector<int> start(static_cast<size_t>(coarse_size_) + 1, 0), rows;
  std::vector<double> values, sum(static_cast<size_t>(coarse_size_), 0.0);
  std::vector<int> touched, mark(static_cast<size_t>(coarse_size_), -1);
  auto touch = [&](int I, int J) {
    if (mark[I] != J) {
      mark[I] = J;
      touched.push_back(I);
    }
  };
  for (int i = 0, J = 0; J < coarse_size_; ++J) {
    touched.clear();
    touch(J, J);
    for (; i < n && aggregate_[i] == J; ++i) {
      sum[J] += diagonal_[i];
      for (int k = row_start_[i]; k < row_start_[i + 1]; ++k) {
        const int I = aggregate_[column_[k]];
        if (I < J) continue;
        touch(I, J);
        sum[I] += value_[k];
      }
    }
    std::sort(touched.begin(), touched.end());
    for (const int I : touched) {
      rows.push_back(I);
      values.push_back(sum[I]);
      sum[I] = 0;
    }
    start[J + 1] = static_cast<int>(rows.size());
  }
  return Eigen::Map<const Eigen::SparseMatrix<double>>(coarse_size_, coarse_size_, static_cast<Eigen::Index>(rows.size()),
                                                       start.data(), rows.data(), values.data());
}

bool TwoLevelCg::compute(const Eigen::SparseMatrix<double>& lower, const Eigen::MatrixX2d& points,
                         const TwoLevelCgOptions& options) {
  options_ = options;
  Eigen::VectorXi position;
  grid_aggregates(points, options.aggregate_size, position, aggregate_, coarse_size_);
  build_rows(lower, position);
  permutation_ = Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int>(position);
  inverse_diagonal_ = diagonal_.cwiseInverse();  // a multiply on the sweeps' chain of dependent rows, not a divide
  // Simplicial: the coarse system of a plan network is a 2D graph Laplacian,
  // whose supernodes are too small for BLAS to pay.
  coarse_.setMode(Eigen::CholmodSimplicialLLt);
  coarse_.compute(galerkin_lower());
  return coarse_.info() == Eigen::Success && (diagonal_.array() > 0).all();
}

void TwoLevelCg::multiply(const double* x, double* y) const {
  const Eigen::Index n = diagonal_.size();
  for (Eigen::Index i = 0; i < n; ++i) {
    double sum = diagonal_[i] * x[i];
    for (int k = row_start_[i]; k < row_start_[i + 1]; ++k) sum += value_[k] * x[column_[k]];
    y[i] = sum;
  }
}

void TwoLevelCg::precondition(const Eigen::VectorXd& r, Eigen::VectorXd& z) const {
  const Eigen::Index n = r.size();
  z.resize(n);
  // Forward Gauss-Seidel from z = 0: only the lower part of each row is set.
  for (Eigen::Index i = 0; i < n; ++i) {
    double sum = r[i];
    for (int k = row_start_[i]; k < upper_start_[i]; ++k) sum -= value_[k] * z[column_[k]];
    z[i] = sum * inverse_diagonal_[i];
  }
  // Its residual r - A z is -U z (the forward sweep solved (D + L) z = r),
  // summed into the aggregates.
  Eigen::VectorXd restricted = Eigen::VectorXd::Zero(coarse_size_);
  for (Eigen::Index i = 0; i < n; ++i) {
    double sum = 0;
    for (int k = upper_start_[i]; k < row_start_[i + 1]; ++k) sum -= value_[k] * z[column_[k]];
    restricted[aggregate_[i]] += sum;
  }
  const Eigen::VectorXd correction = coarse_.solve(restricted);
  for (Eigen::Index i = 0; i < n; ++i) z[i] += correction[aggregate_[i]];
  // Backward Gauss-Seidel.
  for (Eigen::Index i = n - 1; i >= 0; --i) {
    double sum = r[i];
    for (int k = row_start_[i]; k < row_start_[i + 1]; ++k) sum -= value_[k] * z[column_[k]];
    z[i] = sum * inverse_diagonal_[i];
  }
}

TwoLevelCgSolve TwoLevelCg::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) const {
  return solve(b, x, options_.tolerance);
}

TwoLevelCgSolve TwoLevelCg::solve(const Eigen::VectorXd& b_in, Eigen::VectorXd& x_in, double tolerance) const {
  TwoLevelCgSolve result;
  if (x_in.size() != b_in.size()) x_in.setZero(b_in.size());
  const Eigen::VectorXd b = permutation_ * b_in;
  Eigen::VectorXd x = permutation_ * x_in;
  result = iterate(b, x, tolerance);
  x_in = permutation_.inverse() * x;
  return result;
}

TwoLevelCgSolve TwoLevelCg::iterate(const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance) const {
  TwoLevelCgSolve result;
  const Eigen::Index n = b.size();
  const double norm_b = b.norm();
  if (norm_b == 0) {
    x.setZero(n);
    result.converged = true;
    return result;
  }
  Eigen::VectorXd r(n), z, p, q(n);
  multiply(x.data(), r.data());
  r = b - r;
  result.relative_residual = r.norm() / norm_b;
  if (result.relative_residual <= tolerance) {
    result.converged = true;
    return result;
  }
  precondition(r, z);
  p = z;
  double rz = r.dot(z);
  while (result.iterations < options_.max_iterations) {
    multiply(p.data(), q.data());
    const double step = rz / p.dot(q);
    double rr = 0;
    for (Eigen::Index i = 0; i < n; ++i) {
      x[i] += step * p[i];
      r[i] -= step * q[i];
      rr += r[i] * r[i];
    }
    ++result.iterations;
    result.relative_residual = std::sqrt(rr) / norm_b;
    if (!std::isfinite(result.relative_residual)) break;
    if (result.relative_residual <= tolerance) {
      result.converged = true;
      break;
    }
    precondition(r, z);
    const double next = r.dot(z);
    const double beta = next / rz;
    for (Eigen::Index i = 0; i < n; ++i) p[i] = z[i] + beta * p[i];
    rz = next;
  }
  return result;
}

}  // namespace voussoir
