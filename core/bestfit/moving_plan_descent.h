#pragma once
// Best-fit descent in which the form diagram moves with the force densities
// (Panozzo et al. 2013 Sec. 5.2, Eq. 18-19: "the geometry of Gamma and Gamma*
// can be parameterized by the force densities w: V = V(w), V* = V*(w)").
// V(w) is the plan in horizontal equilibrium with w at every unsupported
// vertex, supports held where they are (Panozzo Eq. 3 and 14 with the plan
// coordinates in place of z and no load):
//     K(w) x_U = -K_UB(w) x_B,  K(w) y_U = -K_UB(w) y_B,  K(w) z_U = p_U - K_UB(w) z_B,
// so the pair (V(w), Gamma*) is exactly reciprocal for every w > 0 (Gamma*
// integrated from w_e e_e closes around every unsupported vertex) and
//     f(w) = |z_U(w) - H(V_U(w))|^2 + mu |V_U(w) - A_U|^2          (Panozzo Eq. 18 + plan term)
// is minimised without constraints over u = log w (every iterate strictly
// compressive: no active set). The plan term keeps V near the given diagram A
// (Panozzo keeps it near by beta = 0.01 and the kept lengths of Eq. 12;
// without it f is lowered by collapsing the plan towards the supports).
// A pillar, supported curve or supported hole inside the domain (supported
// vertices joined by supported edges, none on the boundary) translates
// rigidly in plan: Gamma*'s cycle around it closes only when its net
// horizontal reaction vanishes. Gradient (Appendix, with the plan terms):
//     grad_w f = -sum_{c in x,y,z} (C lambda_c) o (C c),  K lambda_z = 2 r,
//     K lambda_x = -2 r dH/dx + 2 mu (x - A_x), likewise y,  r = z_U - H(V_U),
// three solves with the one factorisation of K(w); dH/dx, dH/dy by central
// differences. Directions: L-BFGS (10 pairs) on grad_u f = w o grad_w f;
// Armijo backtracking with the loads held, and a trial must also not raise f
// once its own surface's loads are applied (one round of the loads' fixed
// point, compared with the same round at the current state): without it
// steeper, heavier surfaces are accepted until the loads run away. A trial
// that folds a face of the plan (signed area <= 0) is rejected. It stops when
// f has stopped falling over a window of steps (descent_stop.h) or after
// max_iterations steps. A single step that gains little (a line search that
// halved far, the L-BFGS pairs stale because the loads moved) does not stop
// it: the L-BFGS memory is dropped and the next step is steepest descent;
// only a steepest-descent step that gains little, or none that gains at all,
// ends it (stationary). States along the way are kept as checkpoints for a
// last pass whose loads do not settle on the final state (bestfit.cpp).
// Why: with Gamma held, the reciprocal diagrams of a quad-dominant Gamma form a
// subspace of dimension ~ 2F - E ~ 0 (E ~ 2V, F ~ V), too small to fit
// anything; letting the plan move gives every edge's w as a free variable.
//
// Inputs
//   faces (CCW), edges #E by 2, in_form #E (edges of Gamma), supported #V
//   target           H(x, y)
//   loads_of         #V loads of a plan #V by 2 and heights #V
//   objective        K(w) factorisations (fit_objective.h), the structure's supports
//   anchor           #V by 2 plan A of the plan term (Gamma_+)
// In/out
//   densities  #E w > 0 on Gamma on entry (0 elsewhere); the result on exit
//   plan       #V by 2: supports read, the rest overwritten by V(w)
//   heights    #V: supports read, the rest z(w) on exit
// Output: MovingPlanDescentResult.

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "core/bestfit/descent_stop.h"
#include "core/bestfit/height_target.h"
#include "core/bestfit/moving_plan_problem.h"
#include "core/progress.h"

namespace voussoir {

class FitObjective;

// An accepted state of the descent (after `step` accepted steps).
struct MovingPlanCheckpoint {
  int step = 0;
  Eigen::VectorXd densities;   // #E w (0 off Gamma)
  Eigen::MatrixX2d plan;       // #V by 2 V(w)
  Eigen::VectorXd heights;     // #V z(w)
};

// Called after every accepted step with the step count, f and the state.
using MovingPlanObserver =
    std::function<void(int step, double energy, const Eigen::MatrixX2d& plan, const Eigen::VectorXd& heights)>;

struct MovingPlanDescentOptions {
  int max_iterations = 300;
  // A step that lowers f by less than this fraction of it drops the L-BFGS
  // memory; a steepest-descent step that does so ends the descent (stationary).
  double relative_tolerance = 1e-10;
  double absolute_tolerance = 1e-20;  // stop when f falls below this fraction of the first f
  double first_step = 0.25;           // first trial step: largest |d log w| of a steepest-descent step
  double max_log_step = 2;            // no trial changes a w by more than a factor e^max_log_step
  double difference_step = 1e-6;      // dH/dx by central differences with this step x the plan's diagonal
  // mu of the plan term mu |V_U - A_U|^2 added to f (A: the anchor plan; a
  // group of enclosed supports counts with its members). Without it the plan
  // collapses towards the supports and open-edge vertices pulled inwards
  // uncover the target; too large and the plan cannot follow the heights.
  // The default fitted the force-flow examples best (docs/bestfit.md, `moving-plan`).
  double plan_weight = 3;
  // true: every state and trial is taken under its own weight (up to
  // load_rounds rounds of the loads' fixed point, to 1e-12 of the heights),
  // the gradient adds dp/dz, dp/dx, dp/dy (loads_jacobian.h) to the adjoints
  // and Armijo is on that f. Off by default: on the Stairs it keeps the descent
  // from stalling but costs about 3-3.5x the time (docs/form-diagrams.md).
  bool follow_loads = false;
  int load_rounds = 30;
  DescentStopOptions stop;  // converged: f (or d_H) stopped falling (descent_stop.h)
  // A checkpoint every this many accepted steps (and the start), the newest
  // `checkpoints` kept (0: none).
  int checkpoint_every = 25;
  int checkpoints = 8;
  MovingPlanObserver observe;  // optional (traces)
  // Called before every step with the fraction of max_iterations done (stage
  // "descent, plan moving"); returning false stops with cancelled = true.
  ProgressCallback progress;
};

struct MovingPlanDescentResult : DescentOutcome {
  int folded_trials = 0;    // trial steps rejected because they folded a face
  double initial_energy = 0, energy = 0;  // f at the start and at the returned state
  double largest_plan_move = 0;  // largest |V(w) - V_start| over the vertices
  int restarts = 0;  // L-BFGS memory dropped: a step that gained little, or none along its direction
  // The step of the state returned when the final one was worse under its own
  // loads (by more than 1e-6 of f); -1: the final state.
  int best_step = -1;
  std::vector<MovingPlanCheckpoint> checkpoints;  // oldest first; not the final state
  double seconds = 0;
};

MovingPlanDescentResult moving_plan_descent(const std::vector<std::vector<int>>& faces, const Eigen::MatrixX2i& edges,
                                            const std::vector<bool>& in_form, const std::vector<bool>& supported,
                                            const HeightTarget& target, const LoadsOfSurface& loads_of,
                                            FitObjective& objective, const Eigen::MatrixX2d& anchor,
                                            Eigen::VectorXd& densities, Eigen::MatrixX2d& plan,
                                            Eigen::VectorXd& heights, const MovingPlanDescentOptions& options = {});

}  // namespace voussoir
