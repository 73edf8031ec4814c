// CLP's barrier with CHOLMOD's ordering (core/stability/clp_barrier.h), and
// with CHOLMOD's supernodal factorisation (clp_supernodal_cholesky.h),
// against CLP's own ordering on the rigid-block LPs: the same verdict and the
// same least total compression, every equation met.

#include <gtest/gtest.h>

#include <coin/ClpSimplex.hpp>

#include <cmath>
#include <vector>

#include "core/stability/block_assembly_generators.h"
#include "core/stability/clp_barrier.h"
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

// Both found the optimum, the same least total compression, with every
// equation met and no tension (every corner's normal force >= 0, scaled units).
void expect_clps_optimum(const RigidBlockSystem& system, const RigidBlockLpSolution& solution,
                         const RigidBlockLpSolution& clp) {
  ASSERT_EQ(solution.status, 0);
  ASSERT_EQ(clp.status, 0);
  EXPECT_GT(solution.factor_flops, 0);
  EXPECT_EQ(clp.factor_flops, 0);
  EXPECT_GT(solution.factor_entries, 0);
  EXPECT_GT(clp.factor_entries, 0);
  EXPECT_NEAR(solution.objective, clp.objective, 1e-6 * std::abs(clp.objective));
  const Eigen::Index unknowns = 3 * system.contact_points.rows();
  EXPECT_LT(rigid_block_residual(system, solution.x.head(unknowns)).maxCoeff(), 1e-7);
  for (Eigen::Index c = 0; c < system.contact_points.rows(); ++c) EXPECT_GE(solution.x(3 * c), -1e-7);
}

TEST(ClpBarrier, CholmodOrderingGivesClpsOptimum) {
  for (const BlockAssembly& assembly : {staggered_barrel_vault(4, 12), semicircular_arch(40, 0.13, 2.0)}) {
    const RigidBlockSystem system = precompute_rigid_blocks(assembly);
    expect_clps_optimum(system, solve(system, RigidBlockLp::Method::BarrierNoPresolve),
                        solve(system, RigidBlockLp::Method::BarrierClpOrdering));
  }
}

TEST(ClpBarrier, SupernodalFactorisationGivesClpsOptimum) {
  for (const BlockAssembly& assembly : {staggered_barrel_vault(4, 12), semicircular_arch(40, 0.13, 2.0)}) {
    const RigidBlockSystem system = precompute_rigid_blocks(assembly);
    const RigidBlockLpSolution supernodal = solve(system, RigidBlockLp::Method::BarrierSupernodal);
    const RigidBlockLpSolution clp = solve(system, RigidBlockLp::Method::BarrierClpOrdering);
    expect_clps_optimum(system, supernodal, clp);
    // Every barrier iteration factorised, by CHOLMOD unless it found a pivot not positive.
    EXPECT_GT(supernodal.cholmod_factorisations, 0);
    EXPECT_GE(supernodal.cholmod_factorisations + supernodal.clp_factorisations, supernodal.iterations);
    EXPECT_EQ(clp.cholmod_factorisations + clp.clp_factorisations, 0);
  }
}

TEST(ClpBarrier, SupernodalFactorisationGivesTheRelaxedLpsSlack) {
  // The relaxed LP's slack columns have one row each: groups of one row.
  const RigidBlockSystem system = precompute_rigid_blocks(semicircular_arch(40, 0.09, 2.0));
  RigidBlockLp lp;
  lp.friction = 100;
  lp.objective = RigidBlockLp::Objective::Slack;
  lp.confirm_infeasible = false;
  lp.method = RigidBlockLp::Method::BarrierClpOrdering;
  const RigidBlockLpSolution clp = solve_rigid_block_lp(system, lp);
  lp.method = RigidBlockLp::Method::BarrierSupernodal;
  const RigidBlockLpSolution supernodal = solve_rigid_block_lp(system, lp);
  ASSERT_EQ(clp.status, 0);
  ASSERT_EQ(supernodal.status, 0);
  EXPECT_GT(supernodal.objective, 1e-6);
  EXPECT_NEAR(supernodal.objective, clp.objective, 1e-6 * clp.objective);
}

