#pragma once
// The regular triangulation of weighted plan points (Liu et al. 2013,
// Sec. 3.2): the projection of the lower convex hull of the lifted points
// (p_i, (|p_i|^2 - w_i) / 2), dual to the power diagram. Computed with CGAL's
// Regular_triangulation_2 (exact predicates, a weight is a squared radius, so
// the power distance is |x - p|^2 - w, as in core/power/hodge_star.h).
//
// Inputs:  V  #V by 2 plan positions;  w  #V weights.
// Outputs: triangles  #F by 3 CCW over the convex hull of the visible points;
//          hidden_vertices  indices (ascending) of points whose power cell is
//          empty (also duplicates of another point), absent from `triangles`.
// The vertex count of CGAL's triangulation is checked against the number of
// visible input points after every build; a mismatch is a failure.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/power/hodge_star.h"

namespace voussoir {

struct RegularTriangulationResult {
  bool success = false;
  std::string message;                // why it failed, when it failed
  Eigen::MatrixX3i triangles;         // #F by 3 CCW
  std::vector<int> hidden_vertices;   // ascending
  int cgal_hidden_count = 0;          // CGAL's own count of hidden points (duplicates excluded)
  // Per hidden vertex: the triangle (row of `triangles`) CGAL stores it in,
  // which contains it; -1 for duplicates (not stored by CGAL).
  std::vector<int> hidden_containing_triangles;
  // When options.build_topology: the edge topology read off CGAL's faces and
  // neighbours, equal to triangle_edge_topology(triangles) (the same edge
  // numbering: first appearance over the faces' corners) without its search.
  TriangleEdgeTopology topology;
  // The visible input indices in CGAL's vertex order (spatially sorted
  // insertion order): a renumbering with good locality for sparse solvers.
  std::vector<int> spatial_order;
  double seconds = 0;
};

struct RegularTriangulationOptions {
  bool build_topology = false;
};

RegularTriangulationResult regular_triangulation(const Eigen::MatrixX2d& V, const Eigen::VectorXd& w,
                                                 const RegularTriangulationOptions& options = {});

}  // namespace voussoir
