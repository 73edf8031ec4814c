#pragma once
// Triangles of a simple polygon in 3D (a cap or side face of a block,
// Panozzo et al. 2013 Sec. 6: "the generated non-planar faces are
// arbitrarily triangulated"). The triangulation chosen is the one whose worst
// triangle is best shaped in the polygon's best-fit plane (normal by
// Newell's method): the largest minimum of signed area over squared
// perimeter, by dynamic programming over the polygon's diagonals (O(n^3)).
// Why not any triangulation: a quad-dominant mesh has corners of nearly 180
// degrees (T-junctions), and on a curved surface such a corner rises out of
// the chord between its neighbours; a triangle with it as the tip is a
// sliver in the plane and a fin in 3D that folds the face through the
// block's side walls. The best worst triangle never has such a tip when
// another triangulation exists, and when that minimum is positive every
// triangle keeps the polygon's orientation in the plane, so the triangles
// cover the projected polygon once, without overlap.

#include <Eigen/Core>
#include <array>
#include <vector>

namespace voussoir {

// Inputs:
//   points   #P by 3 positions
//   polygon  corner rows of `points`, in order (either orientation)
// Output: #polygon - 2 triangles with the polygon's orientation (a fan from
// the first corner when the polygon has no area vector, e.g. all corners
// collinear).
std::vector<std::array<int, 3>> triangulate_polygon(const Eigen::MatrixX3d& points, const std::vector<int>& polygon);

// The area of a polygon in 3D: the sum of its triangles' areas
// (triangulate_polygon); for a planar polygon its plane area.
double triangulated_area(const Eigen::MatrixX3d& points, const std::vector<int>& polygon);

// The shape of triangle abc in the plane with normal `normal` (unit): twice
// its signed area over its squared perimeter, both in that plane; at most
// 1 / (6 sqrt 3) (equilateral), <= 0 when inverted or degenerate.
double triangle_shape_in_plane(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                               const Eigen::Vector3d& normal);

}  // namespace voussoir
