#pragma once
// Weighted circumcentres and the diagonal Hodge star of a weighted plan
// triangulation (Liu et al. 2013, Sec. 3.2-3.3, Eq. 4 and 5; Mullen et al.
// 2011). The Hodge star of an edge is its signed force density: the power
// (dual) edge length over the primal edge length, positive when the edge is
// locally regular.
//
// Conventions: power distance |x - p_i|^2 - w_i (a weight is a squared
// radius). For edge (i, j), its "left" triangle is the one that lists i
// then j in counter-clockwise order; the dual edge is oriented from the
// right triangle's weighted circumcentre to the left one's.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

#include "core/power/triangle_edge_topology.h"

namespace voussoir {

// The point c with |c - p_a|^2 - w_a equal for the three corners: the
// intersection of the power bisectors.
Eigen::Vector2d weighted_circumcenter(const Eigen::Vector2d& p_a, const Eigen::Vector2d& p_b,
                                      const Eigen::Vector2d& p_c, double w_a, double w_b, double w_c);

// Liu Eq. 4 for one edge p_i -> p_j whose left and right faces have the weighted
// circumcentres c_left, c_right: sgn((c_left - c_right) . e_perp)
// |c_left - c_right| / |e|, e_perp = (p_j - p_i) rotated by +90 degrees.
// The one definition the power diagram, hodge_star_geometric and the viewer use.
double signed_dual_ratio(const Eigen::Vector2d& p_i, const Eigen::Vector2d& p_j, const Eigen::Vector2d& c_left,
                         const Eigen::Vector2d& c_right);

// V  #V by 2 plan positions; F  #F by 3; w  #V weights. Returns #F by 2.
Eigen::MatrixX2d weighted_circumcenters(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F,
                                        const Eigen::VectorXd& w);

// The same for polygons (a scene's own faces, CCW in plan): the weighted
// circumcentre of each face's first three corners, the power-diagram vertex
// dual to it while the polygon's corners are co-circular in the power sense.
//   V  #V by 2; faces #F polygons; w  #V weights
//   returns #F by 2, NaN for a face of fewer than three corners or whose first
//   three are collinear (|cross| <= 1e-7 x the product of the two sides)
Eigen::MatrixX2d weighted_circumcenters(const Eigen::MatrixX2d& V, const std::vector<std::vector<int>>& faces,
                                        const Eigen::VectorXd& w);

// Liu Eq. 5: the Hodge star from cotangents and weight differences. On a
// boundary edge only the term of its one triangle is present (the signed
// distance from that triangle's weighted circumcentre to the edge, over the
// edge length). Returns #E values aligned with topology.edges.
Eigen::VectorXd hodge_star_cotan(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F, const Eigen::VectorXd& w,
                                 const TriangleEdgeTopology& topology);

// Liu Eq. 4: the same quantity measured geometrically, sgn((c_left - c_right) .
// e_perp) |c_left - c_right| / |e|, with e_perp = (p_j - p_i) rotated by +90
// degrees. On a boundary edge, c_right is the power bisector's foot on the
// edge (so the value is the signed distance of c_left from the edge line
// over the edge length, as in Liu Eq. 5).
Eigen::VectorXd hodge_star_geometric(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F,
                                     const Eigen::VectorXd& w, const TriangleEdgeTopology& topology);

// Liu Eq. 5 is affine in the weights: star = cotan_part + J w. Returns J
// (#E by #V, at most 4 non-zeros a row); cotan_part is hodge_star_cotan
// with w = 0, i.e. the cotan Laplacian weights (star^0 of Liu Eq. 7).
Eigen::SparseMatrix<double> hodge_star_weight_jacobian(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F,
                                                       const TriangleEdgeTopology& topology);

// Liu Eq. 7: power-cell area of every vertex, 4 A_i = sum_j star_ij (|e_ij|^2 - w_j + w_i),
// valid for interior vertices (closed cells). Returns #V (boundary vertices: the
// area of their cell's part inside the triangles, i.e. the same sum).
Eigen::VectorXd power_cell_areas_from_hodge_star(const Eigen::MatrixX2d& V, const Eigen::VectorXd& w,
                                                 const TriangleEdgeTopology& topology,
                                                 const Eigen::VectorXd& hodge_star);

}  // namespace voussoir
