#pragma once
// Best-fit self-supporting surface to a target height field (Panozzo et al.
// 2013 Sec. 5, Panozzo Eq. 11-20 and the Appendix).
//   1. Gamma* from Gamma_+ (rotated face barycentres) and least-squares
//      reciprocal diagrams until every pair is parallel (Sec. 5.1, Panozzo Eq. 11-13);
//      w_e = e*_e . e_e / |e_e|^2 (Lemma 1).
//   2. Scale fit (Panozzo Eq. 15-17, exact): w <- w / r, Gamma* <- Gamma* / r.
//   3. Descent on f(w) = |z(w) - H(V(w))|^2 (Panozzo Eq. 18-20) with the analytic
//      gradient (one adjoint solve with the kept factorisation, Appendix) and a
//      backtracking (Armijo) line search, reciprocity kept at every step:
//      - ReciprocalLBFGS (default) and GaussNewton: Gamma held, Gamma* moved
//        inside the subspace where every edge pair stays parallel
//        (parallel_projector.h), so every iterate is exactly reciprocal; the
//        direction is a truncated-CG Gauss-Newton step (J v and J^T u cost one
//        solve each with the kept factorisation) or an L-BFGS direction on the
//        projected gradient; steps keep every w >= 0 (active set: an edge
//        reaching zero force is held by a rank-one downdate of the projector,
//        released when its Lagrange multiplier in the subspace is negative,
//        one edge at a time). The
//        default L-BFGS ends with a short Gauss-Newton polish (at most
//        gauss_newton_polish passes, stopped when a step gains < 0.1% of f).
//      - CeresLineSearch: the same subspace and gradient, minimised by Ceres'
//        line-search minimizer (ceres_descent.h; L-BFGS with a Wolfe line
//        search); w >= 0 by a quadratic penalty raised over outer rounds,
//        between which the loads are refreshed; then the active-set descent
//        below: lbfgs_steps_between_polishes L-BFGS steps if Ceres left edges
//        in tension, and the Gauss-Newton polish (gauss_newton_polish).
//      - GradientDescent (the paper's): w <- w - lambda grad f (Panozzo Eq. 20), then
//        one least-squares diagram iteration towards |e*| = w |e| (Panozzo Eq. 22);
//        w stays the state, the diagrams follow approximately.
//      Loads (rho x Voronoi area on the surface, or in plan) are held fixed
//      within a step and refreshed between steps.
//   4. Last pass: after the paper's descent, least-squares diagrams towards w
//      (at most 200 iterations). Then, for every method, the exact scale fit
//      again and a fixed point of z -> loads(z) -> z in which the plan of the
//      unsupported vertices is put in exact horizontal equilibrium for w (Panozzo Eq. 3,
//      one solve with the matrix of Panozzo Eq. 14; after L-BFGS / Gauss-Newton this
//      only removes round-off), so Panozzo Eq. 1 holds to round-off with the loads of
//      the result. After the paper's descent Gamma* is then integrated from
//      w_e e_e, reciprocal to round-off wherever Panozzo Eq. 3 closes.
// Bad input (no support, a part of the form diagram with no support) throws
// InputError; numerical failure (diagrams that do not become reciprocal, a
// non-positive scale, loads that do not settle, a singular system, a fit
// farther than max_hausdorff_normalized, a target whose open edge is straight
// under load unless allow_approximate) is reported in the result.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/bestfit/ceres_descent.h"
#include "core/bestfit/descent_stop.h"
#include "core/bestfit/force_diagram.h"
#include "core/bestfit/hausdorff_distance.h"
#include "core/bestfit/height_target.h"
#include "core/bestfit/least_squares_reciprocal.h"
#include "core/vertex_loads.h"

