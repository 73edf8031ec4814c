#include "core/vertical_equilibrium.h"

#include <Eigen/CholmodSupport>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/input_error.h"
#include "core/network.h"
#include "core/two_level_cg.h"

namespace voussoir {

namespace {
// A CG solution is kept when every vertex's relative residual is within this
// (the factorisation with its refinement step reaches round-off).
constexpr double kIterativeAcceptance = 1e-10;
}  // namespace

Eigen::VectorXd vertical_equilibrium_residuals(const Eigen::MatrixX2i& edges,
                                               const Eigen::VectorXd& force_densities,
                                               const Eigen::VectorXd& loads,
                                               const Eigen::VectorXd& heights,
                                               const std::vector<bool>& supported) {
  Eigen::VectorXd residuals = -loads;
  for (Eigen::Index e = 0; e < edges.rows(); ++e) {
    const int a = edges(e, 0), b = edges(e, 1);
    const double force = force_densities(e) * (heights(a) - heights(b));
    residuals(a) += force;
    residuals(b) -= force;
  }
  for (Eigen::Index i = 0; i < residuals.size(); ++i)
    if (supported[static_cast<size_t>(i)]) residuals(i) = 0;
  return residuals;
}

double max_relative_residual(const Eigen::VectorXd& residuals, const Eigen::VectorXd& loads,
                             const std::vector<bool>& supported) {
  const double load_scale = loads.size() > 0 ? loads.cwiseAbs().maxCoeff() : 0.0;
  double largest = 0;
  for (Eigen::Index v = 0; v < residuals.size(); ++v) {
    if (supported[static_cast<size_t>(v)]) continue;
    double denominator = std::max(std::abs(loads(v)), 1e-6 * load_scale);
    if (denominator == 0) denominator = 1;  // no load anywhere: absolute residual
    largest = std::max(largest, std::abs(residuals(v)) / denominator);
  }
  return largest;
}

void check_relative_residual(double max_relative_residual, const std::string& source, const std::string& what) {
  if (max_relative_residual <= kMaxRelativeResidual) return;
  std::ostringstream message;
  message << source << ": " << what << ": the solved heights do not balance the loads: max relative residual "
          << max_relative_residual << " (tolerance " << kMaxRelativeResidual
          << "), round-off swamps the solve; nothing was written (bring the force densities, loads or vertex "
             "spacings within a few orders of magnitude of each other)";
  throw NumericalFailure(message.str());
}

int first_unsupported_floating_vertex(int num_vertices, const Eigen::MatrixX2i& edges,
                                      const Eigen::VectorXd& force_densities,
                                      const std::vector<bool>& supported) {
  std::vector<bool> active(static_cast<size_t>(edges.rows()));
  for (Eigen::Index e = 0; e < edges.rows(); ++e) active[e] = force_densities(e) > 0;
  const std::vector<int> component = connected_components(num_vertices, edges, active);
  std::vector<bool> component_supported(static_cast<size_t>(num_vertices), false);
  for (int v = 0; v < num_vertices; ++v)
    if (supported[v]) component_supported[component[v]] = true;
  for (int v = 0; v < num_vertices; ++v)
    if (!supported[v] && !component_supported[component[v]]) return v;
  return -1;
}

struct VerticalEquilibriumSolver::Impl {
  using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
  VerticalEquilibriumSolverOptions options;
  int num_vertices = 0;
  Eigen::MatrixX2i edges;
  std::vector<bool> supported;
  std::vector<int> row_of_vertex;    // -1 at supports
  std::vector<int> vertex_of_row;
  // Per edge: value slots in the lower triangle of L_UU (-1 where absent).
  std::vector<int> diagonal_slot_a, diagonal_slot_b, off_diagonal_slot;
  SparseMatrix matrix;               // lower triangle of L_UU
  // LLT with AMD; simplicial below 200 flops per nonzero of L, supernodal
  // above (CHOLMOD's default switch is 40): on plan networks (2D graph
  // Laplacians) simplicial is faster up to about 150k unknowns, supernodal
  // beyond (5-point grids: 0.025 against 0.062 s at 26k, 0.19 against 0.21 s
  // at 102k, 2.05 against 1.12 s at 410k; docs/compas.md).
  Eigen::CholmodDecomposition<SparseMatrix, Eigen::Lower> factorisation;
  bool analyzed = false;
  bool connectivity_checked_for_positive_densities = false;
  // The force densities `factorisation` holds: a solve with the same ones
  // (a self-weight iteration changes only the loads) reuses it.
  Eigen::VectorXd factorised_densities;
  bool factorised = false;
  bool pattern_analyzed = false;    // factorisation.analyzePattern done (deferred while CG may serve)
  Eigen::MatrixX2d unknown_points;  // plan of each unknown when CG may serve; empty otherwise
  Eigen::VectorXd iterated_densities;  // the force densities of the last CG solve

