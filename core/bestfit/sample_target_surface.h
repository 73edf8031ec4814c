#pragma once
// The target surface a best-fit result is measured against when the target is
// a function (Panozzo et al. 2013 Sec. 5: d_H between the fitted surface and
// H): H sampled on the plan's triangles, each split k x k.

#include <Eigen/Core>
#include <vector>

#include "core/bestfit/hausdorff_distance.h"
#include "core/bestfit/height_target.h"

namespace voussoir {

// Inputs:
//   target        H(x, y)
//   plan          #V by 2 plan positions
//   faces         polygons CCW in plan, fan-split from their first corner
//   subdivisions  k (at least 1): every fan triangle becomes k^2 triangles
// Output: (k + 1)(k + 2) / 2 points per fan triangle at (x, y, H(x, y)) and
// their k^2 triangles, in the faces' order (points on shared sides repeated).
TriangleMesh sample_target_surface(const HeightTarget& target, const Eigen::MatrixX2d& plan,
                                   const std::vector<std::vector<int>>& faces, int subdivisions);

}  // namespace voussoir
