#pragma once
// Best-fit descent over the force densities with reciprocity kept exactly and
// w >= 0 kept by an active set (Panozzo et al. 2013 Sec. 5.2: the objective
// f(w) = |z_U(w) - H_U|^2 of Panozzo Eq. 18 minimised subject to "Gamma*(w) is the
// reciprocal of Gamma(w)", Panozzo Eq. 19; the analytic gradient of the Appendix; a
// backtracking line search as for Panozzo Eq. 20).
// Gamma is held and Gamma* moves inside the subspace where every edge pair
// stays parallel (parallel_projector.h), so every iterate is exactly
// reciprocal and w = B V* is linear in the variables V*. A step direction is
//   - L-BFGS on the projected gradient Pi B^T grad_w f (two-loop recursion,
//     lbfgs_memory pairs, 10), or
//   - a truncated-CG Gauss-Newton step on (Pi B^T J^T J B Pi) d = -g / 2
//     (J v and J^T u cost one solve each with the kept factorisation, J = dz/dw),
// followed by an Armijo backtracking line search whose first trial stops at
// the first edge reaching zero force (on fine meshes it bends there, holding
// the edge, and goes on: projected_path.h). Active set of w >= 0: an edge reaching
// zero force is held there (a rank-one downdate of the projector, rebuilt
// after max_projector_updates downdates; the L-BFGS pairs are dropped, or on
// fine meshes projected along) and released, one edge at a time, when its
// Lagrange multiplier in the parallel subspace is negative.
// Schedule: L-BFGS steps (first_phase_steps), then at most gauss_newton_polish
// Gauss-Newton passes (stopped when a step lowers f by less than
// polish_relative_decrease of f), then L-BFGS again (lbfgs_steps_between_polishes)
// ... for polish_cycles polishes; or Gauss-Newton throughout (gauss_newton), or
// starting in the polish (start_with_polish: after the Ceres descent).
// Loads are held fixed within a step and refreshed from the surface between
// steps; from consistent_loads_from_vertices unsupported vertices on they
// follow the heights instead: every state and trial has its loads iterated to
// the surface they produce, and the gradient includes dp/dz (loads_jacobian.h).
// An L-BFGS (or Gauss-Newton throughout) phase also ends when f has gained
// less than stop.relative_gain over stop.window steps, or d_H has stopped
// falling (descent_stop.h); stop_reason says what ended the descent:
// step_limit when a phase ran out of its budget (first_phase_steps, or
// gauss_newton_polish for a polish), else the test that ended the last phase;
// loads_ran_away when f under a state's own loads rose above
// stop.runaway_factor x the lowest so far (RunawayStop): the loads are held
// within a step, so the descent can walk towards a surface its own weight
// makes diverge; the state of that lowest f is then returned (best_step).
//
// Inputs
//   topology, plan (#V by 2 Gamma, held), edges (#E by 2)
//   targets          #V target heights H at the plan
//   loads_of         loads #V of heights #V (plan fixed)
//   objective        f and its gradient (fit_objective.h); its supports are the structure's
//   initial_energy   f after the scale fit: absolute_tolerance is a fraction of it
// In/out
//   dual             #D by 2 Gamma*, reciprocal to Gamma on entry and on exit
//   heights          #V heights of dual's force densities on entry, of the result on exit
// Output: ActiveSetDescentResult, force_densities #E (floored, 0 off Gamma).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/bestfit/ceres_descent.h"
#include "core/bestfit/descent_stop.h"
#include "core/bestfit/force_diagram.h"
#include "core/progress.h"

