#include "core/bestfit/reciprocal_from_force_densities.h"

#include <cmath>
#include <cstdio>

#include "core/bestfit/least_squares_reciprocal.h"
#include "core/input_error.h"

namespace voussoir {

ReciprocalFromForceDensitiesResult reciprocal_from_force_densities(
    const Eigen::MatrixX2d& plan, const std::vector<std::vector<int>>& faces, const Eigen::MatrixX2i& edges,
    const std::vector<bool>& supported, const Eigen::VectorXd& force_densities,
    const ReciprocalFromForceDensitiesOptions& options) {
  ReciprocalFromForceDensitiesResult result;
  if (faces.empty() || edges.rows() == 0 || force_densities.size() != edges.rows()) {
    result.reason = "the scene has no faces or no force densities";
    return result;
  }
  if (!force_densities.allFinite()) {
    result.reason = "some force densities are not finite";
    return result;
  }
  ForceDiagramTopology topology;
  try {
    topology = force_diagram_topology(static_cast<int>(plan.rows()), faces, edges, supported);
  } catch (const InputError& error) {
    result.reason = std::string("its faces do not give a force diagram: ") + error.what();
    return result;
  }
  Eigen::MatrixX2d dual = initial_force_diagram(topology, plan, faces, edges);
  LeastSquaresReciprocal(topology, edges, supported).integrate_force_diagram(plan, dual, force_densities);
  double largest_force = 0, worst_length = 0;
  for (Eigen::Index e = 0; e < edges.rows(); ++e) {
    if (!topology.in_form[e]) continue;
    const double length = (plan.row(edges(e, 1)) - plan.row(edges(e, 0))).norm();
    const double dual_length = (dual.row(topology.dual_edges(e, 1)) - dual.row(topology.dual_edges(e, 0))).norm();
    largest_force = std::max(largest_force, std::abs(force_densities[e]) * length);
    worst_length = std::max(worst_length, std::abs(dual_length - std::abs(force_densities[e]) * length));
  }
  result.max_angle_deg = reciprocal_max_angle_deg(topology, plan, dual, edges);
  result.max_relative_length_error = largest_force > 0 ? worst_length / largest_force : 0;
  if (!dual.allFinite() || !(result.max_angle_deg <= options.tolerance_deg) ||
      !(result.max_relative_length_error <= options.relative_length_tolerance)) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "the plan is not in horizontal equilibrium under these force densities (pairs up to %.3g deg apart, "
                  "lengths off by %.2g of the largest force)",
                  result.max_angle_deg, result.max_relative_length_error);
    result.reason = text;
    return result;
  }
  result.reciprocal = true;
  result.diagram = force_diagram_field(topology, dual);
  return result;
}

}  // namespace voussoir
