#pragma once
// Solves with the LDL^T factor of P P^T (the parallel subspace's projector,
// Panozzo et al. 2013 Sec. 5.2, Eq. 19; parallel_projector.h) on two threads,
// bit-identical to Eigen's SimplicialLDLT::solve. On fine meshes those solves
// are two fifths of a best-fit's time (docs/bestfit.md, "At scale"), one
// vector at a time, so the only parallelism is inside a solve: columns of L
// in disjoint subtrees of its elimination tree touch disjoint entries.
//   forward  L y = b:   subtree jobs in parallel (each column's updates kept to
//                       rows of its own subtree), then the top rows (the
//                       ancestors of the subtrees) by a gather over their row of L;
//   diagonal y <- (1 / d) y, as Eigen computes it;
//   backward L^T x = y: the top rows first, then the subtree jobs in parallel
//                       (each row a gather over its column, ancestors only).
// Every entry gets the same floating-point operations in the same order as
// Eigen's column-oriented forward and row-oriented backward substitution
// (SparseCore/TriangularSolver.h, including its skip of zero columns), so the
// results are the same to the bit with one thread or two, on targets without
// fused multiply-adds (x86-64's baseline: no -mfma, no -march=native), where
// neither this file's loops nor Eigen's can be contracted differently.
//
// One solve at a time per object: a solve shares the helper thread and its
// region state, so callers on two threads need two objects.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>

namespace voussoir {

struct SubtreeParallelSolveOptions {
  // Below this many rows a solve runs serially (a thread's hand-off costs
  // about as much as a solve of a few thousand rows).
  int min_rows = 8000;
  // The top rows (serial) may hold at most this share of L's entries.
  double max_top_share = 0.3;
  // Subtrees are cut until the largest is at most this share of theirs.
  double largest_job_share = 0.2;
};

class SubtreeParallelSolve {
 public:
  // lower: L strictly below its unit diagonal, compressed column storage with
  // rows ascending in each column (SimplicialLDLT::matrixL().nestedExpression()
  // with natural ordering), which must outlive this object; diagonal: D
  // (copied: SimplicialLDLT::vectorD() is a temporary). Throws
  // std::invalid_argument when L is not square and compressed or D's size
  // is not L's.
  SubtreeParallelSolve(const Eigen::SparseMatrix<double>& lower, const Eigen::VectorXd& diagonal,
                       const SubtreeParallelSolveOptions& options = {});
  ~SubtreeParallelSolve();
  SubtreeParallelSolve(const SubtreeParallelSolve&) = delete;
  SubtreeParallelSolve& operator=(const SubtreeParallelSolve&) = delete;

  // (L D L^T)^-1 rhs (#rows of L; std::invalid_argument otherwise);
  // `threads` 1 runs the same jobs on the calling thread.
  Eigen::VectorXd solve(const Eigen::VectorXd& rhs, int threads = 2) const;
  // True when L was split into subtree jobs (balanced enough); a second
  // thread then takes part when one could be started on a machine of two cores or more.
  bool parallel() const;
  double top_share() const;  // share of L's entries in the serial top rows
  int jobs() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace voussoir
