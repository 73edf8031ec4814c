#pragma once
// The largest vertical equilibrium residual of a scene's thrust network, relative to its largest load.

#include <Eigen/Dense>

#include "core/scene.h"
#include "core/vertical_equilibrium.h"

namespace voussoir::test_support {

inline double scene_equilibrium_residual(const Scene& scene) {
  const Eigen::VectorXd residual = vertical_equilibrium_residuals(scene.edges, scene.force_densities, scene.loads,
                                                                  scene.vertices.col(2), scene.supported_mask());
  return residual.cwiseAbs().maxCoeff() / scene.loads.cwiseAbs().maxCoeff();
}

}  // namespace voussoir::test_support
