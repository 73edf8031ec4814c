#pragma once
// Conjugate gradients with a two-level preconditioner for large sparse
// symmetric positive definite systems on plan points: the cross field's
// (Panozzo et al. 2013, Panozzo Eq. 8-9 on the free triangles,
// core/fields/nrosy_field.h), where a sparse Cholesky factorisation of
// millions of unknowns costs tens of seconds, and a large network's vertical
// equilibrium (the L_UU of Panozzo Eq. 4, core/vertical_equilibrium.h), where
// it is faster than one factorisation from 10^4 unknowns (docs/compas.md).
// The preconditioner is the symmetric two-grid cycle of unsmoothed
// aggregation (Vanek, Mandel and Brezina 1996; Notay 2010): a forward
// Gauss-Seidel sweep, a coarse correction P A_c^-1 P^T with P piecewise
// constant on aggregates of nearby unknowns and the Galerkin matrix
// A_c = P^T A P (factorised once by CHOLMOD's simplicial LLT), a backward
// Gauss-Seidel sweep. Aggregates are the cells of a square grid over the
// unknowns' plan points, a cell of more than twice the aggregate size split
// in halves until it is not (a dome's crown and rim), so the coarse space
// holds the smooth part of the field that Gauss-Seidel cannot reach.

#include <Eigen/CholmodSupport>
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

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
  // The same to another relative residual than options.tolerance (e.g. the
  // loose solve of an iterative refinement step).
  TwoLevelCgSolve solve(const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance) const;
  int coarse_size() const { return coarse_size_; }

 private:
  void build_rows(const Eigen::SparseMatrix<double>& lower, const Eigen::VectorXi& position);
  Eigen::SparseMatrix<double> galerkin_lower() const;
  void multiply(const double* x, double* y) const;  // y = A x, in the cells' order
  void precondition(const Eigen::VectorXd& r, Eigen::VectorXd& z) const;
  TwoLevelCgSolve iterate(const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance) const;  // in the cells' order
  // Unknowns renumbered cell by cell (memory locality of the sweeps).
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> permutation_;
  // P A P^T by rows without its diagonal, each row by column; upper_start_[i]
  // is where row i's columns > i begin (the forward sweep stops there).
  std::vector<int> row_start_, upper_start_, column_;
  std::vector<double> value_;
  Eigen::VectorXd diagonal_, inverse_diagonal_;
  Eigen::VectorXi aggregate_;         // n (renumbered): the aggregate of each unknown
  int coarse_size_ = 0;
  Eigen::CholmodDecomposition<Eigen::SparseMatrix<double>, Eigen::Lower> coarse_;  // simplicial LLT of A_c
  TwoLevelCgOptions options_;
};

}  // namespace voussoir
