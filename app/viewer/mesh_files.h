#pragma once
// What the STL, OBJ and CSV writers of the blocks (block_export.h) and of
// the surface (surface_export.h) share (GL-free).

#include <Eigen/Core>
#include <string>

namespace voussoir::viewer {

// Binary STL: an 80-byte header holding `title`, the triangle count, and per
// triangle of `triangles` (#T by 3 rows of `points`, #P by 3) its unit normal
// (zero for a degenerate one) and corners as floats, little-endian.
std::string binary_stl(const std::string& title, const Eigen::MatrixX3d& points, const Eigen::MatrixX3i& triangles);

// A double written so that it reads back to the same double ("%.17g").
std::string exact_number(double value);

}  // namespace voussoir::viewer
