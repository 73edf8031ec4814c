#include "core/stability/rigid_block_lp.h"

#include <coin/ClpSimplex.hpp>
#include <coin/ClpSolve.hpp>
#include <coin/CoinPackedMatrix.hpp>
#include <vector>

namespace voussoir {

RigidBlockLpSolution solve_rigid_block_lp(const RigidBlockSystem& system, const RigidBlockLp& lp) {
  const int contacts = static_cast<int>(system.contact_points.rows());
  const int equations = static_cast<int>(system.rhs.size());
  const int contact_columns = 3 * contacts;
  const bool slack = lp.objective == RigidBlockLp::Objective::Slack;
  const bool load = lp.objective == RigidBlockLp::Objective::LoadFactor;
  const int columns = contact_columns + (slack ? 2 * equations : 0) + (load ? 1 : 0);
  const int rows = equations + 4 * contacts;
  const double inf = COIN_DBL_MAX;

  std::vector<int> row_index(system.rows), column_index(system.columns);
  std::vector<double> value(system.values);
  auto add = [&](int r, int c, double v) {
    row_index.push_back(r);
    column_index.push_back(c);
    value.push_back(v);
  };
  // Friction pyramid: +-f_t1 - mu f_n <= 0, +-f_t2 - mu f_n <= 0.
  for (int c = 0; c < contacts; ++c)
    for (int k = 0; k < 4; ++k) {
      const int r = equations + 4 * c + k;
      add(r, 3 * c, -lp.friction);
      add(r, 3 * c + 1 + k / 2, k % 2 == 0 ? 1.0 : -1.0);
    }
  if (slack)
    for (int r = 0; r < equations; ++r) {
      add(r, contact_columns + 2 * r, 1.0);
      add(r, contact_columns + 2 * r + 1, -1.0);
    }
  if (load)
    for (int r = 0; r < equations; ++r)
      if (lp.load_column(r) != 0) add(r, contact_columns, lp.load_column(r));

  std::vector<double> column_lower(columns, 0.0), column_upper(columns, inf), cost(columns, 0.0);
  for (int c = 0; c < contacts; ++c) {
    column_lower[3 * c + 1] = column_lower[3 * c + 2] = -inf;
    if (lp.objective == RigidBlockLp::Objective::NormalForces) cost[3 * c] = 1.0;
  }
  if (slack)
    for (int k = contact_columns; k < columns; ++k) cost[k] = 1.0;
  if (load) {
    column_upper[contact_columns] = lp.load_cap;
    cost[contact_columns] = -1.0;
  }
  std::vector<double> row_lower(rows, -inf), row_upper(rows, 0.0);
  for (int r = 0; r < equations; ++r) row_lower[r] = row_upper[r] = system.rhs(r);

  const CoinPackedMatrix matrix(true, row_index.data(), column_index.data(), value.data(),
                                static_cast<CoinBigIndex>(value.size()));
  // CLP's barrier with presolve (and its crossover) first: contact LPs are
  // highly degenerate, and on a 103-block vault it took 20 iterations and
  // 0.35 s where the dual simplex took 7,871 and 4.2 s. A verdict of
  // infeasibility, or a stop on numerical trouble (status 4, seen near the friction at which a
  // stack starts to slide), is checked by the primal simplex from scratch
  // (the dual alone called a feasible stack on a 35 degree slope
  // infeasible), and a second stop by CLP's own choice of method.
  ClpSimplex model;
  model.setLogLevel(0);
  model.loadProblem(matrix, column_lower.data(), column_upper.data(), cost.data(), row_lower.data(),
                    row_upper.data());
  ClpSolve barrier;
  barrier.setPresolveType(ClpSolve::presolveOn);
  barrier.setSolveType(ClpSolve::useBarrier);
  model.initialSolve(barrier);
  int extra_iterations = 0;
  if (model.status() == 1 || model.status() == 4) {
    extra_iterations = model.numberIterations();
    model.loadProblem(matrix, column_lower.data(), column_upper.data(), cost.data(), row_lower.data(),
                      row_upper.data());
    model.primal();
  }
  if (model.status() == 4) {
    extra_iterations += model.numberIterations();
    model.loadProblem(matrix, column_lower.data(), column_upper.data(), cost.data(), row_lower.data(),
                      row_upper.data());
    model.initialSolve();
  }

  RigidBlockLpSolution solution;
  solution.status = model.status();
  solution.iterations = model.numberIterations() + extra_iterations;
  solution.objective = model.objectiveValue();
  solution.rows = rows;
  solution.columns = columns;
  solution.x = Eigen::Map<const Eigen::VectorXd>(model.primalColumnSolution(), columns);
  return solution;
}

Eigen::VectorXd rigid_block_residual(const RigidBlockSystem& system, const Eigen::VectorXd& x) {
  Eigen::VectorXd r = -system.rhs;
  for (size_t k = 0; k < system.values.size(); ++k) r(system.rows[k]) += system.values[k] * x(system.columns[k]);
  return r.cwiseAbs();
}

}  // namespace voussoir
