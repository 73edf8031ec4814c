#pragma once
// The locally regular triangulation of weighted points from a given plan
// triangulation (Liu et al. 2013, Sec. 3.2, "Constructing the regular
// triangulation"): the edge-flip algorithm generalised from Lawson's with
// hidden-vertex removal, on a triangulation that may have holes, a concave
// boundary and overlaps (it only needs a consistently oriented manifold).
//   Step 1: flip every flippable edge (interior, not locally regular, i.e.
//           negative Hodge star, and with a strictly convex quadrilateral)
//           until none is left.
//   Step 2: a non-locally-regular edge with a non-convex quadrilateral has a
//           hidden vertex at the reflex corner: remove it with its triangles,
//           re-triangulate the hole (ear clipping), go to Step 1.
//   Step 3: output.
// Boundary edges are never flipped and boundary vertices never removed; a
// non-regular edge that cannot be resolved is reported, not hidden.
//
// Inputs:  V #V by 2; w #V weights; F #F by 3 CCW initial triangles.
// Outputs: triangles #F' by 3 CCW; hidden_vertices (removed vertices plus
//          vertices of no initial triangle), counters.
// Step 1 is the flip engine of core/power/lawson_flips.h with
// LawsonLocalTest::lifted_rows (the sign of the lifted-point orientation, that
// of the Hodge star of Liu Eq. 4, with a relative tolerance so that
// co-circular quadrilaterals are not flipped back and forth) and the edge stack.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace voussoir {

struct LocallyRegularOptions {
  double relative_tolerance = 1e-12;  // an edge is non-regular when its power test is below -tol x scale
  long long max_flips = -1;           // -1: 50 #F + 10000
};

struct LocallyRegularResult {
  bool success = false;
  std::string message;
  Eigen::MatrixX3i triangles;          // #F' by 3 CCW
  std::vector<int> hidden_vertices;    // ascending
  std::vector<int> removed_vertices;   // the ones removed in Step 2, in order of removal
  long long edge_flips = 0;
  int rounds = 0;                      // Step 1 passes
  int unresolved_non_regular_edges = 0;  // non-regular edges left (at the boundary or in overlaps)
  double seconds = 0;
};

LocallyRegularResult locally_regular_triangulation(const Eigen::MatrixX2d& V, const Eigen::VectorXd& w,
                                                   const Eigen::MatrixX3i& F, const LocallyRegularOptions& options = {});

}  // namespace voussoir