namespace voussoir {

// CeresLineSearch: Ceres' line-search minimizer (L-BFGS, Wolfe) on the same
// parallel subspace, w >= 0 by a quadratic penalty raised over outer rounds,
// loads refreshed between rounds (ceres_descent.h), then the active-set
// Gauss-Newton polish (after a short active-set L-BFGS phase when Ceres left
// edges in tension).
// MovingPlan: the plan follows the force densities (moving_plan_descent.h).
// Automatic: MovingPlan when Gamma has fewer than kMovingPlanEdgesPerVertex
// edges per unsupported vertex (quad-dominant: E ~ 2V, so with Gamma held its
// reciprocal diagrams have almost no freedom), else ReciprocalLBFGS.
enum class DescentMethod { GaussNewton, ReciprocalLBFGS, GradientDescent, CeresLineSearch, MovingPlan, Automatic };
constexpr double kMovingPlanEdgesPerVertex = 2.5;

struct BestFitOptions {
  double load_density = 1;  // rho: material density x thickness
  DualArea area_kind = DualArea::Voronoi;
  AreaMeasure area_measure = AreaMeasure::Surface;
  LeastSquaresReciprocalOptions reciprocal;  // beta 0.01, 0.01 degrees
  DescentMethod method = DescentMethod::Automatic;  // GaussNewton: fewer, dearer steps
  // MovingPlan: mu of the plan term mu |V_U - V_+|^2 (Gamma_+ the given form
  // diagram). Without it the plan collapses towards the supports; mu = 3
  // measured best over the seven force-flow examples (mu = 1: saddle d_H
  // 0.058, Stairs (t) 0.085; mu = 3: 0.030, 0.065; mu = 10: 0.020, 0.081,
  // Bumps 0.0061 -> 0.0073), since open-edge vertices pulled inwards uncover the target.
  double plan_weight = 3;
  int max_iterations = 300;
  int cg_iterations = 40;  // Gauss-Newton: most CG iterations per step
  // ReciprocalLBFGS: after the L-BFGS steps (budget spent or stalled), at most
  // this many truncated-CG Gauss-Newton passes from where they stopped (0:
  // none); the polish stops early at a step that lowers f by less than
  // polish_relative_decrease (adaptive: it runs only while it pays).
  int gauss_newton_polish = 60;
  double polish_relative_decrease = 1e-3;
  // Alternations L-BFGS -> polish (1: one polish, then stop). More cycles fit
  // the stairs closer but cost ~2x (docs/performance.md).
  int polish_cycles = 1;
  int lbfgs_steps_between_polishes = 100;
  // Active set of w >= 0: an edge reaching zero force is held by a rank-one
  // downdate of the parallel projector; after this many downdates it is
  // refactorised (0: refactorise at every change).
  int max_projector_updates = 32;
  double relative_tolerance = 1e-10;  // stop when a step lowers f by less than this fraction
  double absolute_tolerance = 1e-20;  // stop when f falls below this fraction of f after the scale fit
  double final_tolerance_deg = 1e-4;  // least-squares diagrams in the last pass
  bool exact_horizontal_equilibrium = true;  // the last pass's plan correction
  double hausdorff_spacing = 0;  // <= 0: 1/400 of the bounding-box diagonal
  int target_subdivisions = 4;   // a function target is sampled on Gamma_+ split k x k
  // > 0: a result farther than this from the target (d_H / diagonal) is a
  // failure: the target cannot stand as given (e.g. a level open edge).
  double max_hausdorff_normalized = 0;
  // A target with an open-edge chain that is straight under load (straight in
  // plan and in 3D, or sagging; straight_open_edges.h) cannot stand for any
  // finite force density: by default that is a failure (the closest surface is
  // reported in the message); true accepts it with status "approximate".
  bool allow_approximate = false;
  // Between iterations of every stage ("least-squares reciprocal diagrams",
  // "descent", "last pass"); returning false stops with success = false,
  // cancelled = true and message cancelled_message() (core/progress.h).
  ProgressCallback progress;
  // CeresLineSearch: rounds, barrier, direction and line search
  // (max_iterations and progress are taken from the fields above).
  CeresDescentOptions ceres;
  // When the descent has converged (descent_stop.h): f gained less than 0.3 %
  // over 50 steps at one active set; d_H measured every stop.hausdorff_every
  // steps (0: off).
  // best_fit sets stop.distance.
  DescentStopOptions stop;
};

struct BestFitInput {
  Eigen::MatrixX2d plan;                 // #V by 2: Gamma_+
  std::vector<std::vector<int>> faces;   // CCW in plan
  Eigen::MatrixX2i edges;                // #E by 2
  std::vector<int> supports;
  const HeightTarget* target = nullptr;
  // The target surface for d_H; when empty, the target function sampled on
  // Gamma_+ with every triangle split into target_subdivisions^2.
  TriangleMesh target_surface;
};

struct BestFitResult {
  bool success = false;
  bool cancelled = false;              // stopped because options.progress returned false (core/progress.h)
  std::string message;
  // "self-supporting fit" when the target can stand as far as the checks see;
  // "approximate: target cannot stand: ..." when allow_approximate accepted it.
  std::string status;
  int straight_open_edge_vertices = 0;  // vertices of open-edge chains straight under load
  double straight_open_edge_deviation = 0;  // largest |z - H| of the result there
  Eigen::MatrixX3d vertices;        // #V: final plan and heights
  Eigen::VectorXd force_densities;  // #E (0 on supported edges)
  ForceDiagramTopology topology;
  Eigen::MatrixX2d force_diagram;   // #D by 2 Gamma* vertices
  Eigen::VectorXd target_heights;   // #V H at the final plan
  Eigen::VectorXd loads;            // #V F_i
  double scale = 1;                 // first scale fit's r
  int reciprocal_iterations = 0;    // least-squares diagram iterations of step 1
  int iterations = 0;               // descent steps
  int descent_evaluations = 0;      // CeresLineSearch: objective evaluations (one factorisation each)
  int raised_edges = 0;             // CeresLineSearch: starting edges raised into compression
  int tension_edges = 0;            // CeresLineSearch: edges Ceres left in tension (the polish removes it)
  std::string descent_termination;  // CeresLineSearch: Ceres' message of the last round
  int active_set_changes = 0;       // edges held at zero force or released (projector rebuilt)
  DescentMethod method_used = DescentMethod::ReciprocalLBFGS;  // Automatic resolved
  double largest_plan_move = 0;     // MovingPlan: largest plan distance from Gamma_+ after the descent
  int final_reciprocal_iterations = 0;
  double initial_energy = 0, final_energy = 0;  // f after the first scale fit / at the end
  double reciprocal_max_angle_deg = 0;
  double max_relative_residual = 0;
  double hausdorff = 0, hausdorff_normalized = 0;
  // Which figures above were measured: on the result, or on the state a
  // failure reached (the angle once Gamma* exists, d_H and the worst vertex
  // once there are heights; the residual on the result only). A figure not
  // measured is never reported.
  bool angle_measured = false, surface_measured = false, residual_measured = false;
  // Why the descent stopped (descent_stop.h): converged_gain, stationary,
  // step_limit, ...; failed or cancelled when a stage failed or was cancelled
  // before its end. converged: is_converged(stop_reason).
  StopReason stop_reason = StopReason::Failed;
  bool converged = false;
  double window_gain = -1;  // relative gain of f over the last window_steps steps (-1: fewer steps)
  int window_steps = 0;     // options.stop.window
  int worst_vertex = -1;            // unsupported vertex farthest from its target height
  double worst_deviation = 0;       // |z - H| there
  double seconds = 0;                // everything, figures included
  double fit_seconds = 0;            // steps 1-4 (what Panozzo Table 1's T_bestfit times)
  double reciprocal_seconds = 0;     // step 1
  double figures_seconds = 0;        // residual, angle and the sampled Hausdorff distance
};

// Throws InputError for input that cannot describe a standing structure (no
// support, an unsupported part with no support, malformed diagrams). Returns
// success = false with a plain message when a numerical stage fails.
BestFitResult best_fit(const BestFitInput& input, const BestFitOptions& options = {});

// The figures a result (or a failure) measured, for messages: the angle,
// d_H and the residual only where measured, then the descent steps, why the
// descent stopped and the least-squares iterations.
std::string reached_figures(const BestFitResult& result);

// "" unless the descent stopped at its step limit; then a line saying so,
// with the gain of f over the last window_steps steps.
std::string step_limit_summary(const BestFitResult& result);

// The target function sampled on a plan triangulation split k x k per triangle.
TriangleMesh sample_target_surface(const HeightTarget& target, const Eigen::MatrixX2d& plan,
                                   const std::vector<std::vector<int>>& faces, int subdivisions);

}  // namespace voussoir
