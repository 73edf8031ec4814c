#pragma once
// What the power-diagram scene fields (docs/power-diagrams.md) ask of the
// triangulation: whether a `boundary` loop is convex, and the weights that
// the `segments` tuples impose (Liu et al. 2013 Sec. 3.4). The fields
// themselves are read by core/scene_io.h (core/scene_fields.h).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/scene_fields.h"

namespace voussoir {

// The loop (V #V by 2) turns one way only (straight runs allowed).
bool loop_is_convex(const Eigen::MatrixX2d& V, const std::vector<int>& loop);

// The vertices strictly outside a convex loop (V #V by 2; on it, to a
// relative 1e-12, is inside). CGAL's regular triangulation covers the convex
// hull of all the points, so a convex `boundary.outer` must hold every vertex.
std::vector<int> vertices_outside_convex_loop(const Eigen::MatrixX2d& V, const std::vector<int>& loop);

// Segment tuples with a plane (a, b, h) set the weights of their vertices:
// w_i = |p_i|^2 - 2 (a x_i + b y_i + h). A vertex shared by two tuples must
// get the same weight from both (InputError naming `segments[k]` and
// `source` otherwise). Fitted tuples (written by from-weights) are skipped.
//   segments: the scene's `segments`; V #V by 2; w #V, updated in place.
void apply_segment_tuples(const std::vector<BoundarySegment>& segments, const Eigen::MatrixX2d& V, Eigen::VectorXd& w,
                          const std::string& source);

}  // namespace voussoir
