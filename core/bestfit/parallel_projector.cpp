#include "core/bestfit/parallel_projector.h"

#include "core/bestfit/subtree_parallel_solve.h"

#include <Eigen/OrderingMethods>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <vector>

namespace voussoir {

struct ParallelProjector::Impl {
  int num_dual = 0;
  int num_edges = 0;
  std::vector<int> form_edges, form_tail, form_head;  // per edge of Gamma
  std::vector<Eigen::Vector2d> scaled_edge;          // e_e / |e_e|^2
  // Constraint rows: a_k . (dV*_head - dV*_tail) = 0.
  std::vector<int> tail, head;
  std::vector<Eigen::Vector2d> row_vector;
  // P P^T + eps I with its rows in AMD order, factorised as given: apply()
  // writes row k at position order[k] and apply_transpose() reads it there,
  // so a solve needs no permutation of its own (the same factorisation and
  // arithmetic as Eigen's AMD-ordered SimplicialLDLT, without the two
  // permuted copies per solve, 14 % of a fit's samples at 5,180 vertices).
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Upper, Eigen::NaturalOrdering<int>> factorisation;
  std::vector<int> order;
  // The same solves on two threads from subtree_parallel_solve.h's size on
  // (bit-identical): at 5,180 vertices they are two fifths of a fit.
  std::unique_ptr<SubtreeParallelSolve> parallel_solve;
  bool empty = true;
  std::vector<int> dual_of_form_edge;          // #E: index into form_* (-1 off Gamma)
  std::vector<int> held_row_edge;              // per row: the held edge it keeps (-1: a parallel row)
  std::vector<double> held_row_length;         // per row: |e_e| of a held row
  std::vector<Eigen::MatrixX2d> downdates;     // orthonormal u of hold()

