#pragma once
// A sparse Cholesky factorisation of a symmetric positive definite matrix on
// two threads: one level of nested dissection (George 1973). A breadth-first
// level set S of the matrix's graph splits the unknowns into two sides that
// share no entry; each side, with S ordered last (CAMD), is factorised by
// CHOLMOD on its own thread:
//     [A_i B_i; B_i^T C] = L_i L_i^T,   L_i = [L_ii 0; W_i^T Lambda_i],
// so Lambda_i Lambda_i^T = C - W_i^T W_i, and the Schur complement of S in
// the whole matrix is the dense
//     T = Lambda_0 Lambda_0^T + Lambda_1 Lambda_1^T - C.
// A solve is a forward solve on each side, a dense solve with T, a backward
// solve on each side. Used by core/vertical_equilibrium.h for large plan
// networks (Panozzo et al. 2013 Eq. 4's L_UU), where one CHOLMOD factorisation
// on one core is the solve's time (docs/compas.md).

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>

namespace voussoir {

struct SplitCholeskyOptions {
  // Refuse a separator of more than this times sqrt(#unknowns): its dense
  // Schur complement costs |S|^3 / 3, against about 50 n^1.5 for a 2D network's
  // factorisation (a square grid's diagonal is 1 sqrt(n)).
  double max_separator_per_sqrt_unknowns = 1.5;
  double min_side_fraction = 0.3;  // refuse a side of fewer unknowns than this share
};

class SplitCholesky {
 public:
  using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

  SplitCholesky();
  ~SplitCholesky();
  SplitCholesky(SplitCholesky&&) noexcept;
  SplitCholesky& operator=(SplitCholesky&&) noexcept;

  // Chooses the separator and orders the sides.
  //   lower: n by n, the lower triangle with the diagonal, rows sorted in
  //          each column; its values are not read
  // Returns false when the graph does not split so (not connected, no level
  // set within the options' bounds): then factorise it whole.
  bool analyze(const SparseMatrix& lower, const SplitCholeskyOptions& options = {});

  // Numeric factorisation of `lower` (the pattern analyze saw), both sides
  // at once. Returns false when the matrix is not positive definite.
  bool factorize(const SparseMatrix& lower);

  // x = A^-1 b.
  //   b: n right-hand side; returns n
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const;

  int separator_size() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace voussoir
