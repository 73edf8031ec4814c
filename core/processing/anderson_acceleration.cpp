#include "core/processing/anderson_acceleration.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <limits>

namespace voussoir {

AndersonAcceleration::AndersonAcceleration(Eigen::Index size, int memory)
    : memory_(std::max(0, memory)),
      history_f_(size, memory_ + 1),
      history_g_(size, memory_ + 1),
      dF_(size, memory_),
      dG_(size, memory_) {}

bool AndersonAcceleration::extrapolate(const Eigen::VectorXd& x, const Eigen::VectorXd& f, Eigen::VectorXd& next) {
  const int slots = memory_ + 1;
  const int slot = stored_ % slots;
  history_f_.col(slot) = f;
  history_g_.col(slot) = x + f;
  ++stored_;
  const int columns = std::min(stored_, slots) - 1;
  if (columns < 1) return false;
  // Small dense products by hand (Eigen's general product allocates and blocks for big matrices).
  for (int j = 0; j < columns; ++j) {
    const int newer = (stored_ - columns + j) % slots, older = (stored_ - columns + j - 1) % slots;
    dF_.col(j) = history_f_.col(newer) - history_f_.col(older);
    dG_.col(j) = history_g_.col(newer) - history_g_.col(older);
  }
  Eigen::MatrixXd normal(columns, columns);
  Eigen::VectorXd right(columns);
  for (int j = 0; j < columns; ++j) {
    right(j) = dF_.col(j).dot(f);
    for (int l = 0; l <= j; ++l) normal(j, l) = normal(l, j) = dF_.col(j).dot(dF_.col(l));
  }
  normal.diagonal().array() += 1e-12 * normal.trace() + std::numeric_limits<double>::min();
  const Eigen::VectorXd gamma = normal.ldlt().solve(right);
  Eigen::VectorXd extrapolated = history_g_.col((stored_ - 1) % slots);
  for (int j = 0; j < columns; ++j) extrapolated -= gamma(j) * dG_.col(j);
  if (!extrapolated.allFinite()) return false;
  next = std::move(extrapolated);
  return true;
}

}  // namespace voussoir
