#pragma once
// Stress-potential remeshing (Liu et al. 2013, Sec. 4.3, Eq. 9-14): move the
// interior plan vertices so that the polyhedral stress potential Phi matches a
// smooth Phi_0 (a generalised optimal Delaunay triangulation), keeping the
// shape's stress field and usually lowering the force densities.
//
//   (a) interior vertex update, Liu Eq. 14:
//         p_i' = sum_j |T_j| c_j / sum_j |T_j| + grad w_0(p_i) / 2
//       over the triangles T_j of the one-ring, c_j their weighted circumcentres;
//   (b) w_i' = w_0(p_i') (Liu Eq. 10) at every vertex;
//   (c) regular triangulation update (edge flips from the previous one);
//   (d) stop when max_i |p_i' - p_i| + |w_i' - w_i| < 1e-4 L, L the diagonal of
//       the plan bounding box (for the step taken and for the plain step from the
//       same positions, so an accelerated iteration stops where the plain one would);
//   (e) loads from the piecewise-linear pressure of the initial mesh M^0,
//       F(p) interpolating F_i^0 / A(p_i^0) (A: one-ring area), F_i = A(p_i) F(p_i),
//       then heights from vertical equilibrium (Liu Eq. 2).
// Phi_0 is analytic or the butterfly-subdivided Phi of the input weights
// (core/processing/stress_potential.h). Boundary and supported vertices stay.
// A step that would fold a triangle is shortened for the vertices involved.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/processing/stress_potential.h"
#include "core/progress.h"

namespace voussoir {

struct StressPotentialRemeshingOptions {
  std::optional<QuadraticPotential> analytic_potential;  // empty: butterfly-subdivided Phi of the input weights
  int subdivision_levels = 2;
  int max_iterations = 300;
  double movement_threshold = 1e-4;   // times the bounding-box diagonal L
  // Step of Liu Eq. 14 measured in the metric of Phi_0: p' = p + (Hess Phi_0)^-1 (mean c - grad Phi_0)
  // (identical to Liu Eq. 14 for Phi_0 = |p|^2 / 2, same fixed points); otherwise the
  // step is Liu Eq. 14 scaled by 1 / (largest Hessian eigenvalue) so stiff potentials do not overshoot.
  bool metric_preconditioning = true;
  // Anderson acceleration of the fixed-point iteration (a)-(c) over the last
  // anderson_memory steps (Walker & Ni 2011), restarted whenever the triangulation
  // flips, a step is shortened, or the plain step grows; same fixed points. 0: the
  // plain iteration with per-vertex relaxation (about 2x more iterations).
  int anderson_memory = 5;
  ProgressCallback progress;  // after every iteration; returning false cancels (core/progress.h)
};

// Why the iterations ended; the message says the same for people.
enum class RemeshingStop {
  Converged,         // step (d): the movement fell below the threshold
  IterationLimit,    // max_iterations taken, the movement still above it
  InputHidesVertex,  // w_0(p_i) on the input plan hides a vertex: nothing was iterated
  StepHidesVertex,   // no shortened step keeps every vertex
  Cancelled,         // options.progress returned false (core/progress.h)
};

struct StressPotentialRemeshingResult {
  bool success = false;               // stop == Converged and heights_solved
  bool cancelled = false;             // stop == Cancelled
  RemeshingStop stop = RemeshingStop::IterationLimit;
  bool heights_solved = false;        // vertical equilibrium gave the heights (step (e); not tried when stopped early)
  std::string message;                // why it failed, for people (stop, then "heights: ..." when they failed)
  // InputHidesVertex: only the message and the flips. Cancelled: positions,
  // weights and triangles of the last iterate, the
  // input's figures (initial_*, *_before) and the counters; edges,
  // force_densities, loads, heights and the *_after figures are left empty / 0.
  Eigen::MatrixX2d positions;         // #V by 2 new plan positions
  Eigen::VectorXd weights;            // #V
  Eigen::MatrixX3i triangles;         // #F by 3
  Eigen::MatrixX2i edges;             // #E by 2
  Eigen::VectorXd force_densities;    // #E
  Eigen::VectorXd loads;              // #V (step (e))
  Eigen::VectorXd heights;            // #V
  Eigen::VectorXd initial_force_densities;  // #E0 of the input (after w = w_0(p))
  Eigen::MatrixX2i initial_edges;
  double mean_interior_force_density_before = 0, mean_interior_force_density_after = 0;
  double max_interior_force_density_before = 0, max_interior_force_density_after = 0;
  double discretization_error_before = 0, discretization_error_after = 0;  // Liu Eq. 11, 3-point quadrature
  double final_movement = 0;          // of the last iteration, over L (step (d), see movement_history)
  // Per iteration: max(movement of the step taken, movement the plain step (a)-(b) would
  // make from the same positions) over L; (d) stops when it is below movement_threshold.
  std::vector<double> movement_history;
  int iterations = 0;
  int total_flips = 0;
  double seconds = 0;
};

// V #V by 2, F #F by 3 CCW regular triangulation, w #V, supported #V flags,
// loads #V (of the initial mesh M^0), heights #V (read at supports).
StressPotentialRemeshingResult stress_potential_remeshing(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F,
                                                          const Eigen::VectorXd& w, const std::vector<bool>& supported,
                                                          const Eigen::VectorXd& loads, const Eigen::VectorXd& heights,
                                                          const StressPotentialRemeshingOptions& options = {});

// Step (e) alone: loads on (V_new, F_new) from the pressure of (V0, F0, loads0).
// Returns #V_new loads A(p_i) F(p_i).
Eigen::VectorXd transfer_loads_piecewise_linear(const Eigen::MatrixX2d& V0, const Eigen::MatrixX3i& F0,
                                                const Eigen::VectorXd& loads0, const Eigen::MatrixX2d& V_new,
                                                const Eigen::MatrixX3i& F_new);

// One-ring areas A(p_i): the sum of the plan areas of the triangles at each vertex. #V.
Eigen::VectorXd one_ring_areas(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F);

// Liu Eq. 11 by the 3-point edge-midpoint rule on every triangle (exact for quadratic Phi_0):
// integral of (Phi_piecewise_linear - Phi_0) over the plan domain.
double stress_potential_discretization_error(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F,
                                             const Eigen::VectorXd& w, const StressPotentialField& phi0);

}  // namespace voussoir
