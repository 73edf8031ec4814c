#include "core/stability/rigid_block_lp.h"

#include "core/stability/clp_barrier.h"

#include <coin/ClpSimplex.hpp>
#include <coin/ClpSolve.hpp>
#include <coin/CoinPackedMatrix.hpp>
#include <algorithm>
#include <vector>

namespace voussoir {
namespace {

// The pyramid's edge k in the interface frame: (1, s1 mu, s2 mu); the
// inscribed pyramid's are (1, +-mu, 0) and (1, 0, +-mu).
constexpr double kEdgeSigns[2][4][2] = {{{1, 1}, {1, -1}, {-1, 1}, {-1, -1}}, {{1, 0}, {-1, 0}, {0, 1}, {0, -1}}};

// The LP's columns: 4 pyramid-edge weights per contact, then the relaxed
// LP's slack pair per equation row, or the load factor lambda.
struct LpLayout {
  int contacts = 0, equations = 0, edges = 0, extra = 0, columns = 0;
  bool slack = false, load = false;
};

LpLayout lp_layout(const RigidBlockSystem& system, const RigidBlockLp& lp) {
  LpLayout layout;
  layout.contacts = static_cast<int>(system.contact_points.rows());
  layout.equations = static_cast<int>(system.rhs.size());
  layout.edges = 4 * layout.contacts;
  layout.slack = lp.objective == RigidBlockLp::Objective::Slack;
  layout.load = lp.objective == RigidBlockLp::Objective::LoadFactor;
  layout.extra = (layout.slack ? 2 * layout.equations : 0) + (layout.load ? 1 : 0);
  layout.columns = layout.edges + layout.extra;
  return layout;
}

// Column-packed (CSC) arrays as CoinPackedMatrix takes them.
struct PackedColumns {
  std::vector<CoinBigIndex> start{0};
  std::vector<int> length, index;
  std::vector<double> value;
  void add(int row, double v) {
    index.push_back(row);
    value.push_back(v);
  }
  void close() {
    length.push_back(static_cast<int>(index.size()) - start.back());
    start.push_back(static_cast<CoinBigIndex>(index.size()));
  }
};

// One contact's pyramid-edge columns 4 c + k, E (n + s1 mu t1 + s2 mu t2),
// from its triplets `entries` (columns 3 c + j), rows ascending: per row the
// terms value_e * weight_j with a nonzero weight summed in the triplets'
// order, as Eigen's setFromTriplets sums them.
void add_contact_columns(const RigidBlockSystem& system, std::vector<size_t>& entries, const double (&signs)[4][2],
                         double friction, PackedColumns& packed) {
  // By row, keeping the triplets' order within a row (few entries: insertion).
  for (size_t i = 1; i < entries.size(); ++i)
    for (size_t k = i; k > 0 && system.rows[entries[k - 1]] > system.rows[entries[k]]; --k)
      std::swap(entries[k - 1], entries[k]);
  for (int k = 0; k < 4; ++k) {
    const double weight[3] = {1.0, friction * signs[k][0], friction * signs[k][1]};
    for (size_t first = 0; first < entries.size();) {
      const int row = system.rows[entries[first]];
      bool met = false;
      double v = 0;
      size_t e = first;
      for (; e < entries.size() && system.rows[entries[e]] == row; ++e) {
        const double w = weight[system.columns[entries[e]] % 3];
        if (w == 0) continue;
        v = met ? v + system.values[entries[e]] * w : system.values[entries[e]] * w;
        met = true;
      }
      if (met) packed.add(row, v);
      first = e;
    }
    packed.close();
  }
}

// The equilibrium rows (Livesley 1978; Whiting et al. 2009 Sec. 4) in the
// LP's columns: column 4 c + k is contact c's pyramid edge k; then +1 / -1
// per slack pair, or the load's 6 #free coefficients in lambda's column.
PackedColumns lp_matrix(const RigidBlockSystem& system, const RigidBlockLp& lp, const LpLayout& layout) {
  const auto& signs = kEdgeSigns[lp.inscribed_pyramid ? 1 : 0];
  PackedColumns packed;
  packed.start.reserve(layout.columns + 1);
  packed.length.reserve(layout.columns);
  packed.index.reserve(4 * system.values.size() / 3 + 2 * layout.equations);
  packed.value.reserve(packed.index.capacity());
  // The triplets by contact (a counting sort that keeps their order).
  std::vector<size_t> first(layout.contacts + 1, 0), by_contact(system.values.size());
  for (int column : system.columns) ++first[column / 3 + 1];
  for (int c = 0; c < layout.contacts; ++c) first[c + 1] += first[c];
  std::vector<size_t> next(first.begin(), first.end() - 1);
  for (size_t e = 0; e < system.values.size(); ++e) by_contact[next[system.columns[e] / 3]++] = e;
  std::vector<size_t> entries;
  for (int c = 0; c < layout.contacts; ++c) {
    entries.assign(by_contact.begin() + first[c], by_contact.begin() + first[c + 1]);
    add_contact_columns(system, entries, signs, lp.friction, packed);
  }
  for (int r = 0; r < layout.equations && layout.slack; ++r)
    for (double v : {1.0, -1.0}) {
      packed.add(r, v);
      packed.close();
    }
  if (layout.load) {
    for (int r = 0; r < layout.equations; ++r)
      if (lp.load_column(r) != 0) packed.add(r, lp.load_column(r));
    packed.close();
  }
  return packed;
}

// The programme as CLP loads it: rows = rhs (equalities), columns >= 0 (the
// load factor also <= load_cap), costs by objective. Kept whole so a second
// solve can start again from scratch.
struct ClpProgramme {
  CoinPackedMatrix matrix;
  std::vector<double> column_lower, column_upper, cost, row_bound;
  void load(ClpSimplex& model) const {
    model.loadProblem(matrix, column_lower.data(), column_upper.data(), cost.data(), row_bound.data(),
                      row_bound.data());
  }
};

ClpProgramme clp_programme(const RigidBlockSystem& system, const RigidBlockLp& lp, const LpLayout& layout) {
  const PackedColumns packed = lp_matrix(system, lp, layout);
  ClpProgramme programme{CoinPackedMatrix(true, layout.equations, layout.columns,
                                          static_cast<CoinBigIndex>(packed.index.size()), packed.value.data(),
                                          packed.index.data(), packed.start.data(), packed.length.data()),
                         std::vector<double>(layout.columns, 0.0), std::vector<double>(layout.columns, COIN_DBL_MAX),
                         std::vector<double>(layout.columns, 0.0),
                         std::vector<double>(system.rhs.data(), system.rhs.data() + layout.equations)};
  if (lp.objective == RigidBlockLp::Objective::NormalForces)
    for (int k = 0; k < layout.edges; ++k) programme.cost[k] = 1.0;
  if (layout.slack)
    for (int k = layout.edges; k < layout.columns; ++k) programme.cost[k] = 1.0;
  if (layout.load) {
    programme.column_upper[layout.edges] = lp.load_cap;
    programme.cost[layout.edges] = -1.0;
  }
  return programme;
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

// Iterations of solves whose result was replaced, and the barrier's factor
// figures (clp_barrier.h).
struct SolveCounts {
  int discarded_iterations = 0;
  double factor_flops = 0, factor_entries = 0;
  int cholmod_factorisations = 0, clp_factorisations = 0;
};

// The barrier with presolve and crossover, from scratch: a vertex, and a
// verdict CLP checks.
void solve_with_crossover(ClpSimplex& model, const ClpProgramme& programme) {
  programme.load(model);
  ClpSolve barrier;
  barrier.setPresolveType(ClpSolve::presolveOn);
  barrier.setSolveType(ClpSolve::useBarrier);
  model.initialSolve(barrier);
}

// Without crossover CLP can call an infeasible LP optimal (its point off the
// rows) or stop at its iteration limit: then the barrier with crossover
// decides (rigid_block_equilibrium.h).
void cross_over_unless_feasible(ClpSimplex& model, const ClpProgramme& programme, SolveCounts& counts) {
  if (model.status() == 0 && within_bounds(model, 1e-7)) return;
  counts.discarded_iterations += model.numberIterations();
  solve_with_crossover(model, programme);
}

// RigidBlockLp::Method from scratch on the loaded model.
SolveCounts solve_by_method(ClpSimplex& model, const ClpProgramme& programme, RigidBlockLp::Method method) {
  using M = RigidBlockLp::Method;
  SolveCounts counts;
  if (method == M::BarrierNoPresolve || method == M::BarrierClpOrdering || method == M::BarrierSupernodal) {
    ClpBarrierOptions barrier;
    if (method == M::BarrierClpOrdering) barrier.ordering = ClpBarrierOptions::Ordering::Clp;
    if (method == M::BarrierSupernodal) barrier.factorisation = ClpBarrierOptions::Factorisation::CholmodSupernodal;
    const ClpBarrierResult figures = solve_clp_barrier(model, barrier);
    counts.factor_flops = figures.factor_flops;
    counts.factor_entries = figures.factor_entries;
    counts.cholmod_factorisations = figures.cholmod_factorisations;
    counts.clp_factorisations = figures.clp_factorisations;
    cross_over_unless_feasible(model, programme, counts);
    return counts;
  }
  ClpSolve solve;
  const bool presolve = method != M::BarrierClpSolve && method != M::DualNoPresolve;
  solve.setPresolveType(presolve ? ClpSolve::presolveOn : ClpSolve::presolveOff);
  solve.setSolveType(method == M::BarrierCrossover               ? ClpSolve::useBarrier
                     : method == M::Dual || method == M::DualNoPresolve ? ClpSolve::useDual
                     : method == M::Primal                              ? ClpSolve::usePrimalorSprint
                                                                        : ClpSolve::useBarrierNoCross);
  model.initialSolve(solve);
  if (method == M::Barrier || method == M::BarrierClpSolve) cross_over_unless_feasible(model, programme, counts);
  return counts;
}

// A verdict of infeasibility (1) or a numerical stop (4) is checked by the
// primal simplex from scratch; a stop that remains, by CLP's default solve.
void confirm_verdict(ClpSimplex& model, const ClpProgramme& programme, bool confirm_infeasible,
                     SolveCounts& counts) {
  if (confirm_infeasible && (model.status() == 1 || model.status() == 4)) {
    counts.discarded_iterations = model.numberIterations();
    programme.load(model);
    model.primal();
  }
  if (model.status() == 4) {
    counts.discarded_iterations += model.numberIterations();
    programme.load(model);
    model.initialSolve();
  }
}

// The solved model back in the system's unknowns: per contact f = sum_k
// alpha_k (1, s1 mu, s2 mu) in the interface frame, then the extra columns.
RigidBlockLpSolution read_solution(const ClpSimplex& model, const RigidBlockLp& lp, const LpLayout& layout,
                                   const SolveCounts& counts) {
  RigidBlockLpSolution solution;
  solution.status = model.status();
  solution.iterations = model.numberIterations() + counts.discarded_iterations;
  solution.objective = model.objectiveValue();
  solution.rows = layout.equations;
  solution.factor_flops = counts.factor_flops;
  solution.factor_entries = counts.factor_entries;
  solution.cholmod_factorisations = counts.cholmod_factorisations;
  solution.clp_factorisations = counts.clp_factorisations;
  solution.columns = 3 * layout.contacts + layout.extra;
  const double* alpha = model.primalColumnSolution();
  const auto& signs = kEdgeSigns[lp.inscribed_pyramid ? 1 : 0];
  solution.x.resize(solution.columns);
  for (int c = 0; c < layout.contacts; ++c) {
    Eigen::Vector3d f = Eigen::Vector3d::Zero();
    for (int k = 0; k < 4; ++k) {
      const double a = alpha[4 * c + k];
      f += a * Eigen::Vector3d(1, lp.friction * signs[k][0], lp.friction * signs[k][1]);
    }
    solution.x.segment<3>(3 * c) = f;
  }
  for (int k = 0; k < layout.extra; ++k) solution.x(3 * layout.contacts + k) = alpha[layout.edges + k];
  solution.row_duals = Eigen::Map<const Eigen::VectorXd>(model.dualRowSolution(), layout.equations);
  return solution;
}

}  // namespace

RigidBlockLpSolution solve_rigid_block_lp(const RigidBlockSystem& system, const RigidBlockLp& lp) {
  const LpLayout layout = lp_layout(system, lp);
  const ClpProgramme programme = clp_programme(system, lp, layout);
  ClpSimplex model;
  model.setLogLevel(0);
  programme.load(model);

  const int statuses = layout.columns + layout.equations;
  SolveCounts counts;
  if (lp.basis && static_cast<int>(lp.basis->size()) == statuses) {
    // A neighbouring LP's optimal basis (same columns, other mu): the primal
    // simplex repairs and re-optimises it in few iterations.
    model.copyinStatus(lp.basis->data());
    model.primal();
  } else {
    counts = solve_by_method(model, programme, lp.method);
  }
  confirm_verdict(model, programme, lp.confirm_infeasible, counts);
  if (lp.basis && model.status() == 0) lp.basis->assign(model.statusArray(), model.statusArray() + statuses);
  return read_solution(model, lp, layout, counts);
}

void blocks_carrying_force(const RigidBlockSystem& system, const Eigen::VectorXd& x, double tolerance,
                           std::vector<int>& free_blocks, std::vector<int>& supports) {
  std::vector<bool> carries(system.num_blocks, false);
  for (size_t i = 0; i < system.frames.size(); ++i) {
    double normal = 0;
    for (int c = system.first_contact[i]; c < system.first_contact[i + 1]; ++c) normal += x(3 * c);
    if (normal > tolerance) carries[system.interface_a[i]] = carries[system.interface_b[i]] = true;
  }
  for (int b = 0; b < system.num_blocks; ++b)
    if (carries[b]) (system.equation_group[b] >= 0 ? free_blocks : supports).push_back(b);
}

Eigen::VectorXd rigid_block_residual(const RigidBlockSystem& system, const Eigen::VectorXd& x) {
  Eigen::VectorXd r = -system.rhs;
  for (size_t k = 0; k < system.values.size(); ++k) r(system.rows[k]) += system.values[k] * x(system.columns[k]);
  return r.cwiseAbs();
}

}  // namespace voussoir
