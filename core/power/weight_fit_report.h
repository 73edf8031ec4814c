#pragma once
// From the solved weight fit to its result (weights_from_mesh.h, Liu et al.
// 2013 Sec. 3.4): weights that keep excluded vertices hidden, the fitted
// boundary-segment tuples (a_k, b_k, h_k) with their plane misfits, the star
// bounds and equilibrium residuals of the fitted stars, and the status.
// No solver here: augmented_lagrangian_fit.h runs the augmented-Lagrangian fit.

#include <Eigen/Core>
#include <vector>

#include "core/power/boundary_conditions.h"
#include "core/power/hodge_star.h"
#include "core/power/weight_fit_qp.h"
#include "core/power/weights_from_mesh.h"

namespace voussoir {

// Excluded vertices inside a triangle get a weight that keeps them hidden:
// their lifted point a little above the plane of the triangle's lifted corners
// (1% of the mean squared edge length).
//   plan #V by 2, F #F by 3, excluded vertex indices; weights #V, updated.
void hide_excluded_vertices(const Eigen::MatrixX2d& plan, const Eigen::MatrixX3i& F, const std::vector<int>& excluded,
                            double mean_squared_length, Eigen::VectorXd& weights);

// The fitted segment tuples from the scaled offsets (parameters after the #V
// scaled weights), each segment's plane misfit, and the stars of the open
// segment edges measured to (a_k, b_k). Needs result.weights and result.hodge_stars.
void report_segments(const Eigen::MatrixX2d& plan, const TriangleEdgeTopology& topology,
                     const BoundaryConditions& conditions, const ScaledFit& fit,
                     const std::vector<double>& scaled_parameters, WeightsFromMeshResult& result);

// Star bounds over the constrained edges, active edges (multiplier > 0) and the
// equilibrium residuals of the fitted stars at the unsupported vertices
// (Liu Eq. 5 directly, not the scaled rows). z #V heights, loads #V.
void report_fit_quality(const TriangleEdgeTopology& topology, const Eigen::VectorXd& z, const Eigen::VectorXd& loads,
                        const std::vector<int>& unsupported, const std::vector<double>& multipliers,
                        double load_scale, WeightsFromMeshResult& result);

// success, reproduced and message from the figures (a negative star is never
// a success; reproduced: the residuals within options.reproduction_tolerance).
void set_status(bool converged, const WeightsFromMeshOptions& options, WeightsFromMeshResult& result);

}  // namespace voussoir
