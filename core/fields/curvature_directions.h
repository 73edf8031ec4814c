#pragma once
// Principal curvatures of a target height field H(x, y) around each triangle
// of the plan mesh M, by osculating jets (Cazals and Pouget 2003, CGAL's
// Monge_via_jet_fitting; the reference of Panozzo et al. 2013 Sec. 4.2,
// heuristic 2): the sign of the Gaussian curvature finds the anticlastic
// parts, and the minimal-curvature direction, projected to plan, is the
// direction the force flow is soft-constrained to there.
//
// Curvatures are taken with the surface normal pointing up (+z), so on a
// vault (concave from below) the minimal curvature is the most negative one:
// the arching direction.

#include <Eigen/Core>

#include "core/bestfit/height_target.h"
#include "core/fields/plan_mesh.h"

namespace voussoir {

struct CurvatureOptions {
  // Samples of H lie within radius_factor x (longest edge of the triangle)
  // of its barycentre: the centre and two rings (6 and 12 points).
  double radius_factor = 1.5;
  int jet_degree = 2;    // degree of the fitted jet (>= 2; 19 samples allow up to 4)
  int monge_degree = 2;  // degree of the Monge form (curvatures need 2)
};

struct CurvatureDirections {
  // All #T (one per triangle of M).
  Eigen::VectorXd gaussian;       // K = k_max k_min
  Eigen::VectorXd k_max, k_min;   // principal curvatures, normal up
  Eigen::VectorXd min_direction;  // plan angle (radians from +x, in [0, pi)) of the minimal-curvature direction
  int anticlastic = 0;            // triangles with K < 0
  double seconds = 0;
};

// Inputs:
//   mesh    M: #V by 2 plan positions, #T by 3 triangles
//   target  the height field H(x, y)
// Output: per-triangle curvatures and minimal directions.
// Throws InputError for degrees out of range, NumericalFailure when a jet
// fit returns a non-finite curvature (e.g. H undefined near a triangle).
CurvatureDirections curvature_directions(const PlanTriangleMesh& mesh, const HeightTarget& target,
                                         const CurvatureOptions& options = {});

}  // namespace voussoir
