#pragma once
// Least-squares reciprocal diagrams (Panozzo et al. 2013 Sec. 5.1, Eq. 11-13,
// and the best-fit variant of the Appendix, Panozzo Eq. 22).
// Each iteration averages the directions of every pair of corresponding
// edges,
//     t_e = normalise((1 - beta) e_e/|e_e| + beta e*_e/|e*_e|)        (11)
// then moves Gamma and Gamma* to follow them in the least-squares sense,
//     V  = argmin sum_e |e_e  - l_e  t_e|^2                         (12)
//     V* = argmin sum_e |e*_e - l*_e t_e|^2
// with l_e = |e_e| and l*_e = |e*_e| of the previous iteration (Panozzo Sec. 5.1), or
// l*_e = w_e |e_e| when target force densities w are given (Panozzo Eq. 22). The
// translation is removed by holding one vertex of each connected component
// (Panozzo Eq. 13); with `hold_supports` (the default) every supported vertex of Gamma
// keeps its plan position, since supports are given in plan, and so does
// every vertex listed in `held_vertices` (chosen by the user). Both normal
// matrices are constant and factorised once (Eigen SimplicialLDLT).

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "core/bestfit/force_diagram.h"
#include "core/progress.h"

namespace voussoir {

struct LeastSquaresReciprocalOptions {
  double beta = 0.01;
  double tolerance_deg = 0.01;  // stop when every pair is parallel within this
  int max_iterations = 20000;
  bool hold_supports = true;
  std::vector<int> held_vertices;  // also keep their plan position (indices of Gamma's vertices)
  ProgressCallback progress;  // every few iterations, fraction of max_iterations; false cancels
};

struct LeastSquaresReciprocalResult {
  bool success = false;    // converged within max_iterations
  bool cancelled = false;              // stopped because options.progress returned false (core/progress.h)
  std::string message;     // says how far it got when it did not converge
  int iterations = 0;
  double max_angle_deg = 0;  // after the last iteration
  double seconds = 0;
};

class LeastSquaresReciprocal {
 public:
  // plan: #V by 2; edges: #E by 2; supported: #V flags.
  LeastSquaresReciprocal(const ForceDiagramTopology& topology, const Eigen::MatrixX2i& edges,
                         const std::vector<bool>& supported, const LeastSquaresReciprocalOptions& options = {});
  ~LeastSquaresReciprocal();

  // One iteration of Panozzo Eq. 11-12 (target_densities empty) or Eq. 22 (#E target w).
  void iterate(Eigen::MatrixX2d& plan, Eigen::MatrixX2d& dual, const Eigen::VectorXd& target_densities = {}) const;

  // Iterates until every pair is parallel within options.tolerance_deg.
  LeastSquaresReciprocalResult run(Eigen::MatrixX2d& plan, Eigen::MatrixX2d& dual,
                                   const Eigen::VectorXd& target_densities = {}) const;

  // Gamma* from force densities on a fixed Gamma: V* = argmin sum_e |e*_e - w_e e_e|^2,
  // exact (every pair parallel) when sum_j w_ij e_ij closes around every cycle.
  void integrate_force_diagram(const Eigen::MatrixX2d& plan, Eigen::MatrixX2d& dual,
                               const Eigen::VectorXd& force_densities) const;

  const LeastSquaresReciprocalOptions& options() const { return options_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  LeastSquaresReciprocalOptions options_;
};

}  // namespace voussoir
