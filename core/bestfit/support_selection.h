#pragma once
// Supported vertices B of a form diagram (Panozzo et al. 2013 Sec. 3: "a set
// of supported points B in Omega"), chosen by index or by geometry:
//   - whole boundary, or the outer loop only, or the hole loops only,
//   - boundary segments: boundary vertices within `tolerance` (plan) of a
//     polyline, e.g. the two end lines of a spiral stair,
//   - interior points or short curves (pillars): every vertex within
//     `tolerance` of the point or polyline; a point with no vertex that close
//     takes its nearest vertex,
//   - explicit vertex indices.

#include <Eigen/Core>
#include <vector>

namespace voussoir {

struct SupportSelection {
  bool whole_boundary = false;
  bool outer_boundary = false;
  bool hole_boundaries = false;
  std::vector<std::vector<Eigen::Vector2d>> boundary_polylines;  // keep boundary vertices near these
  std::vector<std::vector<Eigen::Vector2d>> interior_polylines;  // keep any vertex near these (1 point = pillar)
  std::vector<int> indices;
  double tolerance = 1e-6;
};

// vertices #V by >= 2; boundary_loops as from boundary_loops() (outer first).
// Returns the sorted, unique supported vertex indices. Throws InputError for an
// out-of-range index.
std::vector<int> select_supports(const Eigen::MatrixXd& vertices, const std::vector<std::vector<int>>& boundary_loops,
                                 const SupportSelection& selection);

}  // namespace voussoir
