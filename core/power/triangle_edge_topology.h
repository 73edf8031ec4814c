#pragma once
// Edge connectivity of a CCW triangle mesh (connectivity only, no geometry):
// the edges, the triangles left and right of each, the opposite corners, and
// each triangle's edges. The power module's Hodge stars (Liu et al. 2013
// Liu Eq. 4-5), power diagrams, flips and weight fits all index edges by it.

#include <Eigen/Core>

namespace voussoir {

struct TriangleEdgeTopology {
  Eigen::MatrixX2i edges;           // #E by 2 (i < j)
  Eigen::MatrixX2i edge_triangles;  // #E by 2: triangle with i->j CCW (left), with j->i (right); -1 if none
  Eigen::MatrixX2i edge_opposite;   // #E by 2: vertex opposite the edge in the left / right triangle; -1 if none
  Eigen::MatrixX3i triangle_edges;  // #F by 3: edge opposite corner c of triangle f
  bool is_boundary(Eigen::Index e) const { return edge_triangles(e, 0) < 0 || edge_triangles(e, 1) < 0; }
};

// F  #F by 3 CCW triangles on num_vertices vertices.
// Throws std::invalid_argument if an edge has two triangles on one side
// (non-manifold or inconsistently oriented).
TriangleEdgeTopology triangle_edge_topology(const Eigen::MatrixX3i& F, int num_vertices);

}  // namespace voussoir
