#pragma once
// Power weights that fit a given self-supporting mesh (Liu et al. 2013,
// Sec. 3.4 "Computing power weights from a self-supporting mesh", Liu Eq. 15):
//
//   min_W  sum_{unsupported i} ( sum_{j ~ i} star_ij(W) (z_i - z_j) - F_i )^2
//   s.t.   star_ij(W) >= 0 on every interior edge,
//
// with star(W) = star0 + J W the Hodge star of Liu Eq. 5 (affine in W), so this
// is a convex QP. Horizontal equilibrium holds by construction (the power
// cells close); the objective is the vertical disequilibrium, and the
// inequalities keep the input triangulation regular for the fitted weights.
//
// Solver: augmented_lagrangian_fit.h (multipliers of the star inequalities,
// a growing penalty, semismooth Newton steps with an exact line search) on
// the rows of weight_fit_qp.h. The constraint is enforced with a tiny margin,
// star >= margin_scale * margin, so that round-off never leaves a negative
// Hodge star in the result.
//
// Gauge: star is unchanged by W -> W + a + b.p (a shift of the weights and
// a translation of the power diagram), so besides the one fixed weight of
// the paper, two more vertices (non-collinear with it) keep their initial
// weights; this changes neither the objective nor the constraints.
//
// Boundary segments (Liu Sec. 3.4, Sec. 5; core/power/boundary_conditions.h):
// unsupported boundary vertices must be concave (an unsupported convex one is
// an InputError naming it). Each segment k adds variables (a_k, b_k, h_k) and
// the equality constraints (|p|^2 - w_v) / 2 = a_k x_v + b_k y_v + h_k at its
// vertices (supported ends included: segments meeting at a support share its
// lifted point), imposed in the same augmented Lagrangian; its open boundary
// edges get star >= 0 and enter equilibrium with the dual edge ending at
// (a_k, b_k), as in mesh_from_weights. Vertices in no triangle (hidden) are
// left out. Supported vertices may lie anywhere, including around holes.
//
// Inputs
//   vertices  #V by 3 (x, y plan; z the mesh heights)
//   F         #F by 3 CCW triangles (the triangulation to keep)
//   supported #V flags
//   loads     #V vertical loads F_i (positive downward), read at unsupported vertices
// Outputs: #V weights, the #E Hodge stars (aligned with triangle_edge_topology(F).edges)
// and the report below.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/scene_fields.h"

