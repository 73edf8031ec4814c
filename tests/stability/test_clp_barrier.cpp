// CLP's barrier with CHOLMOD's ordering (core/stability/clp_barrier.h)
// against CLP's own ordering on the rigid-block LPs: the same verdict and the
// same least total compression, every equation met.

#include <gtest/gtest.h>

#include <cmath>

#include "core/stability/block_assembly_generators.h"
#include "core/stability/rigid_block_equilibrium.h"
#include "core/stability/rigid_block_lp.h"

namespace voussoir {
namespace {

RigidBlockLpSolution solve(const RigidBlockSystem& system, RigidBlockLp::Method method) {
  RigidBlockLp lp;
  lp.method = method;
  lp.confirm_infeasible = false;
  return solve_rigid_block_lp(system, lp);
}

TEST(ClpBarrier, CholmodOrderingGivesClpsOptimum) {
  for (const BlockAssembly& assembly : {staggered_barrel_vault(4, 12), semicircular_arch(40, 0.13, 2.0)}) {
    const RigidBlockSystem system = precompute_rigid_blocks(assembly);
    const RigidBlockLpSolution cholmod = solve(system, RigidBlockLp::Method::BarrierNoPresolve);
    const RigidBlockLpSolution clp = solve(system, RigidBlockLp::Method::BarrierClpOrdering);
    ASSERT_EQ(cholmod.status, 0);
    ASSERT_EQ(clp.status, 0);
    EXPECT_GT(cholmod.factor_flops, 0);
    EXPECT_EQ(clp.factor_flops, 0);
    // Both report the factor CLP stored.
    EXPECT_GT(cholmod.factor_entries, 0);
    EXPECT_GT(clp.factor_entries, 0);
    EXPECT_NEAR(cholmod.objective, clp.objective, 1e-6 * std::abs(clp.objective));
    const Eigen::Index unknowns = 3 * system.contact_points.rows();
    EXPECT_LT(rigid_block_residual(system, cholmod.x.head(unknowns)).maxCoeff(), 1e-7);
    // No tension: every corner's normal force >= 0 (scaled units).
    for (Eigen::Index c = 0; c < system.contact_points.rows(); ++c) EXPECT_GE(cholmod.x(3 * c), -1e-7);
  }
}

TEST(ClpBarrier, BothOrderingsFindTheThinArchInfeasible) {
  // t/R = 0.09 < 0.1075 (Milankovitch 1907): no admissible forces.
  const RigidBlockSystem system = precompute_rigid_blocks(semicircular_arch(40, 0.09, 2.0));
  RigidBlockLp lp;
  lp.friction = 100;
  for (auto method : {RigidBlockLp::Method::BarrierNoPresolve, RigidBlockLp::Method::BarrierClpOrdering}) {
    lp.method = method;
    EXPECT_EQ(solve_rigid_block_lp(system, lp).status, 1);
  }
}

}  // namespace
}  // namespace voussoir
