#pragma once
// Lawson edge flips of a weighted plan triangulation towards local regularity
// (Liu et al. 2013, Sec. 3.2, "Constructing the regular triangulation", step 1):
// an interior edge whose Hodge star (Liu Eq. 5) is negative (tested by the
// equivalent power in-circle determinant) and whose quadrilateral
// is strictly convex is flipped, until none remains. Boundary edges are never
// flipped, so the plan boundary is kept. Used by the processing loops as the
// fast path from the previous triangulation; an edge that is negative but not
// flippable means a vertex is about to become hidden (step 2), which the caller
// handles (smaller step, or mesh_from_weights with hidden-vertex removal).
// The flips are those of core/power/lawson_flips.h with
// LawsonLocalTest::quad_side(tolerance) and the triangle stack.

#include <Eigen/Core>
#include <vector>

namespace voussoir {

struct WeightedEdgeFlipsResult {
  bool success = false;                    // true when every interior edge is locally regular
  int flips = 0;
  // Interior edges left with a negative Hodge star (quadrilateral not convex),
  // as vertex pairs; their concave corners are hidden-vertex candidates.
  std::vector<Eigen::Vector2i> blocked_edges;
};

// V  #V by 2 plan positions; w  #V weights; F  #F by 3 CCW triangles, flipped in place.
// tolerance: an edge counts as non-regular when the power in-circle determinant
// exceeds tolerance x (largest squared quadrilateral side)^2.
WeightedEdgeFlipsResult flip_to_locally_regular(const Eigen::MatrixX2d& V, const Eigen::VectorXd& w,
                                                Eigen::MatrixX3i& F, double tolerance = 1e-12,
                                                int max_flips = -1);

// The same, with the triangle adjacency kept between calls: neighbor(f, c) = the
// triangle across the edge opposite corner c of F (-1 on the boundary). When
// neighbor does not have #F rows it is built; it is updated with every flip, so
// it stays the adjacency of F for the next call (loops that flip repeatedly skip
// rebuilding it).
WeightedEdgeFlipsResult flip_to_locally_regular(const Eigen::MatrixX2d& V, const Eigen::VectorXd& w,
                                                Eigen::MatrixX3i& F, Eigen::MatrixX3i& neighbor,
                                                double tolerance = 1e-12, int max_flips = -1);

}  // namespace voussoir
