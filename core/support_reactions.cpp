#include "core/support_reactions.h"

#include <algorithm>

namespace voussoir {

SupportReactionsResult support_reactions(const Eigen::MatrixX3d& vertices, const Eigen::MatrixX2i& edges,
                                         const Eigen::VectorXd& force_densities, const Eigen::VectorXd& loads,
                                         const std::vector<bool>& supported) {
  const Eigen::Index n = vertices.rows();
  // net.row(i): the force of the bars and the load on vertex i.
  Eigen::MatrixX3d net = Eigen::MatrixX3d::Zero(n, 3);
  for (Eigen::Index e = 0; e < edges.rows(); ++e) {
    const int i = edges(e, 0), j = edges(e, 1);
    const Eigen::RowVector3d push = force_densities(e) * (vertices.row(i) - vertices.row(j));
    net.row(i) += push;
    net.row(j) -= push;
  }
  SupportReactionsResult result;
  if (loads.size() == n) {
    net.col(2) -= loads;
    result.total_load = loads.sum();
  }
  result.reactions = Eigen::MatrixX3d::Zero(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (supported[static_cast<size_t>(i)]) {
      result.reactions.row(i) = -net.row(i);
      result.total_reaction -= net.row(i).transpose();
      ++result.num_supports;
    } else {
      result.max_unsupported_residual = std::max(result.max_unsupported_residual, net.row(i).norm());
    }
  }
  return result;
}

}  // namespace voussoir