  Eigen::VectorXd solve(const Eigen::VectorXd& rows) const {  // (P P^T + eps I)^-1 rows
    if (parallel_solve) return parallel_solve->solve(rows);
    return factorisation.solve(rows);
  }
  Eigen::VectorXd apply(const Eigen::MatrixX2d& field) const {  // P g
    Eigen::VectorXd result(static_cast<Eigen::Index>(tail.size()));
    for (size_t k = 0; k < tail.size(); ++k)
      result(order[k]) = row_vector[k].dot((field.row(head[k]) - field.row(tail[k])).transpose());
    return result;
  }
  Eigen::MatrixX2d apply_transpose(const Eigen::VectorXd& values) const {  // P^T u
    Eigen::MatrixX2d result = Eigen::MatrixX2d::Zero(num_dual, 2);
    for (size_t k = 0; k < tail.size(); ++k) {
      const Eigen::RowVector2d contribution = values(order[k]) * row_vector[k].transpose();
      result.row(head[k]) += contribution;
      result.row(tail[k]) -= contribution;
    }
    return result;
  }
};

ParallelProjector::ParallelProjector(const ForceDiagramTopology& topology, const Eigen::MatrixX2d& plan,
                                     const Eigen::MatrixX2i& edges, const std::vector<bool>& held_densities)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.num_dual = topology.num_dual_vertices();
  s.num_edges = static_cast<int>(edges.rows());
  s.dual_of_form_edge.assign(static_cast<size_t>(edges.rows()), -1);
  for (Eigen::Index e = 0; e < edges.rows(); ++e) {
    if (!topology.in_form[e]) continue;
    const Eigen::Vector2d form = (plan.row(edges(e, 1)) - plan.row(edges(e, 0))).transpose();
    const int t = topology.dual_edges(e, 0), h = topology.dual_edges(e, 1);
    s.dual_of_form_edge[e] = static_cast<int>(s.form_edges.size());
    s.form_edges.push_back(static_cast<int>(e));
    s.form_tail.push_back(t);
    s.form_head.push_back(h);
    s.scaled_edge.push_back(form / form.squaredNorm());
    s.tail.push_back(t);
    s.head.push_back(h);
    s.row_vector.emplace_back(Eigen::Vector2d(-form.y(), form.x()) / form.norm());  // stays parallel
    s.held_row_edge.push_back(-1);
    s.held_row_length.push_back(0);
    if (!held_densities.empty() && held_densities[e]) {
      s.tail.push_back(t);
      s.head.push_back(h);
      s.row_vector.push_back(form / form.norm());  // keeps its length: w_e held
      s.held_row_edge.push_back(static_cast<int>(e));
      s.held_row_length.push_back(form.norm());
    }
  }
  const int m = static_cast<int>(s.tail.size());
  if (m == 0) return;
  // (P P^T)_{kl} = sum over shared dual vertices of +-a_k . a_l.
  std::vector<std::vector<std::pair<int, double>>> rows_at_dual(static_cast<size_t>(s.num_dual));
  for (int k = 0; k < m; ++k) {
    rows_at_dual[s.head[k]].push_back({k, 1.0});
    rows_at_dual[s.tail[k]].push_back({k, -1.0});
  }
  std::vector<Eigen::Triplet<double>> triplets;
  for (const auto& rows : rows_at_dual)
    for (const auto& [k, sign_k] : rows)
      for (const auto& [l, sign_l] : rows)
        triplets.emplace_back(k, l, sign_k * sign_l * s.row_vector[k].dot(s.row_vector[l]));
  for (int k = 0; k < m; ++k) triplets.emplace_back(k, k, 1e-12);  // rows can be dependent
  Eigen::SparseMatrix<double> matrix(m, m);
  matrix.setFromTriplets(triplets.begin(), triplets.end());
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> inverse_order;
  {
    const Eigen::SparseMatrix<double> symmetric = matrix.selfadjointView<Eigen::Lower>();  // as SimplicialLDLT orders
    Eigen::AMDOrdering<int>()(symmetric, inverse_order);
  }
  const Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> permutation = inverse_order.inverse();
  s.order.assign(permutation.indices().data(), permutation.indices().data() + m);
  Eigen::SparseMatrix<double> ordered(m, m);
  ordered.selfadjointView<Eigen::Upper>() = matrix.selfadjointView<Eigen::Lower>().twistedBy(permutation);
  s.factorisation.compute(ordered);
  s.empty = false;
  if (s.factorisation.info() == Eigen::Success && s.factorisation.permutationP().size() == 0) {
    auto solve = std::make_unique<SubtreeParallelSolve>(s.factorisation.matrixL().nestedExpression(),
                                                        s.factorisation.vectorD());
    if (solve->parallel()) s.parallel_solve = std::move(solve);
  }
}

ParallelProjector::~ParallelProjector() = default;