namespace voussoir {

struct WeightsFromMeshOptions {
  int fixed_vertex = 0;              // its weight is fixed (shift invariance)
  Eigen::VectorXd initial_weights;   // #V start (and values of the pinned vertices); empty: zeros
  // Fitted stars satisfy star >= star_margin * force_density_scale, where
  // force_density_scale = median over unsupported i of |F_i| / sum_j |z_i - z_j|.
  double star_margin = 1e-8;
  int max_outer_iterations = 60;     // augmented-Lagrangian updates
  int max_newton_steps = 100;        // semismooth Newton steps (one Ceres evaluation each) per update
  // Proximal term (proximal_weight / 2) |u - u_previous|^2 on the scaled
  // weights (augmented_lagrangian_fit.h): keeps each Gauss-Newton system positive definite
  // (the fit is underdetermined). It also slows the outer loop: every
  // update is a proximal-point step, which cuts an error component of
  // Hessian eigenvalue mu only by proximal / (proximal + mu), so it is tiny
  // (docs/power-diagrams.md, "Defaults of weights_from_mesh").
  double proximal_weight = 1e-14;
  // Used instead when the mesh has unsupported boundary segments.
  double proximal_weight_with_segments = 1e-14;
  double initial_penalty = 10;       // in the normalised units (loads / load scale, stars / star scale)
  double penalty_growth = 10;
  double max_penalty = 1e6;        // larger penalties only spoil the conditioning
  // Stop when the worst violation of star >= margin is below this (in star
  // scale units) and the objective changed by less than objective_tolerance
  // (relative) in the last update.
  // At max_penalty, a violation that an update no longer cuts by 4x counts as
  // feasible below star_margin / 2 (tied stars at the margin; docs/power-diagrams.md).
  double constraint_tolerance = 1e-10;  // 1% of the margin: stars stay >= 0.99 margin
  double objective_tolerance = 1e-10;
  // and the KKT stationarity |grad f - sum_e lambda_e grad g_e|, relative to
  // the larger of the two gradients, is below this (or below the ratio that
  // round-off leaves at the current penalty, kkt_residual's resolution).
  double kkt_tolerance = 1e-7;
  // The mesh counts as reproduced (and the loop stops) when every
  // equilibrium residual is within this of the largest load and every star
  // is >= star_margin / 2 (> 0). The margin alone leaves residuals of its
  // order where the mesh has stars of 0, so this must be well above star_margin.
  double reproduction_tolerance = 1e-6;
  bool verbose = false;              // print Ceres progress
};

struct WeightsFromMeshResult {
  bool success = false;           // no negative star and the outer loop converged
  // Every equilibrium residual within reproduction_tolerance of the largest
  // load: the mesh is reproduced. When false on success, no weights keep the
  // triangulation and balance the loads; the weights are the nearest fit.
  bool reproduced = false;
  std::string message;
  Eigen::VectorXd weights;        // #V
  Eigen::MatrixX2i edges;         // #E by 2 (triangle_edge_topology(F).edges)
  Eigen::VectorXd hodge_stars;    // #E Liu Eq. 5 with the fitted weights (force densities)
  std::vector<bool> constrained;  // #E: interior edges (the ones with star >= 0 imposed)
  std::vector<int> pinned_vertices;  // fixed_vertex and the two gauge vertices
  // Vertices in no triangle (hidden vertices): not fitted; when inside a
  // triangle their weight is set to keep them hidden (lifted point 1% of the
  // mean squared edge length above that triangle's lifted plane).
  std::vector<int> excluded_vertices;
  double objective = 0;           // sum_i residual_i^2, in load units squared
  double relative_objective = 0;  // objective / sum_i F_i^2
  double max_equilibrium_residual = 0;           // max_i |residual_i|
  double max_relative_equilibrium_residual = 0;  // max_i |residual_i| / max_i |F_i|
  double constraint_violation = 0;  // max_e max(0, -star_e) over constrained edges
  double min_hodge_star = 0;        // min_e star_e over constrained edges
  double force_density_scale = 0;   // see WeightsFromMeshOptions::star_margin
  double kkt_residual = 0;          // relative KKT stationarity at the last update
  int num_active_edges = 0;         // constrained edges at the margin (positive multiplier)
  int outer_iterations = 0;
  int newton_steps = 0;             // semismooth Newton steps (Ceres evaluations + numeric Cholesky), summed
  int inner_iterations = 0;         // Ceres Problem::Evaluate calls, summed (= newton_steps)
  double final_penalty = 0;
  double seconds = 0;
  // Boundary segments (Liu Sec. 3.4) with their fitted tuples: every lifted
  // point (p, (|p|^2 - w) / 2) of a segment's vertices (supported ends
  // included, so segments meeting at a support share its lifted point) on
  // z = a x + b y + h; (a, b) is where the open edges' duals end.
  std::vector<BoundarySegment> segments;  // fitted (core/scene_fields.h)
  double max_segment_plane_misfit = 0;
};

// Throws InputError for bad input (sizes, indices, orientation, an
// unsupported boundary vertex, no unsupported vertex, collinear plan).
WeightsFromMeshResult weights_from_mesh(const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& F,
                                        const std::vector<bool>& supported, const Eigen::VectorXd& loads,
                                        const WeightsFromMeshOptions& options = {});

// The objective of the QP for given weights (sum_i residual_i^2), computed
// directly from Liu Eq. 5; used by the tests and the report.
double weights_from_mesh_objective(const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& F,
                                   const std::vector<bool>& supported, const Eigen::VectorXd& loads,
                                   const Eigen::VectorXd& weights);

}  // namespace voussoir
