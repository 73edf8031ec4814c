#pragma once
// Best-fit self-supporting surface to a target height field (Panozzo et al.
// 2013 Sec. 5, Panozzo Eq. 11-20 and the Appendix). best_fit runs these
// stages, in this order (bestfit.cpp, one function each):
//   1. Least-squares reciprocal diagrams: Gamma* from Gamma_+ (rotated face
//      barycentres), iterated until every pair is parallel (Sec. 5.1,
//      Panozzo Eq. 11-13; least_squares_reciprocal.h); w_e = e*_e . e_e / |e_e|^2
//      (Panozzo Lemma 1).
//   2. Scale fit (Panozzo Eq. 15-17, exact; scale_fit.h): w <- w / r, Gamma* <- Gamma* / r.
//   3. Descent on f(w) = |z(w) - H(V(w))|^2 (Panozzo Eq. 18-20) with the
//      analytic gradient of the Appendix (fit_objective.h), by one method:
//      - ReciprocalLBFGS (default) and GaussNewton (active_set_descent.h):
//        Gamma held, Gamma* moved inside the subspace where every edge pair
//        stays parallel (parallel_projector.h), w >= 0 by an active set; the
//        default L-BFGS ends with a short Gauss-Newton polish.
//      - CeresLineSearch (ceres_descent.h): the same subspace minimised by
//        Ceres' line search, w >= 0 by a penalty; then the active-set
//        descent's polish.
//      - MovingPlan (moving_plan_descent.h): the plan follows the force
//        densities (quad-dominant diagrams).
//      - GradientDescent (paper_gradient_descent.h): the paper's own,
//        Panozzo Eq. 20 and 22; w is the state, the diagrams follow approximately.
//      Loads (rho x Voronoi area on the surface, or in plan) are held fixed
//      within a step and refreshed between steps.
//   4. Last pass: after the paper's descent, least-squares diagrams towards w
//      (at most 200 iterations). Then, for every method, the exact scale fit
//      again and a fixed point of z -> loads(z) -> z in which the plan of the
//      unsupported vertices is put in exact horizontal equilibrium for w
//      (Panozzo Eq. 3, one solve with the matrix of Panozzo Eq. 14), so
//      Panozzo Eq. 1 holds to round-off with the loads of the result. After
//      the paper's and the moving-plan descents Gamma* is then integrated from
//      w_e e_e, reciprocal to round-off wherever Panozzo Eq. 3 closes. When
//      the moving-plan descent's final state fails this pass (loads that do
//      not settle), it runs again from the descent's checkpoints, newest first.
//   5. Figures (angle, residual, d_H, worst vertex) and verdicts (an open edge
//      straight under load, a fit too far, diagrams not reciprocal).
// Bad input (no support, a part of the form diagram with no support) throws
// InputError; numerical failure (diagrams that do not become reciprocal, a
// non-positive scale, loads that do not settle, a singular system, a fit
// farther than max_hausdorff_normalized, a target whose open edge is straight
// under load unless allow_approximate) is reported in the result.

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "core/bestfit/active_set_descent.h"
#include "core/bestfit/ceres_descent.h"
#include "core/bestfit/descent_method.h"
#include "core/bestfit/descent_stop.h"
#include "core/bestfit/force_diagram.h"
#include "core/bestfit/hausdorff_distance.h"
#include "core/bestfit/height_target.h"
#include "core/bestfit/least_squares_reciprocal.h"
#include "core/bestfit/moving_plan_descent.h"
#include "core/vertex_loads.h"

