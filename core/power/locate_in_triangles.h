#pragma once
// Point location in a plan triangulation by a uniform grid of triangle
// bounding boxes (compressed rows), used for the heights of hidden vertices.
//   V #V by 2 positions; F #F by 3 triangles; points: vertex indices to locate.
// Returns, per point, a triangle containing it (the one with the largest
// smallest barycentric coordinate among the candidates), or -1 when none
// contains it within 1e-9.

#include <Eigen/Core>
#include <vector>

namespace voussoir {

std::vector<int> locate_in_triangles(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F, const std::vector<int>& points);

}  // namespace voussoir