Eigen::MatrixX2d ParallelProjector::project(const Eigen::MatrixX2d& field, int refinement_passes, bool adaptive,
                                            double tolerance) const {
  const Impl& s = *impl_;
  Eigen::MatrixX2d result = field;
  if (!s.empty && !adaptive) {
    // A fixed number of refinement passes against the regularisation.
    result -= s.apply_transpose(s.solve(s.apply(field)));
    for (int pass = 0; pass < refinement_passes; ++pass)
      result -= s.apply_transpose(s.solve(s.apply(result)));
  } else if (!s.empty) {
    // T = P^T (P P^T + eps I)^-1 P is the regularised complement of Pi; its
    // eigenvalues are sigma^2 / (sigma^2 + eps) on range(P^T), 0 on null(P).
    // Plain refinement passes (Richardson on T) remove only that fraction per
    // pass, which is slow where sigma^2 is near eps: held rows make P P^T
    // nearly singular there (a vertex whose edges are all held but two nearly
    // collinear ones), and with two passes projected moves shifted held edges
    // (Bumps at spacing 0.05: |w| of held edges 1e-5 -> 0.45 in 50 steps, then
    // the loads diverged). Conjugate gradients on T d = T g resolve those few
    // small eigenvalues in a few more solves; g - d is the projection. CG runs
    // over fields, not over the multipliers of P P^T, so rows that are exactly
    // dependent (a null space of P P^T) never enter.
    auto complement = [&](const Eigen::MatrixX2d& v) -> Eigen::MatrixX2d {
      return s.apply_transpose(s.solve(s.apply(v)));
    };
    // Refinement passes first (at least refinement_passes, at most
    // kRichardsonPasses): they converge at once unless P P^T is nearly singular.
    result -= complement(field);
    const double field_norm = field.norm();
    bool converged = false;
    for (int pass = 0; pass < std::max(refinement_passes, kRichardsonPasses) && !converged; ++pass) {
      const Eigen::MatrixX2d correction = complement(result);
      result -= correction;
      converged = pass + 1 >= refinement_passes && !(correction.norm() > tolerance * field_norm);
    }
    if (!converged && refinement_passes > 0) {
      // CG on T d = T q for what the passes left (q = result), q - d.
      Eigen::MatrixX2d residual = complement(result);
      Eigen::MatrixX2d removed = Eigen::MatrixX2d::Zero(field.rows(), 2), direction = residual;
      const double stop = tolerance * field_norm;
      double rr = residual.squaredNorm();
      for (int k = 0; k < kMaxProjectionIterations && rr > stop * stop; ++k) {
        const Eigen::MatrixX2d product = complement(direction);
        const double curvature = (direction.array() * product.array()).sum();
        // A direction almost in null(T) is left alone: its constraint is too
        // weak to resolve (sigma^2 << eps), and a step along it would be huge.
        if (!(curvature > kSmallestCurvature * direction.squaredNorm())) break;
        const double alpha = rr / curvature;
        removed += alpha * direction;
        residual -= alpha * product;
        const double rr_new = residual.squaredNorm();
        direction = residual + (rr_new / rr) * direction;
        rr = rr_new;
      }
      result -= removed;
    }
  }
  // Rank-one downdates of hold(), in order (modified Gram-Schmidt).
  for (const Eigen::MatrixX2d& u : s.downdates) result -= (u.array() * result.array()).sum() * u;
  return result;
}

Eigen::MatrixX2d ParallelProjector::project_if_outside(const Eigen::MatrixX2d& field, double tolerance) const {
  const Impl& s = *impl_;
  if (!s.empty && !(s.apply(field).cwiseAbs().maxCoeff() <= tolerance * field.norm()))
    return project(field, 2, true, tolerance);
  return field;
}

// Each pass is one solve; the checks cost a product with P and a few dot
// products. u = p - P^T y - (downdates) is Pi p when the part it leaves
// outside the subspace, delta, is zero; p . u - |u|^2 = delta . (p - u)
// measures it where it matters (a bend removes u . d along u, so held edge
// e keeps w_e exactly only when p . u / |u|^2 = 1), and the rows bound what
// a move along u does to the parallel pairs.
Eigen::MatrixX2d ParallelProjector::project_held_row(const Eigen::MatrixX2d& row) const {
  const Impl& s = *impl_;
  const double stop = kHoldTolerance * row.norm();
  Eigen::MatrixX2d outside_removed = row;
  Eigen::VectorXd rows = s.empty ? Eigen::VectorXd() : s.apply(row);
  for (int pass = 0;; ++pass) {
    if (!s.empty) {
      outside_removed -= s.apply_transpose(s.solve(rows));
      rows = s.apply(outside_removed);
    }
    Eigen::MatrixX2d u = outside_removed;
    for (const Eigen::MatrixX2d& d : s.downdates) u -= (d.array() * u.array()).sum() * d;
    const double length2 = u.squaredNorm();
    const bool on_rows = s.empty || !(rows.cwiseAbs().maxCoeff() > stop);
    const bool exact = !(std::abs((row.array() * u.array()).sum() - length2) > kHoldSelfTolerance * length2);
    if ((on_rows && exact) || s.empty) return u;
    if (pass + 1 >= kRichardsonPasses) return project(project(row));  // nearly singular: conjugate gradients
  }
}