namespace voussoir {

class FitObjective;

struct ActiveSetDescentOptions {
  bool gauss_newton = false;       // Gauss-Newton steps throughout, no polish phases
  bool start_with_polish = false;  // begin with the Gauss-Newton polish (after the Ceres descent)
  int first_phase_steps = 300;     // length of the first phase (L-BFGS, or Gauss-Newton throughout)
  int cg_iterations = 40;          // most CG iterations per Gauss-Newton step
  int gauss_newton_polish = 60;    // most steps of one polish (0: none)
  double polish_relative_decrease = 1e-3;  // a polish step gaining less than this x f ends the polish
  int polish_cycles = 1;                   // polishes at the most (1: one polish, then stop)
  int lbfgs_steps_between_polishes = 100;  // L-BFGS steps after a polish before the next one
  int max_projector_updates = 32;  // rank-one downdates before the projector is refactorised
  int max_releases = 20;           // held edges released one at a time per phase at the most
  // Then up to max_releases more stalls each free every held edge whose
  // multiplier is negative (false: none).
  bool release_all_at_stall = true;
  // Every this many steps, every held edge whose multiplier is negative is
  // released at once (0: only when a phase stalls).
  int release_every = 0;
  // From this many unsupported vertices on, an edge held by a downdate keeps
  // the L-BFGS pairs (projected into the smaller subspace) instead of
  // dropping them (0: always; INT_MAX: never).
  int keep_pairs_from_vertices = 2000;
  // From this many unsupported vertices on (and below
  // consistent_loads_from_vertices, where the bent descent stalled), a step
  // does not end at the first free edge reaching zero force: it holds the
  // edge there and goes on in the smaller subspace (projected_path.h),
  // holding up to max_bends_per_step edges (INT_MAX: never). Bumps at 5,180
  // vertices held one edge per step in 4,580 of its 7,419 steps to convergence.
  int bend_from_vertices = 2000;
  int max_bends_per_step = 16;
  // L-BFGS pairs kept (the two-loop recursion's memory; Nocedal and Wright
  // 2006 Sec. 7.2), a field so that fine meshes can try more.
  int lbfgs_memory = 10;
  // From this many unsupported vertices on (and with load_faces given), the
  // loads follow the heights within a step: the gradient includes dp/dz
  // (loads_jacobian.h) and a trial's f is taken once its loads have settled
  // (INT_MAX: loads held within a step). Bumps at 20,600 vertices blew up
  // with them held; at 5,180 following them gave the same d_H in twice the
  // time, so they are held below (docs/bestfit.md, "At scale").
  int consistent_loads_from_vertices = 15000;
  std::vector<std::vector<int>> load_faces;  // the faces loads_of measures areas on
  double relative_tolerance = 1e-10;  // stop when a step lowers f by less than this fraction
  double absolute_tolerance = 1e-20;  // stop when f falls below this fraction of initial_energy
  // Steps an earlier stage already took (the Ceres descent's): Gamma* is
  // re-projected onto the parallel subspace at every 16th step counted from there.
  int step_offset = 0;
  // Steps the progress fraction counts to (<= 0: first_phase_steps + gauss_newton_polish).
  int progress_steps = 0;
  DescentStopOptions stop;  // convergence of an L-BFGS phase; its distance gets (plan, heights)
  // Called before every step with the fraction done (stage "descent");
  // returning false stops with cancelled = true.
  ProgressCallback progress;
};

struct ActiveSetDescentResult : DescentOutcome {
  int active_set_changes = 0;  // edges held at zero force or released (projector downdated or rebuilt)
  int held_edges = 0;          // edges held at zero force at the end
  double last_hausdorff = -1;  // d_H at the last measurement during the descent (-1: none)
  double energy = 0;           // f at the last accepted state, with the loads of its step
  // loads_ran_away: the step of the state returned (the lowest f under its
  // own loads, best_energy), and the step where f reached runaway_energy.
  int best_step = -1, runaway_step = -1;
  double best_energy = 0, runaway_energy = 0;
  double seconds = 0;
  Eigen::VectorXd force_densities;  // #E of the final Gamma* (floored, 0 off Gamma)
};

ActiveSetDescentResult active_set_descent(const ForceDiagramTopology& topology, const Eigen::MatrixX2d& plan,
                                          const Eigen::MatrixX2i& edges, const Eigen::VectorXd& targets,
                                          const LoadsOfHeights& loads_of, FitObjective& objective,
                                          double initial_energy, Eigen::MatrixX2d& dual, Eigen::VectorXd& heights,
                                          const ActiveSetDescentOptions& options = {});

// Force densities below kDensityFloor x the largest are raised to it (0 off
// Gamma), so K stays positive definite while an edge's force vanishes.
constexpr double kDensityFloor = 1e-13;
void floor_force_densities(Eigen::VectorXd& densities, const ForceDiagramTopology& topology);

}  // namespace voussoir
