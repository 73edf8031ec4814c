#pragma once
// The solver of the weight fit's QP (Liu et al. 2013 Sec. 3.4, Liu Eq. 15;
// the problem in weights_from_mesh.h, its rows in weight_fit_qp.h): an
// augmented-Lagrangian outer loop of multiplier and penalty updates, each
// minimising the augmented Lagrangian over the scaled parameters u
//
//   L(u) = 1/2 sum_i r_i(u)^2                            (equilibrium rows / load_scale)
//        + proximal/2 sum_{v free} (u_v - anchor_v)^2    (proximal method of multipliers)
//        + rho/2 sum_e max(0, lambda_e / rho - g_e(u))^2 (inequalities g_e >= 0;
//                                                         equalities without the max)
//
// by semismooth Newton steps: the active set {lambda / rho - g > 0} is frozen,
// so every residual is affine and one Gauss-Newton solve (Ceres evaluates the
// residuals and the Jacobian, a sparse Cholesky whose symbolic analysis is
// kept) gives its exact minimiser; an exact line search on the true, convex,
// piecewise-quadratic L sets the step; the set is refrozen until a full step
// leaves it unchanged. The penalty grows by penalty_growth while the
// violation does not fall by 4x. Ceres stays in the .cpp.

#include <vector>

#include "core/power/weight_fit_qp.h"
#include "core/power/weights_from_mesh.h"

namespace voussoir {

// A point of L and its parameters.
struct AugmentedLagrangianPoint {
  std::vector<double> parameters;   // #P scaled parameters u (ScaledFit::num_parameters)
  std::vector<double> anchors;      // #P proximal anchors
  std::vector<double> multipliers;  // #C lambda, one per ScaledFit::constraint_rows (0 where no constraint)
  std::vector<char> free;           // #P: 1 where u_v is a variable (in a row and not pinned)
  double penalty = 0;               // rho
  double proximal_weight = 0;
};

// L at `point` (as Ceres counts cost: half the squares), with the true active set.
double augmented_lagrangian(const ScaledFit& fit, const AugmentedLagrangianPoint& point);

// The t in [0, 16] minimising L(u + t direction): L is convex and C^1 along
// the line, so t is the root of its non-decreasing derivative, found by
// bisection (60 halvings); 0 when direction does not descend, 16 when L still
// falls there. direction: #P, zero where u is not free.
double exact_line_search(const ScaledFit& fit, const AugmentedLagrangianPoint& point,
                         const std::vector<double>& direction);

// KKT stationarity |grad f - sum_e lambda_e grad g_e| over the free
// parameters (f = 1/2 sum_i r_i^2), relative to the larger of the two
// gradients, at least gradient_floor.
// resolution (when given): the ratio that round-off alone leaves at this
// penalty (rho times a few ulps of each active row's terms, on its gradient).
double kkt_residual(const ScaledFit& fit, const AugmentedLagrangianPoint& point, double gradient_floor,
                    double* resolution = nullptr);

struct AugmentedLagrangianSolution {
  // Feasible and a KKT point, or the mesh reproduced (see the .cpp).
  bool converged = false;
  AugmentedLagrangianPoint point;  // the last iterate, its multipliers and penalty
};

// Inputs:
//   fit              the QP's rows (weight_fit_qp.h)
//   start            #P starting parameters
//   pinned           parameters held at their start (the gauge vertices)
//   proximal_weight  the proximal term's weight
//   options          max_outer_iterations, max_newton_steps, the penalty
//                    schedule and the tolerances
// Output: the solution; in result the counters (outer_iterations,
// newton_steps, inner_iterations), kkt_residual, and message when a Newton
// step failed (then converged is false).
AugmentedLagrangianSolution augmented_lagrangian_fit(const ScaledFit& fit, std::vector<double> start,
                                                     const std::vector<int>& pinned, double proximal_weight,
                                                     const WeightsFromMeshOptions& options,
                                                     WeightsFromMeshResult& result);

}  // namespace voussoir
