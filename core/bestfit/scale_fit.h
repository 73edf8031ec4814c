#pragma once
// Scale fit (Panozzo et al. 2013 Eq. 15-17), solved exactly: among the
// surfaces of one reciprocal pair with Gamma* scaled uniformly,
//     argmin_{z, r} |z - h|^2  s.t.  C_U^T D_w C z - r p = 0,  z_B = H_B,  r > 0.
// Because z_U = a + r b with K a = -K_UB z_B (no load) and K b = p_U (no
// support height), the optimum is r = b.(h_U - a) / b.b. Scaling the loads by
// r is scaling the force densities by 1/r, so the caller divides w (and Gamma*)
// by r.

#include <Eigen/Core>
#include <string>

#include "core/bestfit/fit_objective.h"

namespace voussoir {

struct ScaleFitResult {
  bool success = false;
  std::string message;   // why not, e.g. r <= 0: the target lies below what any load can push
  double scale = 1;      // r
  Eigen::VectorXd heights;  // #V z of the scaled solution (w / r)
  double energy = 0;        // |z_U - h_U|^2 at the optimum
};

// force_densities #E; loads #V; targets #V (read everywhere: supports take
// their target heights). `objective` is reused for its kept factorisation.
ScaleFitResult scale_fit(FitObjective& objective, const Eigen::VectorXd& force_densities,
                         const Eigen::VectorXd& loads, const Eigen::VectorXd& targets);

}  // namespace voussoir
