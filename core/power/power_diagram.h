#pragma once
// The power diagram (orthogonal dual) of a weighted plan triangulation
// (Liu et al. 2013, Sec. 3.2-3.4): weighted circumcentres of the triangles,
// then one vertex (a_k, b_k) per boundary segment (Sec. 3.4, Fig. 4); the dual
// edge of every interior edge, and of every boundary edge of a segment (which
// ends at its segment's vertex); the power cells of the vertices whose cells
// are closed (interior vertices and unsupported segment vertices) as polygons,
// and their areas. Rotated by +90 degrees it is the reciprocal (force) diagram.
//
// Inputs:  V #V by 2, w #V, F #F by 3 CCW, topology = triangle_edge_topology(F),
//          conditions = boundary_conditions(...) (nullptr: no segments).
// Outputs: see PowerDiagram. The signed dual ratio of an edge is its Hodge star
//          (Liu Eq. 4); for a segment edge, measured to (a_k, b_k).

#include <Eigen/Core>
#include <vector>

#include "core/power/boundary_conditions.h"
#include "core/power/hodge_star.h"

namespace voussoir {

struct PowerDiagram {
  Eigen::MatrixX2d vertices;          // #F weighted circumcentres, then #segments points (a_k, b_k)
  Eigen::MatrixX2i edges;             // #E: [right end, left end] indices into vertices; [-1, -1] where none
  Eigen::VectorXd signed_dual_ratio;  // #E sgn((c_left - c_right) . e_perp) |c_left - c_right| / |e|; 0 where none
  std::vector<bool> closed;           // #V: the vertex's power cell is a closed polygon
  Eigen::VectorXd cell_areas;         // #V signed areas of closed cells, 0 elsewhere (edge-wise sum, O(#E))
};

PowerDiagram power_diagram(const Eigen::MatrixX2d& V, const Eigen::VectorXd& w, const Eigen::MatrixX3i& F,
                           const TriangleEdgeTopology& topology, const BoundaryConditions* conditions);

// The closed cells as polygons: for every vertex with closed[i], its power-
// diagram vertex indices in counter-clockwise order (empty elsewhere).
std::vector<std::vector<int>> power_cell_polygons(const PowerDiagram& diagram, const TriangleEdgeTopology& topology,
                                                  int num_vertices);

// Shoelace area of a polygon given by indices into points (#P by 2).
double polygon_area(const Eigen::MatrixX2d& points, const std::vector<int>& polygon);
// The summed signed area of polygons given by indices into points (#P by 2).
double polygons_area(const Eigen::MatrixX2d& points, const std::vector<std::vector<int>>& polygons);

}  // namespace voussoir