namespace voussoir {

struct BestFitOptions {
  double load_density = 1;  // rho: material density x thickness
  DualArea area_kind = DualArea::Voronoi;
  AreaMeasure area_measure = AreaMeasure::Surface;
  LeastSquaresReciprocalOptions reciprocal;  // beta 0.01, 0.01 degrees
  DescentMethod method = DescentMethod::Automatic;  // GaussNewton: fewer, dearer steps
  // Shared by every descent: best_fit sets them in the method's options below.
  // max_iterations < 0: the budget follows the mesh (mesh_step_budget, descent_stop.h).
  int max_iterations = kStepBudgetOfMesh;
  double relative_tolerance = 1e-10;  // stop when a step lowers f by less than this fraction
  double absolute_tolerance = 1e-20;  // stop when f falls below this fraction of f after the scale fit
  // When the descent has converged (descent_stop.h): f gained less than 0.3 %
  // over 50 steps at one active set; d_H measured every stop.hausdorff_every
  // steps (0: off); the loads ran away when f under a state's own loads
  // exceeds stop.runaway_factor (10) x its lowest. best_fit sets stop.distance.
  DescentStopOptions stop;
  // Between iterations of every stage ("least-squares reciprocal diagrams",
  // "descent", "last pass"); returning false stops with success = false,
  // cancelled = true and message cancelled_message() (core/progress.h).
  ProgressCallback progress;
  // ReciprocalLBFGS and GaussNewton, and the polish after CeresLineSearch:
  // Gauss-Newton polish, polish cycles, projector downdates. best_fit sets
  // its schedule (gauss_newton, start_with_polish, first_phase_steps,
  // step_offset, progress_steps) and the shared fields above.
  ActiveSetDescentOptions active_set;
  // CeresLineSearch: rounds, barrier, direction and line search.
  CeresDescentOptions ceres;
  // MovingPlan: the plan term's weight mu and the step sizes.
  MovingPlanDescentOptions moving_plan;
  double final_tolerance_deg = 1e-4;  // least-squares diagrams in the last pass
  bool exact_horizontal_equilibrium = true;  // the last pass's plan correction
  double hausdorff_spacing = 0;  // <= 0: the larger bounding-box diagonal / hausdorff_divisions
  int hausdorff_divisions = 400;  // d_H underestimates by at most diagonal / this; its cost grows as its square
  int target_subdivisions = 4;   // a function target is sampled on Gamma_+ split k x k
  // > 0: a result farther than this from the target (d_H / diagonal) is a
  // failure: the target cannot stand as given (e.g. a level open edge).
  double max_hausdorff_normalized = 0;
  // A result whose largest relative residual of Panozzo Eq. 1 (the vertical
  // equilibrium with its own loads) exceeds this is a failure (exit 3).
  double max_relative_residual = 1e-6;
  // A target with an open-edge chain that is straight under load (straight in
  // plan and in 3D, or sagging; straight_open_edges.h) cannot stand for any
  // finite force density: by default that is a failure (the closest surface is
  // reported in the message); true accepts it with status "approximate".
  bool allow_approximate = false;
  // For tests: asked before the last pass on each state it tries (the
  // moving-plan descent's final state, then its checkpoints, newest first)
  // with that state's descent step; false fails that state's pass as loads
  // that do not settle would, which forces the checkpoint fallback. Empty:
  // every state is tried.
  std::function<bool(int step)> last_pass_admits;
};

struct BestFitInput {
  Eigen::MatrixX2d plan;                 // #V by 2: Gamma_+
  std::vector<std::vector<int>> faces;   // CCW in plan
  Eigen::MatrixX2i edges;                // #E by 2
  std::vector<int> supports;
  const HeightTarget* target = nullptr;
  // The target surface for d_H; when empty, the target function sampled on
  // Gamma_+ with every triangle split into target_subdivisions^2
  // (sample_target_surface.h).
  TriangleMesh target_surface;
  // #E force densities to start from (e.g. the target's own, when it was made
  // on this form diagram), or empty: Gamma* is then integrated from them on
  // the fixed plan (reciprocal_from_force_densities.h) instead of the
  // least-squares diagrams of step 1, which move open-edge vertices of a plan
  // that is already in horizontal equilibrium. Throws
  // StartForceDensitiesError (start_force_diagram.h) when the plan is not in
  // horizontal equilibrium under them.
  Eigen::VectorXd start_force_densities;
};

struct BestFitResult {
  bool success = false;
  bool cancelled = false;              // stopped because options.progress returned false (core/progress.h)
  std::string message;
  // "self-supporting fit" when the target can stand as far as the checks see;
  // "approximate: target cannot stand: ..." when allow_approximate accepted it
  // (then approximate = true).
  std::string status;
  bool approximate = false;
  int straight_open_edge_vertices = 0;  // vertices of open-edge chains straight under load
  double straight_open_edge_deviation = 0;  // largest |z - H| of the result there
  Eigen::MatrixX3d vertices;        // #V: final plan and heights
  Eigen::VectorXd force_densities;  // #E (0 on supported edges)
  ForceDiagramTopology topology;
  Eigen::MatrixX2d force_diagram;   // #D by 2 Gamma* vertices
  Eigen::VectorXd target_heights;   // #V H at the final plan
  Eigen::VectorXd loads;            // #V F_i
  double scale = 1;                 // first scale fit's r
  int reciprocal_iterations = 0;    // least-squares diagram iterations of step 1 (0 with start_force_densities)
  int iterations = 0;               // descent steps
  DescentMethod method_used = DescentMethod::ReciprocalLBFGS;  // Automatic resolved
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
  // step_limit, loads_ran_away, ...; failed or cancelled when a stage failed
  // or was cancelled before its end. converged: is_converged(stop_reason).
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
  // Figures of one method only.
  struct ActiveSetFigures {  // ReciprocalLBFGS, GaussNewton, the polish after CeresLineSearch
    int changes = 0;         // edges held at zero force or released (projector rebuilt)
    // stop_reason loads_ran_away: the descent step where f under the
    // state's own loads reached runaway_energy, and f of the state returned
    // (the lowest, at step `iterations`); -1 and 0 otherwise.
    int runaway_step = -1;
    double runaway_energy = 0, best_energy = 0;
  } active_set;
  struct CeresFigures {
    int evaluations = 0;      // objective evaluations (one factorisation each)
    int raised_edges = 0;     // starting edges raised into compression
    int tension_edges = 0;    // edges Ceres left in tension (the polish removes it)
    std::string termination;  // Ceres' message of the last round
  } ceres;
  struct MovingPlanFigures {
    int raised_edges = 0;          // starting edges raised to 1 % of the median w
    double largest_plan_move = 0;  // largest plan distance from Gamma_+ after the descent
    int restarts = 0;              // L-BFGS memory dropped (moving_plan_descent.h)
    int best_step = -1;            // the descent's best state returned instead of its final (-1: the final)
    // The checkpoint the last pass fell back to, as descent steps (-1: the
    // final state's loads settled).
    int fallback_step = -1;
  } moving_plan;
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
// with the gain of f over the last window_steps steps. When the loads ran
// away, the line says where, with f there and at the state returned.
std::string step_limit_summary(const BestFitResult& result);

}  // namespace voussoir
