#pragma once
// Where the edges of one list are in another (connectivity only): the shared
// way to carry per-edge values (force densities, Hodge stars) between a
// scene's "edges" and a triangulation's own edge numbering.

#include <Eigen/Core>
#include <vector>

namespace voussoir {

// Inputs:  edges      #E by 2 vertex indices, either orientation
//          reference  #R by 2 vertex indices, either orientation, no edge twice
//          num_vertices  larger than every index
// Output:  #E rows: the row of `reference` with the same two vertices, or -1.
std::vector<int> edge_rows_in(const Eigen::MatrixX2i& edges, const Eigen::MatrixX2i& reference, int num_vertices);

}  // namespace voussoir
