#pragma once
// The search path of the active-set descent (active_set_descent.h; Panozzo et
// al. 2013 Sec. 5.2, the bound w >= 0 of Panozzo Eq. 19-20): a step along a
// direction of the parallel subspace that, instead of ending at the first
// free edge reaching zero force, holds that edge there and goes on along the
// direction projected into the smaller subspace (the projector's rank-one
// downdate), as a projected search bends at the bounds (Bertsekas 1982,
// projected Newton; Byrd et al. 1995, L-BFGS-B). w = B V* is linear in V*, so
// the path is piecewise linear in V* and in w, and the bend points are exact.
// One step can then hold several edges for one factorisation of K(w)
// (docs/bestfit.md, "At scale: steps that bend at the bounds").

#include <Eigen/Core>
#include <limits>
#include <vector>

#include "core/bestfit/force_diagram.h"

namespace voussoir {

class ParallelProjector;

// How far a step along density_change may go before a free edge (in Gamma,
// not held) reaches zero force, which edge that is (-1: none), and the largest
// relative change of a force density per unit step.
//   held #E flags; densities #E at the start (exact, may be slightly below 0); density_change #E per unit step
struct StepBound {
  double largest_step = std::numeric_limits<double>::infinity();
  int blocking = -1;
  double relative_change = 0;
};
StepBound compressive_step_bound(const ForceDiagramTopology& topology, const std::vector<bool>& held,
                                 const Eigen::VectorXd& densities, const Eigen::VectorXd& density_change);

// A path from the current Gamma*: segment k starts at parameter start[k] and
// runs along directions[k] (#D by 2), changing w by density_changes[k] (#E)
// per unit; at its end bend_edges[k] reaches zero force and is held
// (projector downdate number first_downdate + k). The path ends at `end`,
// where `blocking` (-1: none) reaches zero force with no bend left.
struct ProjectedPath {
  std::vector<double> start;
  std::vector<Eigen::MatrixX2d> directions;
  std::vector<Eigen::VectorXd> density_changes;
  std::vector<double> slopes;  // gradient . directions[k] (the first as given)
  std::vector<int> bend_edges;
  int first_downdate = 0;
  double end = 0;
  int blocking = -1;

  // Segments begun by parameter t (at least 1; a bend at t is passed): bends passed + 1.
  int segments_before(double t) const;
  // The move of V* (#D by 2) and the change of w (#E) after parameter t <= end,
  // and the first-order change of f over it per unit of t (gradient . move / t).
  Eigen::MatrixX2d displacement(double t) const;
  Eigen::VectorXd density_change(double t) const;
  double mean_slope(double t) const;
};

// Builds the path of parameter length `length` from Gamma* with force
// densities `densities` along `direction` (in the projector's subspace),
// bending at most max_bends times. A bend downdates `projector` (held rows are
// tentative: ParallelProjector::keep_downdates undoes those not passed); the
// path ends early at an edge it may not bend at (max_bends reached, the
// projector at max_updates downdates, or a downdate refused).
//   gradient #D by 2: the projected gradient; slope = gradient . direction
ProjectedPath projected_path(ParallelProjector& projector, const ForceDiagramTopology& topology,
                             const std::vector<bool>& held, const Eigen::VectorXd& densities,
                             const Eigen::MatrixX2d& direction, const Eigen::MatrixX2d& gradient, double slope,
                             double length, int max_bends, int max_updates);

}  // namespace voussoir
