#pragma once
// Best-fit descent with Ceres' line-search minimizer (Panozzo et al. 2013
// Sec. 5.2, Panozzo Eq. 18-20 and the Appendix: the force densities optimised with
// the reciprocity constraint enforced after every step, the analytic gradient
// and a line search).
// Variables: the force-diagram vertices V* (#D by 2, flattened column-major and
// divided by their largest coordinate). Gamma is held; Pi is the projector onto
// the subspace where every edge pair stays parallel (parallel_projector.h), so
// w = B Pi V* is the force densities of a Gamma* that is exactly reciprocal to
// Gamma at every iterate. Objective, with loads p frozen within one solve
// (one round):
//     F(V*) = f(w) / f0 + (mu/2) sum_e (min(0, w_e) / w_max)^2
//     grad F = Pi B^T grad_w F,  grad_w f = -2 (C lambda) o (C z)  (Appendix)
// f = |z_U(w) - H_U|^2 (Panozzo Eq. 18, fit_objective.h) evaluated at w itself,
// tension included, so F is smooth (C^1) for the line search (an evaluation
// where K is not positive definite fails and the line search backs off);
// f0 the energy at the start, w_max the largest force density at the start.
// The quadratic penalty pushes the force densities into compression; mu is
// raised by penalty_growth each round and the loads (which depend on the
// surface) are refreshed between rounds: a fixed point, as the other descents
// lag them by one step. Edges still in tension at the end are counted in
// tension_edges and left to the caller: best_fit then runs the active-set
// descent (active_set_descent.h) for a short L-BFGS phase and its Gauss-Newton polish.
// Optional (initial_barrier > 0): once every edge that can change is raised to
// start_fraction x w_max (the smallest move of V* inside the parallel
// subspace), the rounds use the log barrier -tau sum_e log(w_e / w_max)
// instead (w > 0 at every iterate, tau lowered by barrier_reduction). Off by
// default: a diagram with an open edge straight in plan has no strictly
// compressive start (its inner edges there must carry exactly zero), and
// where one exists the line search can stall against the barrier (figures:
// docs/bestfit.md, `ceres`).
// Edges that no compressive diagram lets carry force (inner edges at a vertex
// of an open edge that is straight in plan) are put at zero and held.
// (Why not the smallest move to zero force: docs/bestfit.md "Alternatives measured".)
// Ceres (ceres::GradientProblemSolver, LBFGS / BFGS / nonlinear CG / steepest
// descent directions, Wolfe or Armijo line search) stays in ceres_descent.cpp.
// Silent: Ceres runs with logging_type SILENT, and its glog warnings (the line
// search's, which SILENT does not cover) are dropped for the process unless the
// program initialised glog or GLOG_minloglevel / GLOG_v is set; failures are
// reported in the result (termination, message).

#include <Eigen/Core>
#include <functional>
#include <string>

#include "core/bestfit/force_diagram.h"
#include "core/progress.h"

namespace voussoir {

class FitObjective;

enum class CeresDirection { LBFGS, BFGS, NonlinearConjugateGradient, SteepestDescent };

struct CeresDescentOptions {
  int max_iterations = 300;  // Ceres iterations over all rounds
  // Outer rounds: loads refreshed, penalty raised; the fewest with which every
  // example ends reciprocal (docs/bestfit.md, `ceres`).
  int rounds = 8;
  double initial_barrier = 0;  // tau of the first barrier round (0: penalty rounds only)
  double barrier_reduction = 0.1;
  double start_fraction = 1e-3;  // starting force densities raised to at least this x the largest
  // Quadratic penalty (mu/2) sum (min(0, w_e) / w_max)^2, mu raised each round.
  double initial_penalty = 1e2;
  double penalty_growth = 10;
  CeresDirection direction = CeresDirection::LBFGS;
  bool wolfe = true;   // false: Armijo backtracking
  int lbfgs_rank = 20;
  double function_tolerance = 1e-12;  // relative decrease of F that ends a round
  // Called between iterations with the fraction of the iteration budget spent
  // (stage "descent"); false stops the solve (result.cancelled).
  ProgressCallback progress;
};

struct CeresDescentResult {
  bool success = false;
  bool cancelled = false;
  std::string message;
  int iterations = 0;   // Ceres iterations (line-search steps), all rounds
  int rounds = 0;
  int evaluations = 0;  // objective evaluations (each one numeric factorisation)
  int raised_edges = 0; // edges raised to start_fraction x w_max to enter the barrier rounds
  int forced_zero_edges = 0;  // edges no compressive diagram loads (straight open edges), held at zero
  int penalty_rounds = 0;  // rounds with the quadratic penalty (not yet strictly compressive)
  int tension_edges = 0;   // never strictly compressive: edges left in tension (for the active-set polish)
  double energy = 0;    // f at the end, with the loads of the last round
  std::string termination;  // Ceres' message of the last round
  bool step_limit = false;  // the last round ended at its iteration budget (Ceres NO_CONVERGENCE)
};

// Loads #V for heights #V (plan fixed).
using LoadsOfHeights = std::function<Eigen::VectorXd(const Eigen::VectorXd& heights)>;

// dual: #D by 2 Gamma*, reciprocal to Gamma (plan) on entry and on exit.
// heights: #V, on entry the heights of dual's force densities (supports at
// their targets), on exit those of the result. targets: #V H at the plan.
CeresDescentResult ceres_descent(const ForceDiagramTopology& topology, const Eigen::MatrixX2d& plan,
                                 const Eigen::MatrixX2i& edges, const Eigen::VectorXd& targets,
                                 const LoadsOfHeights& loads_of, FitObjective& objective, Eigen::MatrixX2d& dual,
                                 Eigen::VectorXd& heights, const CeresDescentOptions& options = {});

}  // namespace voussoir
