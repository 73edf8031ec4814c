#pragma once
// Edges of a triangle mesh with the faces on either side: the dual graph the
// direction field is smooth across (Panozzo et al. 2013 Eq. 8 sums over
// pairs of adjacent triangles) and the boundary edges the open-edge heuristic
// looks at (Panozzo Sec. 4.2, constraint 1).

#include <Eigen/Core>

#include "core/fields/plan_mesh.h"

namespace voussoir {

struct MeshEdges {
  // #E by 2 vertex indices (a < b), sorted by (a, b).
  Eigen::MatrixX2i vertices;
  // #E by 2: the face in which a -> b runs counter-clockwise (left of a -> b),
  // then the face on the right; -1 where there is none (boundary edge).
  Eigen::MatrixX2i faces;
  // #T by 3: the edge opposite corner k of each triangle.
  Eigen::MatrixX3i triangle_edges;
  // #V: true for vertices on a boundary edge.
  Eigen::Array<bool, Eigen::Dynamic, 1> boundary_vertex;
};

// Inputs: triangles #T by 3 (CCW), vertex_count #V. Throws InputError when an
// edge has more than two faces or two faces run it the same way.
MeshEdges mesh_edges(const Eigen::MatrixX3i& triangles, Eigen::Index vertex_count);

// The edge joining vertices a and b (either order), or -1 (binary search).
int find_edge(const MeshEdges& edges, int a, int b);

}  // namespace voussoir
