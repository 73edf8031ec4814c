#include "core/tna/horizontal_equilibrium.h"

#include <algorithm>
#include <chrono>

#include "core/bestfit/least_squares_reciprocal.h"
#include "core/bestfit/parallel_projector.h"

namespace voussoir {

HorizontalResult horizontal_equilibrium(const Eigen::MatrixX2d& plan, const std::vector<std::vector<int>>& faces,
                                        const Eigen::MatrixX2i& edges, const std::vector<bool>& supported,
                                        const HorizontalOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  HorizontalResult result;
  result.topology = force_diagram_topology(static_cast<int>(plan.rows()), faces, edges, supported);
  result.plan = plan;
  result.force_diagram = initial_force_diagram(result.topology, plan, faces, edges);
  // With alpha = 100 the form diagram stays, so the parallel force diagram
  // nearest the start is one projection (core/bestfit/parallel_projector.h).
  // It is taken when it turns no edge over (no tension); the iteration then
  // has nothing left to do.
  if (options.alpha == 100) {
    const Eigen::MatrixX2d projected = ParallelProjector(result.topology, plan, edges).project(result.force_diagram);
    if (projected.allFinite() &&
        reciprocal_force_densities(result.topology, plan, projected, edges).minCoeff() >= 0)
      result.force_diagram = projected;
  }

  LeastSquaresReciprocalOptions reciprocal;
  reciprocal.beta = 1 - options.alpha / 100;
  reciprocal.tolerance_deg = options.tolerance_deg;
  reciprocal.max_iterations = options.max_iterations;
  reciprocal.hold_supports = true;
  reciprocal.held_vertices = options.fixed;
  reciprocal.progress = options.progress;
  const LeastSquaresReciprocal parallelise(result.topology, edges, supported, reciprocal);
  const LeastSquaresReciprocalResult run = parallelise.run(result.plan, result.force_diagram);

  result.success = run.success;
  result.cancelled = run.cancelled;
  result.message = run.message;
  result.iterations = run.iterations;
  result.max_angle_deg = run.max_angle_deg;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.largest_plan_move = (result.plan - plan).rowwise().norm().maxCoeff();
  // Dual edges too short to have a direction carry no force (the angle test
  // counts them as parallel): their q is 0, never a round-off below it.
  result.force_densities = reciprocal_force_densities(result.topology, result.plan, result.force_diagram, edges);
  double longest = 0;
  Eigen::VectorXd dual_lengths = Eigen::VectorXd::Zero(edges.rows());
  for (Eigen::Index e = 0; e < edges.rows(); ++e) {
    if (!result.topology.in_form[e]) continue;
    dual_lengths(e) = (result.force_diagram.row(result.topology.dual_edges(e, 1)) -
                       result.force_diagram.row(result.topology.dual_edges(e, 0))).norm();
    longest = std::max(longest, dual_lengths(e));
  }
  for (Eigen::Index e = 0; e < edges.rows(); ++e)
    if (dual_lengths(e) <= 1e-8 * longest) result.force_densities(e) = 0;
  return result;
}

}  // namespace voussoir
