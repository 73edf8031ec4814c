#pragma once
// The CLP programme behind rigid_block_equilibrium.h and
// rigid_block_margins.h: the equilibrium rows of a RigidBlockSystem, the
// friction pyramid rows for a given mu, and optional extra columns (equation
// slacks, a load factor). Internal to core/stability.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/stability/rigid_block_equilibrium.h"

namespace voussoir {

struct RigidBlockLp {
  // Minimise sum f_n (default), or the total slack, or -lambda; Feasibility:
  // no objective (any admissible forces).
  enum class Objective { NormalForces, Slack, LoadFactor, Feasibility } objective = Objective::NormalForces;
  double friction = 0.7;
  // RigidBlockOptions::inscribed_pyramid.
  bool inscribed_pyramid = false;
  // Objective::LoadFactor: 6 #free coefficients of lambda (scaled load) and
  // its upper bound.
  Eigen::VectorXd load_column;
  double load_cap = 1e6;
  // Check a verdict of infeasibility (or a numerical stop) by the primal
  // simplex from scratch; without it such a stop is returned as is.
  bool confirm_infeasible = true;
  // How CLP solves it from scratch (bench_stand BENCH_STAND_METHODS=all
  // times each). Default: the barrier without presolve or crossover (the
  // verdict and the forces need a feasible point, not a vertex), its normal
  // equations factorised by CHOLMOD's supernodal LL^T
  // (clp_supernodal_cholesky.h; 1.8x faster on the 1,214-block vault with
  // OpenBLAS, docs/stability.md); BarrierClpOrdering is the same barrier
  // with CLP's own factorisation and ordering, BarrierNoPresolve CLP's
  // factorisation ordered by CHOLMOD (the same fill, no gain measured),
  // BarrierClpSolve CLP's through ClpSolve::useBarrierNoCross.
  enum class Method {
    BarrierCrossover,
    Barrier,
    BarrierNoPresolve,
    BarrierClpOrdering,
    BarrierSupernodal,
    BarrierClpSolve,
    Dual,
    Primal,
    DualNoPresolve
  } method = Method::BarrierSupernodal;
  // Warm start: when it holds the basis status of an LP with the same
  // columns, the primal simplex starts from it; an optimal solve leaves its
  // basis here (an empty vector: barrier from scratch, then keep the basis).
  std::vector<unsigned char>* basis = nullptr;
};

struct RigidBlockLpSolution {
  // 0 optimal, 1 primal infeasible, other: CLP stopped without a verdict.
  int status = 0;
  int iterations = 0;
  double objective = 0;
  // 3 #C contact unknowns (scaled), then 2 x 6 #free slacks (Slack), or
  // lambda (LoadFactor).
  Eigen::VectorXd x;
  // #rows dual values y of the equilibrium rows (CLP's sign: a column's
  // reduced cost is its cost - a^T y); for Objective::Slack, with b^T y
  // above zero, a proof that the unrelaxed LP is infeasible.
  Eigen::VectorXd row_duals;
  int rows = 0, columns = 0;
  // CHOLMOD's flops per factorisation of the barrier's normal equations (0
  // when another method solved it).
  double factor_flops = 0;
  // Entries of CLP's stored factor (clp_barrier.h; 0 likewise), or of
  // CHOLMOD's with Method::BarrierSupernodal.
  double factor_entries = 0;
  // Method::BarrierSupernodal: factorisations by CHOLMOD and by CLP's own
  // (its fallback).
  int cholmod_factorisations = 0, clp_factorisations = 0;
};

RigidBlockLpSolution solve_rigid_block_lp(const RigidBlockSystem& system, const RigidBlockLp& lp);

// The free blocks and the supports whose interfaces carry a summed normal
// force above `tolerance` in the contact unknowns x (scaled), ascending.
void blocks_carrying_force(const RigidBlockSystem& system, const Eigen::VectorXd& x, double tolerance,
                           std::vector<int>& free_blocks, std::vector<int>& supports);

// |A x - b| of the equilibrium rows for the contact unknowns x (scaled).
Eigen::VectorXd rigid_block_residual(const RigidBlockSystem& system, const Eigen::VectorXd& x);

}  // namespace voussoir