bool ParallelProjector::hold(int edge, bool second_projection) {
  Impl& s = *impl_;
  if (edge < 0 || edge >= static_cast<int>(s.dual_of_form_edge.size()) || s.dual_of_form_edge[edge] < 0) return false;
  const int k = s.dual_of_form_edge[edge];
  const Eigen::Vector2d along = s.scaled_edge[k] / s.scaled_edge[k].norm();  // e_e / |e_e|
  Eigen::MatrixX2d row = Eigen::MatrixX2d::Zero(s.num_dual, 2);
  row.row(s.form_head[k]) += along.transpose();
  row.row(s.form_tail[k]) -= along.transpose();
  // u must lie in the subspace: projected twice, or until its rows vanish.
  const Eigen::MatrixX2d u = second_projection ? project(project(row)) : project_held_row(row);
  const double length = u.norm();
  // A short u is the difference of two nearly equal vectors: the row is
  // implied by the others, or nearly so, and u / |u| would be mostly the
  // projection's own error (regularisation and round-off, ~1e-6 relative once
  // held rows make P P^T nearly singular). Downdating with it corrupts the
  // projector: held edges drift and Gamma* leaves the subspace (Bumps at
  // spacing 0.05 blew up that way). Refused; the caller refactorises.
  if (!(length > kMinimumDowndate * row.norm())) return false;
  s.downdates.push_back(u / length);
  return true;
}

Eigen::VectorXd ParallelProjector::held_multipliers(const Eigen::MatrixX2d& field) const {
  const Impl& s = *impl_;
  Eigen::VectorXd multipliers = Eigen::VectorXd::Zero(s.num_edges);
  if (s.empty) return multipliers;
  // field - Pi field lies in the row space: solve P^T mu = field - Pi field
  // by the regularised normal equations, refined twice against the
  // regularisation (as the projection's passes).
  const Eigen::MatrixX2d rows_part = field - project(field);
  Eigen::VectorXd mu = s.solve(s.apply(rows_part));
  for (int pass = 0; pass < 2; ++pass) mu += s.solve(s.apply(rows_part - s.apply_transpose(mu)));
  // A held row is e_e / |e_e| = |e_e| c_e on the dual edge.
  for (size_t k = 0; k < s.held_row_edge.size(); ++k)
    if (s.held_row_edge[k] >= 0) multipliers(s.held_row_edge[k]) = mu(s.order[k]) * s.held_row_length[k];
  return multipliers;
}

int ParallelProjector::num_updates() const { return static_cast<int>(impl_->downdates.size()); }

const Eigen::MatrixX2d& ParallelProjector::last_downdate() const { return impl_->downdates.back(); }

const Eigen::MatrixX2d& ParallelProjector::downdate(int k) const { return impl_->downdates[static_cast<size_t>(k)]; }

void ParallelProjector::keep_downdates(int count) {
  if (count < num_updates()) impl_->downdates.resize(static_cast<size_t>(std::max(count, 0)));
}

Eigen::MatrixX2d ParallelProjector::densities_transpose_times(const Eigen::VectorXd& density_gradient) const {
  const Impl& s = *impl_;
  Eigen::MatrixX2d result = Eigen::MatrixX2d::Zero(s.num_dual, 2);
  for (size_t k = 0; k < s.form_edges.size(); ++k) {
    const Eigen::RowVector2d contribution = density_gradient(s.form_edges[k]) * s.scaled_edge[k].transpose();
    result.row(s.form_head[k]) += contribution;
    result.row(s.form_tail[k]) -= contribution;
  }
  return result;
}

Eigen::VectorXd ParallelProjector::densities_times(const Eigen::MatrixX2d& dual_change) const {
  const Impl& s = *impl_;
  Eigen::VectorXd result = Eigen::VectorXd::Zero(s.num_edges);
  for (size_t k = 0; k < s.form_edges.size(); ++k)
    result(s.form_edges[k]) =
        s.scaled_edge[k].dot((dual_change.row(s.form_head[k]) - dual_change.row(s.form_tail[k])).transpose());
  return result;
}

}  // namespace voussoir
