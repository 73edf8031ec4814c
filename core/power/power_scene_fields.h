#pragma once
// The power-diagram scene fields (docs/power-diagrams.md): "boundary" (plan
// domain loops) and "segments" (boundary segment tuples of Liu et al. 2013,
// Sec. 3.4), read from Scene::extra with InputError on bad content.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/scene.h"

namespace voussoir {

struct PlanDomain {
  std::vector<int> outer;               // vertex loop of the outer boundary; empty: the convex hull
  std::vector<std::vector<int>> holes;  // vertex loops of holes
};

// "boundary": {"outer": [i, ...], "holes": [[i, ...], ...]}; absent: empty domain.
PlanDomain read_plan_domain(const Scene& scene, const std::string& source);

// The loop (V #V by 2) turns one way only (straight runs allowed).
bool loop_is_convex(const Eigen::MatrixX2d& V, const std::vector<int>& loop);

// Segment tuples in "segments" with "a", "b", "h" set the weights of their
// vertices: w_i = |p_i|^2 - 2 (a x_i + b y_i + h). A vertex shared by two
// tuples must get the same weight from both (InputError otherwise). Entries
// marked "fitted": true (written by from-weights) are skipped.
//   V #V by 2; w #V, updated in place.
void apply_segment_tuples(const Scene& scene, const Eigen::MatrixX2d& V, Eigen::VectorXd& w, const std::string& source);

}  // namespace voussoir
