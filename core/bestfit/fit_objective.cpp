#include "core/bestfit/fit_objective.h"

#include <Eigen/CholmodSupport>
#include <Eigen/SparseCore>
#include <limits>

namespace voussoir {

struct FitObjective::Impl {
  using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
  int num_vertices = 0;
  Eigen::MatrixX2i edges;
  std::vector<bool> supported;
  std::vector<int> row_of_vertex, vertex_of_row;
  std::vector<Eigen::Triplet<double, int>> triplets;
  SparseMatrix matrix;
  Eigen::CholmodDecomposition<SparseMatrix, Eigen::Lower> factorisation;
  bool analyzed = false;
  bool factorised = false;
  Eigen::VectorXd heights, densities;

  Eigen::VectorXd edge_differences(const Eigen::VectorXd& values) const {
    Eigen::VectorXd differences(edges.rows());
    for (Eigen::Index e = 0; e < edges.rows(); ++e) differences(e) = values(edges(e, 0)) - values(edges(e, 1));
    return differences;
  }
};

FitObjective::FitObjective(int num_vertices, const Eigen::MatrixX2i& edges, const std::vector<bool>& supported)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.num_vertices = num_vertices;
  s.edges = edges;
  s.supported = supported;
  s.row_of_vertex.assign(static_cast<size_t>(num_vertices), -1);
  for (int v = 0; v < num_vertices; ++v)
    if (!supported[v]) {
      s.row_of_vertex[v] = static_cast<int>(s.vertex_of_row.size());
      s.vertex_of_row.push_back(v);
    }
  s.heights = Eigen::VectorXd::Zero(num_vertices);
}

FitObjective::~FitObjective() = default;

const std::vector<bool>& FitObjective::supported() const { return impl_->supported; }

bool FitObjective::set_force_densities(const Eigen::VectorXd& force_densities, const Eigen::VectorXd& loads,
                                       const Eigen::VectorXd& heights) {
  Impl& s = *impl_;
  const int n = static_cast<int>(s.vertex_of_row.size());
  // Same triplet list every time (zeros included), so the pattern and its
  // symbolic analysis stay valid.
  s.triplets.clear();
  Eigen::VectorXd rhs(n);
  for (int r = 0; r < n; ++r) {
    rhs(r) = loads(s.vertex_of_row[r]);
    s.triplets.emplace_back(r, r, 0.0);
  }
  for (Eigen::Index e = 0; e < s.edges.rows(); ++e) {
    const double w = force_densities(e);
    const int a = s.edges(e, 0), b = s.edges(e, 1);
    const int ra = s.row_of_vertex[a], rb = s.row_of_vertex[b];
    if (ra >= 0) s.triplets.emplace_back(ra, ra, w);
    if (rb >= 0) s.triplets.emplace_back(rb, rb, w);
    if (ra >= 0 && rb >= 0)
      s.triplets.emplace_back(std::max(ra, rb), std::min(ra, rb), -w);
    else if (ra >= 0)
      rhs(ra) += w * heights(b);
    else if (rb >= 0)
      rhs(rb) += w * heights(a);
  }
  s.matrix.resize(n, n);
  s.matrix.setFromTriplets(s.triplets.begin(), s.triplets.end());
  s.heights = heights;
  s.densities = force_densities;
  s.factorised = false;
  if (n == 0) return true;
  if (!s.analyzed) {
    // Simplicial LDL^T, which CHOLMOD's own choice takes on small plans. From
    // a few thousand vertices on it chose supernodal, whose factorisation of a
    // plan mesh took 2-3x as long (small supernodes, OpenMP threads woken for
    // each; docs/bestfit.md, "At scale: where a descent step goes").
    s.factorisation.setMode(Eigen::CholmodLDLt);
    s.factorisation.analyzePattern(s.matrix);
    s.analyzed = true;
  }
  s.factorisation.factorize(s.matrix);
  if (s.factorisation.info() != Eigen::Success) return false;
  s.factorised = true;
  const Eigen::VectorXd solution = s.factorisation.solve(rhs);
  if (!solution.allFinite()) return false;
  for (int r = 0; r < n; ++r) s.heights(s.vertex_of_row[r]) = solution(r);
  return true;
}

