#pragma once
// Conjugate gradients with a two-level preconditioner for large sparse
// symmetric positive definite systems on plan points: the cross field's
// (Panozzo et al. 2013, Panozzo Eq. 8-9 on the free triangles,
// core/fields/nrosy_field.h), where a sparse Cholesky factorisation of
// millions of unknowns costs tens of seconds, and a large network's vertical
// equilibrium (the L_UU of Panozzo Eq. 4, core/vertical_equilibrium.h), where
// it is faster than one factorisation at 10^5 unknowns (docs/compas.md).
// The preconditioner is the symmetric two-grid cycle of unsmoothed
// aggregation (Vanek, Mandel and Brezina 1996; Notay 2010): a forward
// Gauss-Seidel sweep, a coarse correction P A_c^-1 P^T with P piecewise
// constant on aggregates of nearby unknowns and the Galerkin matrix
// A_c = P^T A P (factorised once by CHOLMOD), a backward Gauss-Seidel sweep.
// Aggregates are the cells of a square grid over the unknowns' plan points,
// so the coarse space holds the smooth part of the field that Gauss-Seidel
// cannot reach.

#include <Eigen/CholmodSupport>
#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace voussoir {

struct TwoLevelCgOptions {
  int aggregate_size = 32;      // unknowns per aggregate (about): the coarse system is n / aggregate_size
  double tolerance = 1e-10;     // stop at |b - A x| <= tolerance |b|
  int max_iterations = 1000;
};

struct TwoLevelCgSolve {
  int iterations = 0;
  double relative_residual = 0;  // |b - A x| / |b| reached
  bool converged = false;
};

class TwoLevelCg {
 public:
  // Inputs:
  //   lower    n by n SPD matrix, its lower triangle (the rest is ignored)
  //   points   n by 2 plan position per unknown (to aggregate nearby unknowns)
  //   options  aggregate size, tolerance, iteration limit
  // Returns false when the coarse factorisation fails (A not SPD).
  bool compute(const Eigen::SparseMatrix<double>& lower, const Eigen::MatrixX2d& points,
               const TwoLevelCgOptions& options = {});
  // Solves A x = b; x is the warm start on input (n), the solution on output.
  TwoLevelCgSolve solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) const;
  int coarse_size() const { return coarse_size_; }

 private:
  void precondition(const Eigen::VectorXd& r, Eigen::VectorXd& z) const;
  TwoLevelCgSolve iterate(const Eigen::VectorXd& b, Eigen::VectorXd& x) const;  // in the cells' order
  // Unknowns renumbered cell by cell (memory locality of the sweeps).
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> permutation_;
  Eigen::SparseMatrix<double> full_;  // P A P^T, both triangles
  Eigen::VectorXi aggregate_;         // n (renumbered): the aggregate of each unknown
  int coarse_size_ = 0;
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> coarse_;
  TwoLevelCgOptions options_;
};

}  // namespace voussoir
