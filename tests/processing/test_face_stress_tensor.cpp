// Face stress tensors from primal + reciprocal diagrams against the Airy
// stress cof(Hess Phi) (Vouga et al. 2012 Sec. 2.1): exact on interior faces of
// lattices for any positive-definite quadratic Phi (w = |p|^2 - 2 Phi, regular
// triangulation), at several scales; symmetric; close on jittered meshes.

#include "core/processing/face_stress_tensor.h"

#include <gtest/gtest.h>

#include "core/power/hodge_star.h"
#include "core/processing/plan_grid_triangulation.h"
#include "core/processing/power_mesh.h"
#include "core/processing/stress_potential.h"
#include "core/processing/weighted_edge_flips.h"

namespace voussoir {
namespace {

PowerMesh sampled(const PlanTriangulation& plan, const StressPotentialField& phi) {
  PowerMesh mesh{plan.V, Eigen::VectorXd(plan.V.rows()), plan.F, {}, {}, {}};
  for (Eigen::Index i = 0; i < plan.V.rows(); ++i) mesh.w(i) = phi.weight(plan.V.row(i).transpose());
  EXPECT_TRUE(flip_to_locally_regular(mesh.V, mesh.w, mesh.F, 1e-12).success);
  update_power_mesh(mesh);
  return mesh;
}

TEST(FaceStressTensor, ExactOnLatticesForQuadraticPotentials) {
  for (double scale : {1e-2, 1.0, 1e2}) {
    for (const QuadraticPotential& q : {QuadraticPotential{0.5, 0.5, 0}, QuadraticPotential{1, 5, 1},
                                        QuadraticPotential{3, 0.7, -0.4, 0.2, 1, 2}}) {
      const int n = 10;
      PlanTriangulation plan = plan_grid_triangulation(n, 0, 0, scale, scale, 0.0, 0, GridDiagonals::Uniform);
      const auto phi = make_quadratic_potential(q);
      const PowerMesh mesh = sampled(plan, *phi);
      const auto stress = face_stress_tensors(mesh.V, mesh.F, mesh.topology.edges, mesh.hodge_star);
      const Eigen::Matrix2d analytic = airy_stress_from_hessian(phi->hessian(Eigen::Vector2d::Zero()));
      const std::vector<bool> boundary = boundary_vertex_mask(mesh.topology, static_cast<int>(mesh.V.rows()));
      for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
        bool interior = true;
        for (int c = 0; c < 3; ++c) interior = interior && !boundary[mesh.F(f, c)];
        EXPECT_LT((stress[f] - stress[f].transpose()).norm(), 1e-9 * analytic.norm());
        if (interior) { EXPECT_LT((stress[f] - analytic).norm(), 1e-8 * analytic.norm()) << "face " << f; }
      }
    }
  }
}

TEST(FaceStressTensor, CloseOnJitteredMeshes) {
  const auto phi = make_quadratic_potential({0.5, 0.5, 0});
  PlanTriangulation plan = plan_grid_triangulation(16, -1, -1, 1, 1, 0.15, 5);
  const PowerMesh mesh = sampled(plan, *phi);
  const auto stress = face_stress_tensors(mesh.V, mesh.F, mesh.topology.edges, mesh.hodge_star);
  const StressDeviation deviation =
      face_stress_deviation(mesh.V, mesh.F, stress, airy_stress_from_hessian(Eigen::Matrix2d::Identity()));
  EXPECT_LT(deviation.area_weighted_mean, 0.5);
  EXPECT_GT(deviation.maximum, 0);
}

}  // namespace
}  // namespace voussoir
