// The rigid-block LP's solve paths (core/stability/rigid_block_lp.h): every
// CLP method gives the same least total compression with every equation met,
// an arch below the Milankovitch thickness is infeasible by every barrier
// path, and a saved optimal basis re-solves to the same optimum.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/stability/block_assembly_generators.h"
#include "core/stability/rigid_block_equilibrium.h"
#include "core/stability/rigid_block_lp.h"

namespace voussoir {
namespace {

using Method = RigidBlockLp::Method;
const Method kMethods[] = {Method::BarrierCrossover,  Method::Barrier,           Method::BarrierNoPresolve,
                           Method::BarrierClpOrdering, Method::BarrierSupernodal, Method::BarrierClpSolve,
                           Method::Dual,               Method::Primal,            Method::DualNoPresolve};

double max_residual(const RigidBlockSystem& system, const RigidBlockLpSolution& solution) {
  return rigid_block_residual(system, solution.x.head(3 * system.contact_points.rows())).maxCoeff();
}

TEST(RigidBlockLp, EveryMethodCarriesTheBoxsWeightWithNoMore) {
  // One box on a level support: the normal forces sum to its weight (1 in
  // the LP's units, the mean free-block weight), friction carries nothing.
  const RigidBlockSystem system = precompute_rigid_blocks(box_on_support());
  for (Method method : kMethods) {
    RigidBlockLp lp;
    lp.method = method;
    const RigidBlockLpSolution solution = solve_rigid_block_lp(system, lp);
    ASSERT_EQ(solution.status, 0) << static_cast<int>(method);
    EXPECT_NEAR(solution.objective, 1.0, 1e-7) << static_cast<int>(method);
    EXPECT_LT(max_residual(system, solution), 1e-7) << static_cast<int>(method);
    // One interface, one frame: the corners' friction forces cancel (they
    // may be any self-balanced set), each inside the pyramid.
    Eigen::Vector2d tangential = Eigen::Vector2d::Zero();
    for (Eigen::Index c = 0; c < system.contact_points.rows(); ++c) {
      const double fn = solution.x(3 * c);
      EXPECT_GE(fn, -1e-9);
      EXPECT_LE(std::abs(solution.x(3 * c + 1)), lp.friction * fn + 1e-9);
      EXPECT_LE(std::abs(solution.x(3 * c + 2)), lp.friction * fn + 1e-9);
      tangential += solution.x.segment<2>(3 * c + 1);
    }
    EXPECT_LT(tangential.norm(), 1e-7) << static_cast<int>(method);
  }
}

TEST(RigidBlockLp, MethodsAgreeOnTheVaultsLeastCompression) {
  const RigidBlockSystem system = precompute_rigid_blocks(staggered_barrel_vault(3, 10));
  RigidBlockLp lp;
  lp.method = Method::BarrierCrossover;
  const RigidBlockLpSolution reference = solve_rigid_block_lp(system, lp);
  ASSERT_EQ(reference.status, 0);
  for (Method method : {Method::BarrierNoPresolve, Method::BarrierClpOrdering, Method::BarrierSupernodal, Method::Dual}) {
    lp.method = method;
    const RigidBlockLpSolution solution = solve_rigid_block_lp(system, lp);
    ASSERT_EQ(solution.status, 0) << static_cast<int>(method);
    EXPECT_NEAR(solution.objective, reference.objective, 1e-6 * reference.objective) << static_cast<int>(method);
    EXPECT_LT(max_residual(system, solution), 1e-7) << static_cast<int>(method);
  }
}

TEST(RigidBlockLp, ThinArchIsInfeasibleAndItsSlackPositive) {
  // t/R = 0.09 < 0.1075 (Milankovitch 1907), sliding excluded by mu = 100.
  const RigidBlockSystem system = precompute_rigid_blocks(semicircular_arch(40, 0.09, 2.0));
  RigidBlockLp lp;
  lp.friction = 100;
  for (Method method : {Method::BarrierCrossover, Method::Barrier, Method::BarrierNoPresolve,
                        Method::BarrierClpOrdering, Method::BarrierSupernodal, Method::BarrierClpSolve}) {
    lp.method = method;
    lp.objective = RigidBlockLp::Objective::NormalForces;
    EXPECT_EQ(solve_rigid_block_lp(system, lp).status, 1) << static_cast<int>(method);
    // The relaxed LP is always feasible, and needs slack: 2 x 6 #free slack
    // columns after the 3 #C contact unknowns.
    lp.objective = RigidBlockLp::Objective::Slack;
    const RigidBlockLpSolution relaxed = solve_rigid_block_lp(system, lp);
    ASSERT_EQ(relaxed.status, 0) << static_cast<int>(method);
    EXPECT_GT(relaxed.objective, 1e-6) << static_cast<int>(method);
    EXPECT_EQ(relaxed.columns, 3 * system.contact_points.rows() + 2 * system.rhs.size());
    EXPECT_NEAR(relaxed.x.tail(2 * system.rhs.size()).sum(), relaxed.objective, 1e-9);
  }
}

TEST(RigidBlockLp, SavedBasisReSolvesToTheSameOptimum) {
  const RigidBlockSystem system = precompute_rigid_blocks(semicircular_arch(20, 0.15, 2.0));
  std::vector<unsigned char> basis;
  RigidBlockLp lp;
  lp.basis = &basis;
  const RigidBlockLpSolution first = solve_rigid_block_lp(system, lp);
  ASSERT_EQ(first.status, 0);
  ASSERT_EQ(static_cast<Eigen::Index>(basis.size()), 4 * system.contact_points.rows() + system.rhs.size());
  const RigidBlockLpSolution again = solve_rigid_block_lp(system, lp);
  ASSERT_EQ(again.status, 0);
  EXPECT_NEAR(again.objective, first.objective, 1e-9 * first.objective);
  EXPECT_LT(max_residual(system, again), 1e-7);
}

}  // namespace
}  // namespace voussoir