  bool iterative_solve(const Eigen::VectorXd& rhs, const Eigen::VectorXd& force_densities,
                       const Eigen::VectorXd& loads, VerticalEquilibriumResult& result) const;
};

VerticalEquilibriumSolver::VerticalEquilibriumSolver(const VerticalEquilibriumSolverOptions& options)
    : impl_(std::make_unique<Impl>()) {
  impl_->options = options;
}
VerticalEquilibriumSolver::~VerticalEquilibriumSolver() = default;
VerticalEquilibriumSolver::VerticalEquilibriumSolver(VerticalEquilibriumSolver&&) noexcept = default;
VerticalEquilibriumSolver& VerticalEquilibriumSolver::operator=(VerticalEquilibriumSolver&&) noexcept = default;

bool VerticalEquilibriumSolver::analyzed() const { return impl_->analyzed; }

// CG on the current matrix values from z = 0 to a loose tolerance, then
// steps of iterative refinement whose corrections are solved by CG to a
// looser one still, until every vertex meets kIterativeAcceptance: a single
// tight CG solve's recurrence drifts from the true residual, and a vertex
// with a small load stays off (3.8e-10 on the COMPAS dome at |r| / |b| =
// 1e-17), where one refinement step reaches the factorisation's round-off
// (docs/compas.md). False, with `result` untouched beyond its heights and
// residuals, when CG stops short or the heights still miss the acceptance
// after options.max_refinements steps; the caller factorises then.
bool VerticalEquilibriumSolver::Impl::iterative_solve(const Eigen::VectorXd& rhs,
                                                      const Eigen::VectorXd& force_densities,
                                                      const Eigen::VectorXd& loads,
                                                      VerticalEquilibriumResult& result) const {
  TwoLevelCgOptions cg_options;
  cg_options.aggregate_size = options.aggregate_size;
  cg_options.tolerance = options.iterative_tolerance;
  cg_options.max_iterations = options.max_iterations;
  TwoLevelCg cg;
  if (!cg.compute(matrix, unknown_points, cg_options)) return false;
  const int n = static_cast<int>(vertex_of_row.size());
  Eigen::VectorXd z = Eigen::VectorXd::Zero(n), correction(n);
  TwoLevelCgSolve solved = cg.solve(rhs, z);
  int iterations = solved.iterations;
  if (!solved.converged || !z.allFinite()) return false;
  for (int r = 0; r < n; ++r) result.heights(vertex_of_row[r]) = z(r);
  // CG's stop is on |r| / |b|, and b holds the supports' q z terms: judge
  // the heights by the equation's own residual at every vertex, far inside
  // the verdict's tolerance.
  for (int step = 0;; ++step) {
    result.residuals = vertical_equilibrium_residuals(edges, force_densities, loads, result.heights, supported);
    if (max_relative_residual(result.residuals, loads, supported) <= kIterativeAcceptance) break;
    if (step == options.max_refinements) return false;
    for (int r = 0; r < n; ++r) correction(r) = -result.residuals(vertex_of_row[r]);
    z.setZero();
    solved = cg.solve(correction, z, options.refinement_tolerance);
    iterations += solved.iterations;
    if (!solved.converged || !z.allFinite()) return false;
    for (int r = 0; r < n; ++r) result.heights(vertex_of_row[r]) += z(r);
  }
  result.cg_iterations = iterations;
  return true;
}

void VerticalEquilibriumSolver::analyze(int num_vertices, const Eigen::MatrixX2i& edges,
                                        const std::vector<bool>& supported, const Eigen::MatrixX2d* plan) {
  Impl& s = *impl_;
  s.num_vertices = num_vertices;
  s.edges = edges;
  s.supported = supported;
  s.row_of_vertex.assign(static_cast<size_t>(num_vertices), -1);
  s.vertex_of_row.clear();
  for (int v = 0; v < num_vertices; ++v)
    if (!supported[v]) {
      s.row_of_vertex[v] = static_cast<int>(s.vertex_of_row.size());
      s.vertex_of_row.push_back(v);
    }
  const int n = static_cast<int>(s.vertex_of_row.size());
  const size_t num_edges = static_cast<size_t>(edges.rows());

  // Build the lower triangle of L_UU directly in compressed column form:
  // column c holds the diagonal and every edge to a larger row. Each edge
  // remembers its value slots, so refilling values is one pass over edges.
  std::vector<int> column_start(static_cast<size_t>(n) + 1, 0);
  for (int c = 0; c < n; ++c) column_start[c + 1] = 1;
  for (size_t e = 0; e < num_edges; ++e) {
    const int ra = s.row_of_vertex[edges(e, 0)], rb = s.row_of_vertex[edges(e, 1)];
    if (ra >= 0 && rb >= 0) ++column_start[std::min(ra, rb) + 1];
  }
  for (int c = 0; c < n; ++c) column_start[c + 1] += column_start[c];
  std::vector<int> row_index(static_cast<size_t>(column_start[n]));
  std::vector<int> edge_of_entry(row_index.size(), -1);
  std::vector<int> fill(column_start.begin(), column_start.end() - 1);
  for (int c = 0; c < n; ++c) row_index[fill[c]++] = c;  // diagonal first: the smallest row of its column
  for (size_t e = 0; e < num_edges; ++e) {
    const int ra = s.row_of_vertex[edges(e, 0)], rb = s.row_of_vertex[edges(e, 1)];
    if (ra < 0 || rb < 0) continue;
    const int entry = fill[std::min(ra, rb)]++;
    row_index[entry] = std::max(ra, rb);
    edge_of_entry[entry] = static_cast<int>(e);
  }
  s.diagonal_slot_a.assign(num_edges, -1);
  s.diagonal_slot_b.assign(num_edges, -1);
  s.off_diagonal_slot.assign(num_edges, -1);
  // Sort each column by row (CHOLMOD wants sorted columns); an edge listed
  // twice would give a repeated row, which shares one slot.
  std::vector<std::pair<int, int>> column;
  std::vector<int> compact_start(static_cast<size_t>(n) + 1, 0);
  std::vector<int> compact_rows;
  compact_rows.reserve(row_index.size());
  for (int c = 0; c < n; ++c) {
    column.clear();
    for (int k = column_start[c]; k < column_start[c + 1]; ++k) column.emplace_back(row_index[k], edge_of_entry[k]);
    std::sort(column.begin() + 1, column.end());
    for (const auto& [row, edge] : column) {
      if (compact_rows.size() == static_cast<size_t>(compact_start[c]) || compact_rows.back() != row)
        compact_rows.push_back(row);
      if (edge >= 0) s.off_diagonal_slot[edge] = static_cast<int>(compact_rows.size()) - 1;
    }
    compact_start[c + 1] = static_cast<int>(compact_rows.size());
  }
  for (size_t e = 0; e < num_edges; ++e) {
    const int ra = s.row_of_vertex[edges(e, 0)], rb = s.row_of_vertex[edges(e, 1)];
    if (ra >= 0) s.diagonal_slot_a[e] = compact_start[ra];
    if (rb >= 0) s.diagonal_slot_b[e] = compact_start[rb];
  }
  const std::vector<double> zeros(compact_rows.size(), 0.0);
  s.matrix = Eigen::Map<const Impl::SparseMatrix>(n, n, static_cast<Eigen::Index>(compact_rows.size()),
                                                compact_start.data(), compact_rows.data(), zeros.data());
  cholmod_common& settings = s.factorisation.cholmod();
  settings.supernodal = CHOLMOD_AUTO;
  settings.supernodal_switch = 200;
  settings.final_asis = 0;
  settings.final_ll = 1;
  settings.nmethods = 1;
  settings.method[0].ordering = CHOLMOD_AMD;
  s.unknown_points.resize(0, 2);
  s.iterated_densities.resize(0);
  if (plan && n >= s.options.iterative_from_unknowns) {
    s.unknown_points.resize(n, 2);
    for (int r = 0; r < n; ++r) s.unknown_points.row(r) = plan->row(s.vertex_of_row[r]);
  }
  s.pattern_analyzed = false;
  if (n > 0 && s.unknown_points.rows() == 0) {
    s.factorisation.analyzePattern(s.matrix);
    s.pattern_analyzed = true;
  }
  s.analyzed = true;
  s.connectivity_checked_for_positive_densities = false;
  s.factorised = false;
}

VerticalEquilibriumResult VerticalEquilibriumSolver::solve(const Eigen::VectorXd& force_densities,
                                                           const Eigen::VectorXd& loads,
                                                           const Eigen::VectorXd& heights) {
  Impl& s = *impl_;
  VerticalEquilibriumResult result;
  result.heights = heights;
  const int n = static_cast<int>(s.vertex_of_row.size());
  result.num_unsupported = n;

  // Singularity is a property of the graph, not of round-off: check it
  // combinatorially. With all densities positive the answer depends on the
  // connectivity alone and is cached until the next analyze().
  const bool all_positive = (force_densities.array() > 0).all();
  if (!all_positive || !s.connectivity_checked_for_positive_densities) {
    const int floating = first_unsupported_floating_vertex(s.num_vertices, s.edges, force_densities, s.supported);
    if (floating >= 0) {
      result.message = "vertex " + std::to_string(floating) +
                       " is unsupported and its connected part of the network (through edges with "
                       "force density > 0) has no support, so its height is undetermined";
      return result;
    }
    if (all_positive) s.connectivity_checked_for_positive_densities = true;
  }

  double* values = s.matrix.valuePtr();
  std::fill(values, values + s.matrix.nonZeros(), 0.0);
  Eigen::VectorXd rhs(n);
  for (int r = 0; r < n; ++r) rhs(r) = loads(s.vertex_of_row[r]);
  for (size_t e = 0; e < s.diagonal_slot_a.size(); ++e) {
    const double q = force_densities(static_cast<Eigen::Index>(e));
    const int a = s.edges(e, 0), b = s.edges(e, 1);
    if (s.diagonal_slot_a[e] >= 0) values[s.diagonal_slot_a[e]] += q;
    if (s.diagonal_slot_b[e] >= 0) values[s.diagonal_slot_b[e]] += q;
    if (s.off_diagonal_slot[e] >= 0) {
      values[s.off_diagonal_slot[e]] -= q;
    } else if (s.row_of_vertex[a] >= 0) {
      rhs(s.row_of_vertex[a]) += q * heights(b);  // b is a support
    } else if (s.row_of_vertex[b] >= 0) {
      rhs(s.row_of_vertex[b]) += q * heights(a);
    }
  }

  const auto same = [&](const Eigen::VectorXd& densities) {
    return densities.size() == force_densities.size() && densities == force_densities;
  };
  bool iterated = false;
  if (n > 0 && s.unknown_points.rows() == n && !(s.factorised && same(s.factorised_densities)) &&
      !same(s.iterated_densities)) {
    iterated = s.iterative_solve(rhs, force_densities, loads, result);
    if (iterated) s.iterated_densities = force_densities;
  }
  if (n > 0 && !iterated) {
    if (!s.pattern_analyzed) {
      s.factorisation.analyzePattern(s.matrix);
      s.pattern_analyzed = true;
    }
    if (!s.factorised || !same(s.factorised_densities)) {
      s.factorised = false;
      s.factorisation.factorize(s.matrix);
      if (s.factorisation.info() != Eigen::Success) {
        result.message = "the equilibrium matrix is not positive definite (CHOLMOD factorisation failed)";
        return result;
      }
      s.factorised_densities = force_densities;
      s.factorised = true;
    }
    const Eigen::VectorXd z_unsupported = s.factorisation.solve(rhs);
    for (int r = 0; r < n; ++r) result.heights(s.vertex_of_row[r]) = z_unsupported(r);
  }
  if (!result.heights.allFinite()) {
    result.message = "the solve produced non-finite heights";
    return result;
  }

  // A CG answer already has its residuals (it was accepted on them).
  if (!iterated) result.residuals = vertical_equilibrium_residuals(s.edges, force_densities, loads, result.heights, s.supported);
  if (n > 0 && !iterated) {
    // One step of iterative refinement (L_UU dz = -residual): the residual
    // falls to round-off of the equation itself, for one more solve.
    Eigen::VectorXd correction(n);
    for (int r = 0; r < n; ++r) correction(r) = -result.residuals(s.vertex_of_row[r]);
    correction = s.factorisation.solve(correction);
    if (correction.allFinite()) {
      for (int r = 0; r < n; ++r) result.heights(s.vertex_of_row[r]) += correction(r);
      result.residuals = vertical_equilibrium_residuals(s.edges, force_densities, loads, result.heights, s.supported);
    }
  }
  result.max_residual = n > 0 ? result.residuals.cwiseAbs().maxCoeff() : 0.0;  // 0 at supports
  result.max_relative_residual = max_relative_residual(result.residuals, loads, s.supported);
  result.success = true;
  return result;
}

VerticalEquilibriumResult solve_vertical_equilibrium(const Eigen::MatrixX2i& edges,
                                                     const std::vector<bool>& supported,
                                                     const Eigen::VectorXd& force_densities,
                                                     const Eigen::VectorXd& loads,
                                                     const Eigen::VectorXd& heights) {
  VerticalEquilibriumSolver solver;
  solver.analyze(static_cast<int>(supported.size()), edges, supported);
  return solver.solve(force_densities, loads, heights);
}

}  // namespace voussoir
