// The cross product of two plan vectors (its z component): twice the signed
// area of the triangle they span, positive when b turns counter-clockwise
// from a. One definition for core's files.
#pragma once

#include <Eigen/Core>

namespace voussoir {

// Inputs:
//   a, b  2 by 1 plan vectors
// Output: a.x * b.y - a.y * b.x
inline double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace voussoir
