#pragma once
// Connectivity of a thrust network, kept apart from its geometry.

#include <Eigen/Core>
#include <vector>

namespace voussoir {

// The undirected edges of a set of polygons, each once, in order of first
// appearance, stored as (min, max).
//   faces: polygons as lists of vertex indices
//   returns #E by 2 edges
Eigen::MatrixX2i edges_from_faces(const std::vector<std::vector<int>>& faces);

// Connected components of the graph on `num_vertices` vertices whose edges
// are those rows of `edges` with `edge_active[e]` true (all rows when
// edge_active is empty).
//   returns #V component ids in 0..#components-1
std::vector<int> connected_components(int num_vertices, const Eigen::MatrixX2i& edges,
                                      const std::vector<bool>& edge_active = {});

// Vertices incident to no edge.
std::vector<int> isolated_vertices(int num_vertices, const Eigen::MatrixX2i& edges);

}  // namespace voussoir
