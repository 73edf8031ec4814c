#include "core/vertical_equilibrium_cache.h"

namespace voussoir {

bool CachedVerticalEquilibriumSolver::analyze_if_changed(int num_vertices, const Eigen::MatrixX2i& edges,
                                                         const std::vector<bool>& supported) {
  if (solver_.analyzed() && supported_ == supported && edges_.rows() == edges.rows() && edges_ == edges) return true;
  solver_.analyze(num_vertices, edges, supported);
  edges_ = edges;
  supported_ = supported;
  ++analyses_;
  return false;
}

}  // namespace voussoir
