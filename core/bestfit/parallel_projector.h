#pragma once
// Moving Gamma* while it stays reciprocal to a fixed Gamma (Panozzo et al.
// 2013 Sec. 5.2, Panozzo Eq. 19: "Gamma*(w) is the reciprocal of Gamma(w)").
// With Gamma fixed, every edge pair stays parallel exactly when the dual
// positions move within the null space of the linear map
//     P dV* = ( n_e . (dV*_head(e) - dV*_tail(e)) )_e,   n_e = unit normal of e_e,
// and the force densities w_e = e*_e . e_e / |e_e|^2 (Lemma 1) are linear in
// V*: w = B V*. So the reciprocity-constrained best-fit (Panozzo Eq. 19) becomes an
// unconstrained problem in the subspace null(P), and its gradient is the
// projection of B^T grad_w f:
//     Pi g = g - P^T (P P^T + eps I)^{-1} P g       (P P^T factorised once).
// Edges flagged in `held_densities` also keep their force density (rows
// e_e . (dV*_head - dV*_tail) = 0 join P): the active set of the bound w >= 0.
// hold(e) adds one such row later without refactorising: with Pi the current
// projector and p the new row (as a field), null(P) and null(p) intersect in
// the range of Pi - u u^T, u = Pi p / |Pi p| (rank-one downdate; the u are
// kept orthonormal and applied after the factorised projection).
// Vectors over V* are stored as #D by 2 matrices.

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "core/bestfit/force_diagram.h"

namespace voussoir {

class ParallelProjector {
 public:
  ParallelProjector(const ForceDiagramTopology& topology, const Eigen::MatrixX2d& plan, const Eigen::MatrixX2i& edges,
                    const std::vector<bool>& held_densities = {});
  ~ParallelProjector();

  // Pi g for a #D by 2 field: the regularised solve, then refinement passes
  // (at least refinement_passes, at most kRichardsonPasses) until a pass
  // changes the result by less than kProjectionTolerance |g|; if they have not
  // converged (P P^T nearly singular, from held rows), conjugate gradients on
  // T d = T q, T = P^T (P P^T + eps I)^-1 P, for the rest (at most
  // kMaxProjectionIterations solves). refinement_passes <= 0: no CG. adaptive
  // = false: exactly refinement_passes passes (cheap; accurate unless held
  // rows make P P^T nearly singular; used for CG inner products and the
  // release test's least squares).
  static constexpr int kMaxProjectionIterations = 50;
  static constexpr double kProjectionTolerance = 1e-12;
  static constexpr double kSmallestCurvature = 1e-6;
  static constexpr int kRichardsonPasses = 4;
  // tolerance: in units of |g|, for the adaptive passes and CG.
  // One projection at a time per projector: from 8,000 rows of P on its
  // solves share one helper thread (subtree_parallel_solve.h).
  Eigen::MatrixX2d project(const Eigen::MatrixX2d& field, int refinement_passes = 2, bool adaptive = true,
                           double tolerance = kProjectionTolerance) const;
  // project(field) unless every row of P field is at most
  // tolerance |field| (no solve then): for a field made of
  // projected ones (an L-BFGS direction from projected pairs), whose rows are
  // the constraints' own round-off.
  Eigen::MatrixX2d project_if_outside(const Eigen::MatrixX2d& field, double tolerance = kProjectionTolerance) const;
  // Edge e (in Gamma) also keeps its force density from now on: a rank-one
  // downdate of the projector. Returns false, changing nothing, when the row
  // is implied by the rows already there or so nearly implied that the
  // downdate would be ill-conditioned (|Pi p| < kMinimumDowndate |p|): the
  // caller then refactorises with the edge held (the constructor), which is
  // exact either way.
  // second_projection = false (fits from 2,000 unsupported vertices on, whose
  // bent steps hold several edges each): project_held_row, one solve a pass
  // until u's rows are at most kHoldTolerance |p| and p . u equals |u|^2 to
  // kHoldSelfTolerance (conjugate gradients after kRichardsonPasses passes).
  // Its error is transient: Gamma*'s periodic re-projection puts held edges
  // back at zero force, and a rebuild after max_projector_updates replaces u
  // by the rows.
  static constexpr double kMinimumDowndate = 1e-3;
  static constexpr double kHoldTolerance = 1e-10;
  static constexpr double kHoldSelfTolerance = 1e-12;
  bool hold(int edge, bool second_projection = true);
  // Pi p for a held row p (#D by 2) by the passes of hold(edge, false).
  Eigen::MatrixX2d project_held_row(const Eigen::MatrixX2d& row) const;
  // Rank-one downdates applied since the factorisation, the last one's and
  // downdate k's unit field u (requires num_updates() > 0, 0 <= k < num_updates()).
  int num_updates() const;
  const Eigen::MatrixX2d& last_downdate() const;
  const Eigen::MatrixX2d& downdate(int k) const;
  // Undoes the downdates after the first `count` (a search path's tentative holds).
  void keep_downdates(int count);
  // #E Lagrange multipliers of the edges held at construction (0 elsewhere)
  // for a #D by 2 field g: g = Pi g + sum over rows of mu_k p_k, and lambda_e
  // the multiplier of held edge e in units of c_e = B^T 1_e (the gradient of
  // w_e over V*), so that Pi_0 g = Pi g + sum_e lambda_e Pi_0 c_e with Pi_0
  // the projector without held edges. This is the least-squares fit of
  // Pi_0 g by the Pi_0 c_e (the residual Pi g is orthogonal to them) at the
  // cost of one projection and a few solves, instead of one projection per
  // held edge and a dense QR. Rows held by hold() are not covered: build a
  // projector with them held.
  Eigen::VectorXd held_multipliers(const Eigen::MatrixX2d& field) const;
  // B^T g_w: the gradient over V* of a function of w, from its #E gradient over w.
  Eigen::MatrixX2d densities_transpose_times(const Eigen::VectorXd& density_gradient) const;
  // B dV*: the change of w for a change of V* (0 off Gamma).
  Eigen::VectorXd densities_times(const Eigen::MatrixX2d& dual_change) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace voussoir
