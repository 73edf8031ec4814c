#pragma once
// The paper's own best-fit descent (Panozzo et al. 2013 Sec. 5.2): steepest
// descent in the force densities, w <- w - lambda grad f (Panozzo Eq. 20),
// with an Armijo backtracking line search on lambda, and after every step one
// least-squares diagram iteration that moves Gamma and Gamma* towards
// |e*| = w |e| (Panozzo Eq. 22: "a single iteration is sufficient to
// approximately enforce the constraints"). w is the state; the diagrams follow
// only approximately, and best_fit's last pass makes them reciprocal.
// Loads (loads_of) and targets are refreshed at the plan of every step and
// held within it.
//
// Inputs
//   topology        Gamma* topology (force_diagram.h)
//   diagrams        the least-squares reciprocal iteration of Panozzo Eq. 22 (least_squares_reciprocal.h)
//   target          H(x, y)
//   loads_of        #V loads of a plan (#V by 2) and heights (#V)
//   objective       K(w) factorisations (fit_objective.h), the structure's supports
//   initial_energy  f after the scale fit: absolute_tolerance is a fraction of it
// In/out
//   plan       #V by 2 Gamma
//   dual       #D by 2 Gamma*
//   densities  #E w (floored, 0 off Gamma) on entry; of the last accepted step on exit
//   heights    #V heights of densities on entry; of the last accepted step on exit
// Output: PaperGradientDescentResult.

#include <Eigen/Core>
#include <string>

#include "core/bestfit/descent_stop.h"
#include "core/bestfit/force_diagram.h"
#include "core/bestfit/moving_plan_descent.h"
#include "core/progress.h"

namespace voussoir {

class FitObjective;
class HeightTarget;
class LeastSquaresReciprocal;

struct PaperGradientDescentOptions {
  int max_iterations = 300;
  double relative_tolerance = 1e-10;  // stop when a step lowers f by less than this fraction
  double absolute_tolerance = 1e-20;  // stop when f falls below this fraction of initial_energy
  DescentStopOptions stop;            // converged: f (or d_H) stopped falling (descent_stop.h)
  // Before every step with the fraction of max_iterations done (stage
  // "descent"); returning false stops with cancelled = true.
  ProgressCallback progress;
};

using PaperGradientDescentResult = DescentOutcome;

PaperGradientDescentResult paper_gradient_descent(
    const ForceDiagramTopology& topology, const LeastSquaresReciprocal& diagrams, const HeightTarget& target,
    const LoadsOfSurface& loads_of, FitObjective& objective, double initial_energy, Eigen::MatrixX2d& plan,
    Eigen::MatrixX2d& dual, Eigen::VectorXd& densities, Eigen::VectorXd& heights,
    const PaperGradientDescentOptions& options = {});

}  // namespace voussoir
