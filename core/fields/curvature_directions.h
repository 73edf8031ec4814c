#pragma once
// Principal curvatures of a target height field H(x, y) around each triangle
// of the plan mesh M, by osculating jets (Cazals and Pouget 2003; the
// reference of Panozzo et al. 2013 Sec. 4.2, heuristic 2): the sign of the
// Gaussian curvature finds the anticlastic parts, and the minimal-curvature
// direction, projected to plan, is the direction the force flow is
// soft-constrained to there.
//
// H is sampled around the triangle's barycentre (the centre and two rings)
// and a jet is fitted to the samples by least squares, either
//   - PlanJet (default): the jet z = J(x, y) in the plan frame, which H
//     already is a height function over, so the least-squares operator is the
//     same for every triangle (one small matrix product each); curvatures
//     and directions of the graph of J follow from its first and second
//     fundamental forms, whose plan eigenvectors are the principal
//     directions projected to plan;
//   - CgalMonge: CGAL's Monge_via_jet_fitting, which first estimates the
//     frame by PCA of the samples (made for point clouds; about 50 times
//     slower), the principal directions then projected to plan.
//
// Curvatures are taken with the surface normal pointing up (+z), so on a
// vault (concave from below) the minimal curvature is the most negative one:
// the arching direction.

#include <Eigen/Core>

#include "core/bestfit/height_target.h"
#include "core/fields/plan_mesh.h"

namespace voussoir {

enum class CurvatureMethod { PlanJet, CgalMonge };

struct CurvatureOptions {
  CurvatureMethod method = CurvatureMethod::PlanJet;
  // Samples of H lie within radius_factor x (longest edge of the triangle)
  // of its barycentre: the centre and two rings (6 and 12 points).
  double radius_factor = 1.5;
  int jet_degree = 2;    // degree of the fitted jet, 2 to 4
  int monge_degree = 2;  // CgalMonge: degree of the Monge form (curvatures need 2)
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
