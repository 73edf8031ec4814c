#pragma once
// Random power weights for which a test mesh is a regular triangulation with
// margin: every interior edge's Hodge star (Liu et al. 2013 Eq. 4) above
// min_star, so the mesh is a true compression-only thrust network.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <random>

#include "core/power/hodge_star.h"
#include "tests/support/plan_lattice.h"

namespace voussoir::test_support {

// Weights of size `amplitude` x scale^2 (scale: the mesh spacing), redrawn up
// to 100 times until regular; a test failure (and zeros) when none is found.
inline Eigen::VectorXd regular_weights(const PlanMesh& mesh, const TriangleEdgeTopology& topology, double scale,
                                       double amplitude, std::mt19937& random, double min_star = 0.01) {
  std::uniform_real_distribution<double> weight(-amplitude, amplitude);
  for (int attempt = 0; attempt < 100; ++attempt) {
    Eigen::VectorXd w(mesh.V.rows());
    for (Eigen::Index v = 0; v < w.size(); ++v) w(v) = weight(random) * scale * scale;
    const Eigen::VectorXd star = hodge_star_cotan(mesh.V, mesh.F, w, topology);
    bool regular = true;
    for (Eigen::Index e = 0; e < star.size(); ++e) regular &= topology.is_boundary(e) || star(e) > min_star;
    if (regular) return w;
  }
  ADD_FAILURE() << "no regular weights found";
  return Eigen::VectorXd::Zero(mesh.V.rows());
}

}  // namespace voussoir::test_support
