#pragma once
// Boundary conditions of a power-diagram thrust network (Liu et al. 2013,
// Sec. 3.4 "Boundary conditions", Fig. 4).
//
// - Boundary loops are read off the triangulation (edges with one triangle),
//   each traversed with the domain on its left: the outer loop runs
//   counter-clockwise (positive area), holes clockwise.
// - A boundary vertex is convex when the boundary turns left or goes straight
//   there (outside angle >= pi), concave when it turns right (outside angle
//   < pi). An unsupported convex vertex cannot be in horizontal equilibrium in
//   compression: InputError naming the vertex.
// - Unsupported (concave) vertices form segments S_k separated by supported
//   vertices; a segment lists its two supported end vertices too. A loop with
//   fewer than two supports is one closed segment. Every lifted point
//   (p, (|p|^2 - w) / 2) of S_k lies on the plane z = a_k x + b_k y + h_k;
//   (a_k, b_k) is the common point of the power bisectors of the segment's
//   edges, a vertex of the power diagram where the dual edges of the
//   segment's boundary edges end. (a_k, b_k) is fitted by least squares and
//   the plane misfit reported: zero when the weights satisfy the condition.
//   Two segments meeting at a supported vertex s share its lifted point, so
//   a_k x_s + b_k y_s + h_k is the same for both (the "shared offset" of the
//   paper, measured at s).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/power/hodge_star.h"
#include "core/scene_fields.h"

namespace voussoir {

enum class BoundaryVertexKind { Interior = 0, Convex = 1, Concave = 2 };

struct BoundaryLoop {
  std::vector<int> vertices;   // in traversal order, domain on the left
  bool outer = false;          // positive signed area
};

struct BoundaryConditions {
  std::vector<BoundaryLoop> loops;
  std::vector<BoundaryVertexKind> kind;   // #V
  std::vector<BoundarySegment> segments;  // fitted (core/scene_fields.h); closed: the loop has < 2 supports
  std::vector<int> edge_segment;          // #E: segment of a boundary edge whose dual ends at (a_k, b_k); -1 otherwise
  double max_plane_misfit = 0;
};

// Boundary loops of a triangulation (topology from triangle_edge_topology),
// each with the domain on its left.
std::vector<BoundaryLoop> boundary_loops(const Eigen::MatrixX2d& V, const TriangleEdgeTopology& topology);

// Classifies the boundary, checks supports, builds the segment tuples.
//   V #V by 2; w #V weights; supported #V flags (hidden vertices: any value)
//   source: names the input in an InputError.
// Throws InputError for an unsupported convex boundary vertex.
BoundaryConditions boundary_conditions(const Eigen::MatrixX2d& V, const Eigen::VectorXd& w,
                                       const TriangleEdgeTopology& topology, const std::vector<bool>& supported,
                                       const std::string& source);

// Weights that put every vertex of a segment on its plane:
// w_i = |p_i|^2 - 2 (a x_i + b y_i + h).
double weight_on_segment_plane(const Eigen::Vector2d& p, double a, double b, double h);

}  // namespace voussoir