// min sum x, x >= 0, rows r = 0..6: x_r + x_{r+3} = 1, and row 7 a copy of
// row 0 (a dependent row, which CLP's own factorisation drops); with
// `empty_row`, a row 8 without entries, = 0 (its diagonal in A D A^T is 0).
void load_lp_with_a_dependent_row(ClpSimplex& model, bool empty_row) {
  const int columns = 10, rows = empty_row ? 9 : 8;
  std::vector<std::vector<int>> rows_of(columns);
  for (int r = 0; r < 7; ++r) {
    rows_of[r].push_back(r);
    rows_of[r + 3].push_back(r);
  }
  rows_of[0].push_back(7);
  rows_of[3].push_back(7);
  std::vector<int> start = {0}, index;
  std::vector<double> value;
  for (const auto& in : rows_of) {
    for (int r : in) index.push_back(r), value.push_back(1.0);
    start.push_back(static_cast<int>(index.size()));
  }
  const std::vector<double> lower(columns, 0.0), upper(columns, 1e30), cost(columns, 1.0);
  std::vector<double> rhs(rows, 1.0);
  if (empty_row) rhs[8] = 0;
  model.loadProblem(columns, rows, start.data(), index.data(), value.data(), lower.data(), upper.data(), cost.data(),
                    rhs.data(), rhs.data());
  model.setLogLevel(0);
}

// The supernodal barrier's optimum against the primal simplex's; returns its figures.
ClpBarrierResult expect_simplex_optimum(bool empty_row) {
  ClpSimplex reference, supernodal;
  load_lp_with_a_dependent_row(reference, empty_row);
  load_lp_with_a_dependent_row(supernodal, empty_row);
  reference.primal();
  EXPECT_EQ(reference.status(), 0);
  ClpBarrierOptions options;
  options.factorisation = ClpBarrierOptions::Factorisation::CholmodSupernodal;
  const ClpBarrierResult result = solve_clp_barrier(supernodal, options);
  EXPECT_EQ(result.status, 0);
  EXPECT_GE(result.cholmod_factorisations + result.clp_factorisations, result.iterations);
  EXPECT_NEAR(supernodal.objectiveValue(), reference.objectiveValue(), 1e-6);
  for (int r = 0; r < 8; ++r) EXPECT_NEAR(supernodal.primalRowSolution()[r], 1.0, 1e-6);
  return result;
}

TEST(ClpBarrier, SupernodalFactorisationSolvesAnLpWithADependentRow) {
  // The copied row's pivot comes out tiny, positive or not by rounding (here positive: CHOLMOD took every
  // iteration), so either factorisation may take one; the optimum must be the simplex's either way.
  expect_simplex_optimum(false);
}

TEST(ClpBarrier, SupernodalFactorisationFallsBackToClpsOnAnEmptyRow) {
  // A zero diagonal: every iteration by CLP's factorisation, which drops the row.
  const ClpBarrierResult result = expect_simplex_optimum(true);
  EXPECT_GT(result.clp_factorisations, 0);
  EXPECT_EQ(result.cholmod_factorisations, 0);
  // No CHOLMOD factor was used: its figures are absent, CLP's factor is reported.
  EXPECT_EQ(result.factor_nonzeros, 0);
  EXPECT_EQ(result.factor_flops, 0);
  EXPECT_GT(result.factor_entries, 0);
}

TEST(ClpBarrier, BothOrderingsFindTheThinArchInfeasible) {
  // t/R = 0.09 < 0.1075 (Milankovitch 1907): no admissible forces.
  const RigidBlockSystem system = precompute_rigid_blocks(semicircular_arch(40, 0.09, 2.0));
  RigidBlockLp lp;
  lp.friction = 100;
  for (auto method : {RigidBlockLp::Method::BarrierNoPresolve, RigidBlockLp::Method::BarrierClpOrdering,
                      RigidBlockLp::Method::BarrierSupernodal}) {
    lp.method = method;
    EXPECT_EQ(solve_rigid_block_lp(system, lp).status, 1);
  }
}

}  // namespace
}  // namespace voussoir
