#include "core/processing/weighted_edge_flips.h"

#include "core/power/lawson_flips.h"

namespace voussoir {

WeightedEdgeFlipsResult flip_to_locally_regular(const Eigen::MatrixX2d& V, const Eigen::VectorXd& w,
                                                Eigen::MatrixX3i& F, double tolerance, int max_flips) {
  Eigen::MatrixX3i neighbor;
  return flip_to_locally_regular(V, w, F, neighbor, tolerance, max_flips);
}

WeightedEdgeFlipsResult flip_to_locally_regular(const Eigen::MatrixX2d& V, const Eigen::VectorXd& w,
                                                Eigen::MatrixX3i& F, Eigen::MatrixX3i& neighbor, double tolerance,
                                                int max_flips) {
  const LawsonLocalTest test = LawsonLocalTest::quad_side(tolerance);
  LawsonFlipMesh mesh = neighbor.rows() == F.rows() ? LawsonFlipMesh(V, w, F, neighbor, test)
                                                    : LawsonFlipMesh(V, w, F, test);
  long long flips = 0;
  const long long budget = max_flips >= 0 ? max_flips : 50 * static_cast<long long>(F.rows()) + 1000;
  const LawsonRun run = mesh.run(LawsonOrder::triangle_stack, budget, flips);
  F = mesh.triangles();
  neighbor = mesh.neighbors();
  WeightedEdgeFlipsResult result;
  result.flips = static_cast<int>(flips);
  if (run.budget_ran_out) return result;
  // Every edge was examined and every edge around a flip re-examined, so only
  // a blocked one can be left.
  if (run.any_blocked) result.blocked_edges = mesh.non_regular_edges();
  result.success = result.blocked_edges.empty();
  return result;
}

}  // namespace voussoir
