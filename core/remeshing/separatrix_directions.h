#pragma once
// The directions in which field lines leave a singular point of a cross
// field: 4 - k of them at a point of index k/4 (three at +1/4, five at
// -1/4). Traced first, these separatrices meet at one vertex of valence
// 4 - k, so the singular cell is cut into quads instead of staying one
// polygon (the separatrices that partition a quad layout: Bommes et al.
// 2013, "Quad-mesh generation and processing: a survey"; Eppstein et al.
// 2008, motorcycle graphs). Panozzo et al. 2013 Sec. 4.2 allows polygons
// there; this is an option of Gamma_+ (FieldAlignedQuadsOptions).

#include "core/remeshing/cross_field_sampler.h"

#include <Eigen/Core>
#include <vector>

namespace voussoir {

struct SingularPoint {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  int index_numerator = 0;  // index = index_numerator / 4
};

// Inputs:
//   field    the cross field and point location
//   point    the singular point
//   index    k of the index k/4 (+1 or -1 on the examples)
//   radius   of the circle about `point` on which the field is read
// Output: 4 - k unit directions, counter-clockwise, in which the cross on
// the circle points radially; empty when the circle leaves the domain or
// the field on it does not show 4 - k such directions (a pair of
// singularities closer than `radius`, or noise).
std::vector<Eigen::Vector2d> separatrix_directions(const CrossFieldSampler& field, const Eigen::Vector2d& point,
                                                   int index, double radius);

}  // namespace voussoir
