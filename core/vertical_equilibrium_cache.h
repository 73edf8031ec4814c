#pragma once
// Vertical equilibrium solved many times on one pattern (live weight
// editing, smoothing, remeshing; Liu et al. 2013 Sec. 4-6, Liu Eq. 2): the
// symbolic analysis of core/vertical_equilibrium.h is kept while the edges
// and the supports stay the same, and redone only when they change.

#include <Eigen/Core>
#include <vector>

#include "core/vertical_equilibrium.h"

namespace voussoir {

class CachedVerticalEquilibriumSolver {
 public:
  // Analyses the pattern unless the last analysis had the same edges and
  // supports. Returns true when it reused that analysis.
  //   edges: #E by 2 vertex indices; supported: #V flags
  bool analyze_if_changed(int num_vertices, const Eigen::MatrixX2i& edges, const std::vector<bool>& supported);

  // As VerticalEquilibriumSolver::solve, on the pattern last analysed.
  VerticalEquilibriumResult solve(const Eigen::VectorXd& force_densities, const Eigen::VectorXd& loads,
                                  const Eigen::VectorXd& heights) {
    return solver_.solve(force_densities, loads, heights);
  }

  bool analyzed() const { return solver_.analyzed(); }
  const Eigen::MatrixX2i& edges() const { return edges_; }  // of the last analysis
  int analyses() const { return analyses_; }                // how many were made

 private:
  VerticalEquilibriumSolver solver_;
  Eigen::MatrixX2i edges_;
  std::vector<bool> supported_;
  int analyses_ = 0;
};

}  // namespace voussoir
