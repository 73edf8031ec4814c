#include "core/vertical_equilibrium.h"

#include <Eigen/CholmodSupport>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>

#include "core/network.h"

namespace voussoir {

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
  int num_vertices = 0;
  Eigen::MatrixX2i edges;
  std::vector<bool> supported;
  std::vector<int> row_of_vertex;    // -1 at supports
  std::vector<int> vertex_of_row;
  // Per edge: value slots in the lower triangle of L_UU (-1 where absent).
  std::vector<int> diagonal_slot_a, diagonal_slot_b, off_diagonal_slot;
  SparseMatrix matrix;               // lower triangle of L_UU
  Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower> factorisation;
  bool analyzed = false;
  bool connectivity_checked_for_positive_densities = false;
};

VerticalEquilibriumSolver::VerticalEquilibriumSolver() : impl_(std::make_unique<Impl>()) {}
VerticalEquilibriumSolver::~VerticalEquilibriumSolver() = default;
VerticalEquilibriumSolver::VerticalEquilibriumSolver(VerticalEquilibriumSolver&&) noexcept = default;
VerticalEquilibriumSolver& VerticalEquilibriumSolver::operator=(VerticalEquilibriumSolver&&) noexcept = default;

bool VerticalEquilibriumSolver::analyzed() const { return impl_->analyzed; }

void VerticalEquilibriumSolver::analyze(int num_vertices, const Eigen::MatrixX2i& edges,
                                        const std::vector<bool>& supported) {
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

  std::vector<Eigen::Triplet<double, int>> pattern;
  pattern.reserve(static_cast<size_t>(n + edges.rows()));
  for (int r = 0; r < n; ++r) pattern.emplace_back(r, r, 1.0);
  for (Eigen::Index e = 0; e < edges.rows(); ++e) {
    const int ra = s.row_of_vertex[edges(e, 0)], rb = s.row_of_vertex[edges(e, 1)];
    if (ra >= 0 && rb >= 0) pattern.emplace_back(std::max(ra, rb), std::min(ra, rb), 1.0);
  }
  s.matrix.resize(n, n);
  s.matrix.setFromTriplets(pattern.begin(), pattern.end());
  s.matrix.makeCompressed();

  auto slot = [&](int row, int col) -> int {
    const int* begin = s.matrix.innerIndexPtr() + s.matrix.outerIndexPtr()[col];
    const int* end = s.matrix.innerIndexPtr() + s.matrix.outerIndexPtr()[col + 1];
    return static_cast<int>(std::lower_bound(begin, end, row) - s.matrix.innerIndexPtr());
  };
  const size_t num_edges = static_cast<size_t>(edges.rows());
  s.diagonal_slot_a.assign(num_edges, -1);
  s.diagonal_slot_b.assign(num_edges, -1);
  s.off_diagonal_slot.assign(num_edges, -1);
  for (size_t e = 0; e < num_edges; ++e) {
    const int ra = s.row_of_vertex[edges(e, 0)], rb = s.row_of_vertex[edges(e, 1)];
    if (ra >= 0) s.diagonal_slot_a[e] = slot(ra, ra);
    if (rb >= 0) s.diagonal_slot_b[e] = slot(rb, rb);
    if (ra >= 0 && rb >= 0) s.off_diagonal_slot[e] = slot(std::max(ra, rb), std::min(ra, rb));
  }
  if (n > 0) s.factorisation.analyzePattern(s.matrix);
  s.analyzed = true;
  s.connectivity_checked_for_positive_densities = false;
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

  if (n > 0) {
    s.factorisation.factorize(s.matrix);
    if (s.factorisation.info() != Eigen::Success) {
      result.message = "the equilibrium matrix is not positive definite (CHOLMOD factorisation failed)";
      return result;
    }
    const Eigen::VectorXd z_unsupported = s.factorisation.solve(rhs);
    for (int r = 0; r < n; ++r) result.heights(s.vertex_of_row[r]) = z_unsupported(r);
  }
  if (!result.heights.allFinite()) {
    result.message = "the solve produced non-finite heights";
    return result;
  }

  result.residuals = vertical_equilibrium_residuals(s.edges, force_densities, loads, result.heights, s.supported);
  const double load_scale = loads.size() > 0 ? loads.cwiseAbs().maxCoeff() : 0.0;
  for (int r = 0; r < n; ++r) {
    const int v = s.vertex_of_row[r];
    const double magnitude = std::abs(result.residuals(v));
    double denominator = std::max(std::abs(loads(v)), 1e-6 * load_scale);
    if (denominator == 0) denominator = 1;  // no load anywhere: absolute residual
    result.max_residual = std::max(result.max_residual, magnitude);
    result.max_relative_residual = std::max(result.max_relative_residual, magnitude / denominator);
  }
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
