#include "core/power/weight_fit_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

namespace voussoir {
namespace {

// A figure for a message: 3 significant digits (std::to_string prints 1e-9 as 0.000000).
std::string figure(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

}  // namespace

// Excluded vertices inside a triangle get a weight that keeps them hidden:
// their lifted point (p, (|p|^2 - w) / 2) a little above the plane of the
// triangle's lifted corners (1% of the mean squared edge length).
void hide_excluded_vertices(const Eigen::MatrixX2d& plan, const Eigen::MatrixX3i& F, const std::vector<int>& excluded,
                            double mean_squared_length, Eigen::VectorXd& weights) {
  for (int v : excluded) {
    const Eigen::Vector2d p = plan.row(v).transpose();
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
      const Eigen::Vector2d a = plan.row(F(f, 0)), b = plan.row(F(f, 1)), c = plan.row(F(f, 2));
      const double area = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
      const double beta = ((p - a).x() * (c - a).y() - (p - a).y() * (c - a).x()) / area;
      const double gamma = ((b - a).x() * (p - a).y() - (b - a).y() * (p - a).x()) / area;
      const double alpha = 1 - beta - gamma;
      if (alpha < -1e-12 || beta < -1e-12 || gamma < -1e-12) continue;
      auto lifted = [&](int corner) {
        const int k = F(f, corner);
        return 0.5 * (plan.row(k).squaredNorm() - weights(k));
      };
      const double plane = alpha * lifted(0) + beta * lifted(1) + gamma * lifted(2);
      weights(v) = p.squaredNorm() - 2 * plane - 0.01 * mean_squared_length;
      break;
    }
  }
}

// The fitted segment tuples (a_k, b_k, h_k) from the scaled offsets, with
// each segment's plane misfit; then the stars of the open segment edges
// measured to (a_k, b_k) (hodge_star_cotan leaves them at the bisector's foot).
void report_segments(const Eigen::MatrixX2d& plan, const TriangleEdgeTopology& topology,
                     const BoundaryConditions& conditions, const ScaledFit& fit,
                     const std::vector<double>& scaled_parameters, WeightsFromMeshResult& result) {
  const int num_vertices = static_cast<int>(plan.rows());
  for (int k = 0; k < static_cast<int>(conditions.segments.size()); ++k) {
    const BoundarySegment& segment = conditions.segments[k];
    BoundarySegment fitted = segment;
    fitted.plane_misfit = 0;
    fitted.a = segment.a + fit.point_unit * scaled_parameters[num_vertices + 3 * k];
    fitted.b = segment.b + fit.point_unit * scaled_parameters[num_vertices + 3 * k + 1];
    fitted.h = segment.h + fit.weight_unit * scaled_parameters[num_vertices + 3 * k + 2];
    for (int v : segment.vertices)
      fitted.plane_misfit = std::max(fitted.plane_misfit,
                                     std::abs(0.5 * (plan.row(v).squaredNorm() - result.weights(v)) -
                                              fitted.a * plan(v, 0) - fitted.b * plan(v, 1) - fitted.h));
    result.max_segment_plane_misfit = std::max(result.max_segment_plane_misfit, fitted.plane_misfit);
    result.segments.push_back(fitted);
  }
  for (int e = 0; e < static_cast<int>(topology.edges.rows()); ++e) {
    const int k = conditions.edge_segment[e];
    if (k < 0) continue;
    const Eigen::Vector2d p_i = plan.row(topology.edges(e, 0)).transpose(), p_j = plan.row(topology.edges(e, 1)).transpose();
    const Eigen::Vector2d edge = p_j - p_i, perpendicular(-edge.y(), edge.x());
    const Eigen::Vector2d point(result.segments[k].a, result.segments[k].b);
    const double sign = topology.edge_triangles(e, 0) >= 0 ? 1.0 : -1.0;
    result.hodge_stars(e) += sign * (p_i - point).dot(perpendicular) / edge.squaredNorm();
  }
}

// Star bounds over the constrained edges and the equilibrium residuals of
// the fitted stars (Liu Eq. 5 directly, not the scaled rows).
void report_fit_quality(const TriangleEdgeTopology& topology, const Eigen::VectorXd& z, const Eigen::VectorXd& loads,
                        const std::vector<int>& unsupported, const std::vector<double>& multipliers,
                        double load_scale, WeightsFromMeshResult& result) {
  const int num_edges = static_cast<int>(topology.edges.rows());
  result.min_hodge_star = std::numeric_limits<double>::infinity();
  for (int e = 0; e < num_edges; ++e) {
    if (!result.constrained[e]) continue;
    result.min_hodge_star = std::min(result.min_hodge_star, result.hodge_stars(e));
    result.constraint_violation = std::max(result.constraint_violation, -result.hodge_stars(e));
    result.num_active_edges += multipliers[e] > 0;
  }
  if (!std::isfinite(result.min_hodge_star)) result.min_hodge_star = 0;
  Eigen::VectorXd residual = -loads;
  for (int e = 0; e < num_edges; ++e) {
    const int i = topology.edges(e, 0), j = topology.edges(e, 1);
    residual(i) += result.hodge_stars(e) * (z(i) - z(j));
    residual(j) += result.hodge_stars(e) * (z(j) - z(i));
  }
  double load_squares = 0;
  for (int i : unsupported) {
    result.objective += residual(i) * residual(i);
    load_squares += loads(i) * loads(i);
    result.max_equilibrium_residual = std::max(result.max_equilibrium_residual, std::abs(residual(i)));
  }
  result.relative_objective = load_squares > 0 ? result.objective / load_squares : result.objective;
  result.max_relative_equilibrium_residual = result.max_equilibrium_residual / load_scale;
}

// success and message from the figures (a negative star is never a success).
void set_status(bool converged, const WeightsFromMeshOptions& options, WeightsFromMeshResult& result) {
  if (result.constraint_violation > 0) {
    result.message = "after " + std::to_string(result.outer_iterations) + " updates, " +
                     "the Hodge star is still negative on some edge (min " + figure(result.min_hodge_star) +
                     "): the triangulation may not be regular for any weights";
  } else if (!converged && result.message.empty()) {
    result.message = "the augmented-Lagrangian loop did not converge in " +
                     std::to_string(options.max_outer_iterations) + " updates (max relative residual " +
                     figure(result.max_relative_equilibrium_residual) + ", min Hodge star " +
                     figure(result.min_hodge_star) + ")";
  } else if (converged) {
    result.success = true;
    result.reproduced = result.max_relative_equilibrium_residual <= options.reproduction_tolerance;
    result.message =
        result.reproduced
            ? "the mesh is reproduced (max relative residual " + figure(result.max_relative_equilibrium_residual) +
                  "): its triangulation is regular for the fitted weights"
            : "the mesh is not reproduced: no weights keep this triangulation and balance these loads (Liu et al. "
              "2013 Sec. 3.3); nearest regular fit, max relative residual " +
                  figure(result.max_relative_equilibrium_residual) + " (relative objective " +
                  figure(result.relative_objective) + "), " + std::to_string(result.num_active_edges) +
                  " edges held at star = 0";
  }
}

}  // namespace voussoir