bool FitObjective::resolve(const Eigen::VectorXd& loads, const Eigen::VectorXd& heights) {
  Impl& s = *impl_;
  const int n = static_cast<int>(s.vertex_of_row.size());
  if (n > 0 && !s.factorised) return false;
  Eigen::VectorXd rhs(n);
  for (int r = 0; r < n; ++r) rhs(r) = loads(s.vertex_of_row[r]);
  for (Eigen::Index e = 0; e < s.edges.rows(); ++e) {
    const int a = s.edges(e, 0), b = s.edges(e, 1);
    const int ra = s.row_of_vertex[a], rb = s.row_of_vertex[b];
    if (ra >= 0 && rb < 0) rhs(ra) += s.densities(e) * heights(b);
    if (rb >= 0 && ra < 0) rhs(rb) += s.densities(e) * heights(a);
  }
  s.heights = heights;
  if (n == 0) return true;
  const Eigen::VectorXd solution = s.factorisation.solve(rhs);
  if (!solution.allFinite()) return false;
  for (int r = 0; r < n; ++r) s.heights(s.vertex_of_row[r]) = solution(r);
  return true;
}

const Eigen::VectorXd& FitObjective::heights() const { return impl_->heights; }

double FitObjective::energy(const Eigen::VectorXd& targets) const {
  double sum = 0;
  for (int v : impl_->vertex_of_row) sum += (impl_->heights(v) - targets(v)) * (impl_->heights(v) - targets(v));
  return sum;
}

Eigen::VectorXd FitObjective::solve(const Eigen::VectorXd& rhs) const {
  const Impl& s = *impl_;
  const int n = static_cast<int>(s.vertex_of_row.size());
  Eigen::VectorXd reduced(n);
  for (int r = 0; r < n; ++r) reduced(r) = rhs(s.vertex_of_row[r]);
  Eigen::VectorXd result = Eigen::VectorXd::Zero(s.num_vertices);
  if (n == 0) return result;
  const Eigen::VectorXd solution = s.factorisation.solve(reduced);
  for (int r = 0; r < n; ++r) result(s.vertex_of_row[r]) = solution(r);
  return result;
}

Eigen::VectorXd FitObjective::gradient(const Eigen::VectorXd& targets,
                                      const Eigen::SparseMatrix<double>* loads_jacobian) const {
  const Impl& s = *impl_;
  Eigen::VectorXd misfit = s.heights - targets;
  for (int v = 0; v < s.num_vertices; ++v)
    if (s.supported[v]) misfit(v) = 0;
  if (!loads_jacobian) return 2 * jacobian_transpose_times(misfit);  // = -2 (C lambda) o (C z)
  return -2 * s.edge_differences(adjoint(misfit, loads_jacobian)).cwiseProduct(s.edge_differences(s.heights));
}

Eigen::VectorXd FitObjective::adjoint(const Eigen::VectorXd& rhs,
                                      const Eigen::SparseMatrix<double>* loads_jacobian) const {
  Eigen::VectorXd adjoint = solve(rhs);
  if (!loads_jacobian) return adjoint;
  double last_change = std::numeric_limits<double>::infinity();
  for (int round = 0; round < kAdjointRounds; ++round) {
    const Eigen::VectorXd next = solve(rhs + loads_jacobian->transpose() * adjoint);
    const double change = (next - adjoint).norm();
    if (!next.allFinite() || change > last_change) break;  // the rounds grow: keep the last
    adjoint = next;
    last_change = change;
    if (change <= 1e-10 * adjoint.norm()) break;
  }
  return adjoint;
}

Eigen::VectorXd FitObjective::jacobian_times(const Eigen::VectorXd& direction) const {
  // K dz = -sum_e v_e c_e (c_e . z)
  const Impl& s = *impl_;
  const Eigen::VectorXd height_differences = s.edge_differences(s.heights);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(s.num_vertices);
  for (Eigen::Index e = 0; e < s.edges.rows(); ++e) {
    const double force = direction(e) * height_differences(e);
    rhs(s.edges(e, 0)) -= force;
    rhs(s.edges(e, 1)) += force;
  }
  return solve(rhs);
}

Eigen::VectorXd FitObjective::jacobian_transpose_times(const Eigen::VectorXd& vertex_values) const {
  // J^T u = -(C K^{-1} u) o (C z), with u read at unsupported vertices.
  const Impl& s = *impl_;
  const Eigen::VectorXd adjoint = solve(vertex_values);
  return -s.edge_differences(adjoint).cwiseProduct(s.edge_differences(s.heights));
}

}  // namespace voussoir
