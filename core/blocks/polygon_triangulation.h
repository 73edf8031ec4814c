#pragma once
// Triangles of a simple polygon in 3D that is nearly planar (a cap or side
// face of a block): ear clipping in the polygon's best-fit plane (normal by
// Newell's method). Corners of 180 degrees, which a quad-dominant mesh has
// wherever an edge of a neighbour ends on a side (a T-junction), never make
// a zero-area triangle, as a fan from a fixed corner would; each step
// clips the best-shaped ear.

#include <Eigen/Core>
#include <array>
#include <vector>

namespace voussoir {

// Inputs:
//   points   #P by 3 positions
//   polygon  corner rows of `points`, in order (either orientation)
// Output: #polygon - 2 triangles with the polygon's orientation, each of
// positive area in the plane (a polygon with no such triangulation, e.g. all
// corners collinear, falls back to a fan).
std::vector<std::array<int, 3>> triangulate_polygon(const Eigen::MatrixX3d& points, const std::vector<int>& polygon);

}  // namespace voussoir
