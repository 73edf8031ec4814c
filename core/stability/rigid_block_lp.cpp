#include "core/stability/rigid_block_lp.h"

#include "core/stability/clp_barrier.h"

#include <coin/ClpSimplex.hpp>
#include <coin/ClpSolve.hpp>
#include <coin/CoinPackedMatrix.hpp>
#include <Eigen/SparseCore>
#include <vector>

namespace voussoir {
namespace {

// The pyramid's edge k in the interface frame: (1, s1 mu, s2 mu); the
// inscribed pyramid's are (1, +-mu, 0) and (1, 0, +-mu).
constexpr double kEdgeSigns[2][4][2] = {{{1, 1}, {1, -1}, {-1, 1}, {-1, -1}}, {{1, 0}, {-1, 0}, {0, 1}, {0, -1}}};

// The equilibrium matrix in the pyramid-edge unknowns: column 4 c + k is the
// equilibrium column of contact c's edge k, E (n + s1 mu t1 + s2 mu t2).
Eigen::SparseMatrix<double> edge_matrix(const RigidBlockSystem& system, double mu, bool inscribed, int columns) {
  const auto& signs = kEdgeSigns[inscribed ? 1 : 0];
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(4 * system.values.size());
  for (size_t e = 0; e < system.values.size(); ++e) {
    const int c = system.columns[e] / 3, j = system.columns[e] % 3;
    for (int k = 0; k < 4; ++k) {
      const double weight = j == 0 ? 1.0 : mu * signs[k][j - 1];
      if (weight != 0) triplets.emplace_back(system.rows[e], 4 * c + k, system.values[e] * weight);
    }
  }
  Eigen::SparseMatrix<double> matrix(static_cast<Eigen::Index>(system.rhs.size()), columns);
  matrix.setFromTriplets(triplets.begin(), triplets.end());
  return matrix;
}

// Every row activity within tolerance of its bounds, every column within its
// bounds (scaled units).
bool within_bounds(ClpSimplex& model, double tolerance) {
  const double* rows = model.primalRowSolution();
  const double* columns = model.primalColumnSolution();
  for (int r = 0; r < model.numberRows(); ++r)
    if (!(rows[r] >= model.rowLower()[r] - tolerance && rows[r] <= model.rowUpper()[r] + tolerance)) return false;
  for (int c = 0; c < model.numberColumns(); ++c)
    if (!(columns[c] >= model.columnLower()[c] - tolerance && columns[c] <= model.columnUpper()[c] + tolerance))
      return false;
  return true;
}

}  // namespace

RigidBlockLpSolution solve_rigid_block_lp(const RigidBlockSystem& system, const RigidBlockLp& lp) {
  const int contacts = static_cast<int>(system.contact_points.rows());
  const int equations = static_cast<int>(system.rhs.size());
  const int edge_columns = 4 * contacts;
  const bool slack = lp.objective == RigidBlockLp::Objective::Slack;
  const bool load = lp.objective == RigidBlockLp::Objective::LoadFactor;
  const int extra = (slack ? 2 * equations : 0) + (load ? 1 : 0);
  const int columns = edge_columns + extra;
  const double inf = COIN_DBL_MAX;

  Eigen::SparseMatrix<double> matrix = edge_matrix(system, lp.friction, lp.inscribed_pyramid, columns);
  if (slack || load) {
    std::vector<Eigen::Triplet<double>> triplets;
    for (int k = 0; k < matrix.outerSize(); ++k)
      for (Eigen::SparseMatrix<double>::InnerIterator it(matrix, k); it; ++it)
        triplets.emplace_back(it.row(), it.col(), it.value());
    for (int r = 0; r < equations; ++r) {
      if (slack) {
        triplets.emplace_back(r, edge_columns + 2 * r, 1.0);
        triplets.emplace_back(r, edge_columns + 2 * r + 1, -1.0);
      }
      if (load && lp.load_column(r) != 0) triplets.emplace_back(r, edge_columns, lp.load_column(r));
    }
    matrix.setFromTriplets(triplets.begin(), triplets.end());
  }
  matrix.makeCompressed();

  std::vector<double> column_lower(columns, 0.0), column_upper(columns, inf), cost(columns, 0.0);
  if (lp.objective == RigidBlockLp::Objective::NormalForces)
    for (int k = 0; k < edge_columns; ++k) cost[k] = 1.0;
  if (slack)
    for (int k = edge_columns; k < columns; ++k) cost[k] = 1.0;
  if (load) {
    column_upper[edge_columns] = lp.load_cap;
    cost[edge_columns] = -1.0;
  }
  std::vector<double> row_bound(system.rhs.data(), system.rhs.data() + equations);

  std::vector<int> lengths(columns);
  for (int k = 0; k < columns; ++k) lengths[k] = matrix.outerIndexPtr()[k + 1] - matrix.outerIndexPtr()[k];
  const CoinPackedMatrix packed(true, equations, columns, static_cast<CoinBigIndex>(matrix.nonZeros()),
                                matrix.valuePtr(), matrix.innerIndexPtr(), matrix.outerIndexPtr(), lengths.data());
  ClpSimplex model;
  model.setLogLevel(0);
  auto load_model = [&] {
    model.loadProblem(packed, column_lower.data(), column_upper.data(), cost.data(), row_bound.data(),
                      row_bound.data());
  };
  load_model();
  auto solve_with_crossover = [&] {
    load_model();
    ClpSolve barrier;
    barrier.setPresolveType(ClpSolve::presolveOn);
    barrier.setSolveType(ClpSolve::useBarrier);
    model.initialSolve(barrier);
  };
  const int total = columns + equations;
  int extra_iterations = 0;
  double factor_flops = 0;
  if (lp.basis && static_cast<int>(lp.basis->size()) == total) {
    // A neighbouring LP's optimal basis (same columns, other mu): the
    // primal simplex repairs and re-optimises it in few iterations.
    model.copyinStatus(lp.basis->data());
    model.primal();
  } else if (lp.method == RigidBlockLp::Method::BarrierNoPresolve ||
             lp.method == RigidBlockLp::Method::BarrierClpOrdering) {
    ClpBarrierOptions barrier;
    if (lp.method == RigidBlockLp::Method::BarrierClpOrdering) barrier.ordering = ClpBarrierOptions::Ordering::Clp;
    factor_flops = solve_clp_barrier(model, barrier).factor_flops;
    if (!(model.status() == 0 && within_bounds(model, 1e-7))) {
      // Without crossover CLP can call an infeasible LP optimal (its point
      // off the rows) or stop at its iteration limit: the barrier with
      // crossover decides (rigid_block_equilibrium.h).
      extra_iterations += model.numberIterations();
      solve_with_crossover();
    }
  } else {
    using M = RigidBlockLp::Method;
    ClpSolve solve;
    const bool presolve = lp.method != M::BarrierClpSolve && lp.method != M::DualNoPresolve;
    solve.setPresolveType(presolve ? ClpSolve::presolveOn : ClpSolve::presolveOff);
    solve.setSolveType(lp.method == M::BarrierCrossover ? ClpSolve::useBarrier
                       : lp.method == M::Dual || lp.method == M::DualNoPresolve ? ClpSolve::useDual
                       : lp.method == M::Primal                                 ? ClpSolve::usePrimalorSprint
                                                                                : ClpSolve::useBarrierNoCross);
    model.initialSolve(solve);
    if ((lp.method == M::Barrier || lp.method == M::BarrierClpSolve) &&
        !(model.status() == 0 && within_bounds(model, 1e-7))) {
      extra_iterations += model.numberIterations();
      solve_with_crossover();
    }
  }
  if (lp.confirm_infeasible && (model.status() == 1 || model.status() == 4)) {
    extra_iterations = model.numberIterations();
    load_model();
    model.primal();
  }
  if (model.status() == 4) {
    extra_iterations += model.numberIterations();
    load_model();
    model.initialSolve();
  }
  if (lp.basis && model.status() == 0) lp.basis->assign(model.statusArray(), model.statusArray() + total);

  RigidBlockLpSolution solution;
  solution.status = model.status();
  solution.iterations = model.numberIterations() + extra_iterations;
  solution.objective = model.objectiveValue();
  solution.rows = equations;
  solution.factor_flops = factor_flops;
  solution.columns = 3 * contacts + extra;
  // Back to forces in the interface frame: f = sum_k alpha_k (1, s1 mu, s2 mu).
  const double* alpha = model.primalColumnSolution();
  const auto& signs = kEdgeSigns[lp.inscribed_pyramid ? 1 : 0];
  solution.x.resize(solution.columns);
  for (int c = 0; c < contacts; ++c) {
    Eigen::Vector3d f = Eigen::Vector3d::Zero();
    for (int k = 0; k < 4; ++k) {
      const double a = alpha[4 * c + k];
      f += a * Eigen::Vector3d(1, lp.friction * signs[k][0], lp.friction * signs[k][1]);
    }
    solution.x.segment<3>(3 * c) = f;
  }
  for (int k = 0; k < extra; ++k) solution.x(3 * contacts + k) = alpha[edge_columns + k];
  solution.row_duals = Eigen::Map<const Eigen::VectorXd>(model.dualRowSolution(), equations);
  return solution;
}

Eigen::VectorXd rigid_block_residual(const RigidBlockSystem& system, const Eigen::VectorXd& x) {
  Eigen::VectorXd r = -system.rhs;
  for (size_t k = 0; k < system.values.size(); ++k) r(system.rows[k]) += system.values[k] * x(system.columns[k]);
  return r.cwiseAbs();
}

}  // namespace voussoir
