#pragma once
// The reciprocal (force) diagram of a form diagram with given force
// densities, when one exists (Panozzo et al. 2013 Sec. 3, Lemma 1 and Eq. 3):
// Gamma* integrated on the fixed plan from e*_e = q_e e_e in the least-squares
// sense, as best-fit and horizontal do (LeastSquaresReciprocal::
// integrate_force_diagram), then kept only when every pair is parallel and of
// length q_e |e_e| within the tolerance, i.e. when the plan is in horizontal
// equilibrium under q.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/bestfit/force_diagram.h"

namespace voussoir {

struct ReciprocalFromForceDensitiesOptions {
  double tolerance_deg = 0.01;        // largest angle between a pair (best-fit's default)
  double relative_length_tolerance = 1e-6;  // | |e*_e| - q_e |e_e| | over the largest q |e|
};

struct ReciprocalFromForceDensitiesResult {
  bool reciprocal = false;   // every pair parallel and of the force's length
  std::string reason;        // why not (in words a designer reads), empty when reciprocal
  ForceDiagram diagram;      // #D by 2 vertices, #E by 2 dual edges; empty when not reciprocal
  double max_angle_deg = 0;
  double max_relative_length_error = 0;
};

// Inputs:  plan            #V by 2 plan positions
//          faces           CCW polygons
//          edges           #E by 2
//          supported       #V flags
//          force_densities #E q (>= 0 for a compression-only diagram)
// Never throws: a topology the force diagram cannot be built on is a reason.
ReciprocalFromForceDensitiesResult reciprocal_from_force_densities(
    const Eigen::MatrixX2d& plan, const std::vector<std::vector<int>>& faces, const Eigen::MatrixX2i& edges,
    const std::vector<bool>& supported, const Eigen::VectorXd& force_densities,
    const ReciprocalFromForceDensitiesOptions& options = {});

}  // namespace voussoir
