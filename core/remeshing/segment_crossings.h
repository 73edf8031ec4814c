#pragma once
// Exact test for a planar straight-line graph: pairs of edges that cross,
// touch away from a shared end, overlap, or repeat (exact orientation
// predicates on the double coordinates, CGAL Epick).

#include <Eigen/Core>
#include <array>
#include <vector>

namespace voussoir {

// Inputs:
//   points  #V plan positions
//   edges   #E vertex pairs
//   only    if not empty, only pairs with at least one edge in this list are tested
// Output: the offending pairs of edge indices (an edge of zero length pairs
// with itself).
std::vector<std::array<int, 2>> crossing_edge_pairs(const std::vector<Eigen::Vector2d>& points,
                                                    const std::vector<std::array<int, 2>>& edges,
                                                    const std::vector<int>& only = {});

// Inputs: as above, plus alive (#E, edges left out where 0) and affected
// (edge indices). Output: true if no affected alive edge crosses, touches,
// overlaps or repeats another alive edge.
bool alive_edges_planar(const std::vector<Eigen::Vector2d>& points, const std::vector<std::array<int, 2>>& edges,
                        const std::vector<char>& alive, const std::vector<int>& affected);

}  // namespace voussoir
