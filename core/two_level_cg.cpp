#include "core/two_level_cg.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace voussoir {
namespace {

// Aggregates: square cells holding about `size` points each. The unknowns
// are renumbered cell by cell (`position`: old -> new) so that neighbours are
// near in memory, and aggregates numbered in that order.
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
  std::vector<Eigen::Index> start(static_cast<size_t>(columns * rows + 1), 0);
  for (Eigen::Index i = 0; i < n; ++i) {
    const long cx = std::min(columns - 1, static_cast<long>((points(i, 0) - low.x()) / cell));
    const long cy = std::min(rows - 1, static_cast<long>((points(i, 1) - low.y()) / cell));
    key[i] = cy * columns + cx;
    ++start[key[i] + 1];
  }
  count = 0;
  std::vector<int> number(start.size() - 1, -1);
  for (size_t k = 0; k + 1 < start.size(); ++k) {
    if (start[k + 1] > 0) number[k] = count++;
    start[k + 1] += start[k];
  }
  position.resize(n);
  aggregate.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    position[i] = static_cast<int>(start[key[i]]++);
    aggregate[position[i]] = number[key[i]];
  }
}

}  // namespace

bool TwoLevelCg::compute(const Eigen::SparseMatrix<double>& lower, const Eigen::MatrixX2d& points,
                         const TwoLevelCgOptions& options) {
  options_ = options;
  Eigen::VectorXi position;
  grid_aggregates(points, options.aggregate_size, position, aggregate_, coarse_size_);
  permutation_ = Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int>(position);
  full_ = lower.selfadjointView<Eigen::Lower>().twistedBy(permutation_);
  // A_c = P^T A P (A symmetric, both triangles stored).
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<size_t>(full_.nonZeros()) / 2 + full_.rows());
  for (int j = 0; j < full_.outerSize(); ++j)
    for (Eigen::SparseMatrix<double>::InnerIterator it(full_, j); it; ++it) {
      const int I = aggregate_[it.row()], J = aggregate_[j];
      if (I >= J) entries.emplace_back(I, J, it.value());
    }
  Eigen::SparseMatrix<double> coarse(coarse_size_, coarse_size_);
  coarse.setFromTriplets(entries.begin(), entries.end());
  coarse_.compute(coarse);
  return coarse_.info() == Eigen::Success;
}

void TwoLevelCg::precondition(const Eigen::VectorXd& r, Eigen::VectorXd& z) const {
  const Eigen::Index n = r.size();
  // A is symmetric: column i holds row i.
  using Row = Eigen::SparseMatrix<double>::InnerIterator;
  auto relax = [&](Eigen::Index i) {
    double sum = r[i], diagonal = 0;
    for (Row it(full_, i); it; ++it)
      if (it.index() == i) diagonal = it.value();
      else sum -= it.value() * z[it.index()];
    z[i] = sum / diagonal;
  };
  z.setZero(n);
  for (Eigen::Index i = 0; i < n; ++i) relax(i);
  const Eigen::VectorXd residual = r - full_ * z;
  Eigen::VectorXd restricted = Eigen::VectorXd::Zero(coarse_size_);
  for (Eigen::Index i = 0; i < n; ++i) restricted[aggregate_[i]] += residual[i];
  const Eigen::VectorXd correction = coarse_.solve(restricted);
  for (Eigen::Index i = 0; i < n; ++i) z[i] += correction[aggregate_[i]];
  for (Eigen::Index i = n - 1; i >= 0; --i) relax(i);
}

TwoLevelCgSolve TwoLevelCg::solve(const Eigen::VectorXd& b_in, Eigen::VectorXd& x_in) const {
  TwoLevelCgSolve result;
  if (x_in.size() != b_in.size()) x_in.setZero(b_in.size());
  const Eigen::VectorXd b = permutation_ * b_in;
  Eigen::VectorXd x = permutation_ * x_in;
  result = iterate(b, x);
  x_in = permutation_.inverse() * x;
  return result;
}

TwoLevelCgSolve TwoLevelCg::iterate(const Eigen::VectorXd& b, Eigen::VectorXd& x) const {
  TwoLevelCgSolve result;
  const double norm_b = b.norm();
  if (norm_b == 0) {
    x.setZero(b.size());
    result.converged = true;
    return result;
  }
  Eigen::VectorXd r = b - full_ * x, z, p, q;
  result.relative_residual = r.norm() / norm_b;
  if (result.relative_residual <= options_.tolerance) {
    result.converged = true;
    return result;
  }
  precondition(r, z);
  p = z;
  double rz = r.dot(z);
  while (result.iterations < options_.max_iterations) {
    q = full_ * p;
    const double step = rz / p.dot(q);
    x += step * p;
    r -= step * q;
    ++result.iterations;
    result.relative_residual = r.norm() / norm_b;
    if (!std::isfinite(result.relative_residual)) break;
    if (result.relative_residual <= options_.tolerance) {
      result.converged = true;
      break;
    }
    precondition(r, z);
    const double next = r.dot(z);
    p = z + (next / rz) * p;
    rz = next;
  }
  return result;
}

}  // namespace voussoir
