#include "core/bestfit/least_squares_reciprocal.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <chrono>
#include <cmath>
#include <sstream>

namespace voussoir {

namespace {

// min sum_e |x_b(e) - x_a(e) - g_e|^2 over the free vertices of a graph.
struct EdgeLeastSquares {
  std::vector<int> tail, head;        // per used edge
  std::vector<int> row_of_vertex;     // -1 when held fixed
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> factorisation;
  bool ok = true;

  void build(int num_vertices, const std::vector<int>& tails, const std::vector<int>& heads,
             const std::vector<bool>& held) {
    tail = tails;
    head = heads;
    row_of_vertex.assign(static_cast<size_t>(num_vertices), -1);
    int n = 0;
    for (int v = 0; v < num_vertices; ++v)
      if (!held[v]) row_of_vertex[v] = n++;
    std::vector<Eigen::Triplet<double>> triplets;
    for (int r = 0; r < n; ++r) triplets.emplace_back(r, r, 1e-14);  // vertices on no edge stay put
    for (size_t e = 0; e < tail.size(); ++e) {
      const int a = row_of_vertex[tail[e]], b = row_of_vertex[head[e]];
      if (a >= 0) triplets.emplace_back(a, a, 1.0);
      if (b >= 0) triplets.emplace_back(b, b, 1.0);
      if (a >= 0 && b >= 0) triplets.emplace_back(a, b, -1.0), triplets.emplace_back(b, a, -1.0);
    }
    Eigen::SparseMatrix<double> matrix(n, n);
    matrix.setFromTriplets(triplets.begin(), triplets.end());
    if (n > 0) {
      factorisation.compute(matrix);
      ok = factorisation.info() == Eigen::Success;
    }
  }

  // positions: #V by 2, updated at free vertices; targets: per used edge.
  void solve(Eigen::MatrixX2d& positions, const Eigen::MatrixX2d& targets) const {
    const int n = factorisation.rows();
    if (n == 0) return;
    Eigen::MatrixX2d rhs = Eigen::MatrixX2d::Zero(n, 2);
    for (size_t e = 0; e < tail.size(); ++e) {
      const int a = row_of_vertex[tail[e]], b = row_of_vertex[head[e]];
      const Eigen::RowVector2d g = targets.row(static_cast<Eigen::Index>(e));
      // Residual x_b - x_a - g: gradient rows at b (+) and a (-).
      const Eigen::RowVector2d fixed_tail = a < 0 ? Eigen::RowVector2d(positions.row(tail[e])) : Eigen::RowVector2d::Zero();
      const Eigen::RowVector2d fixed_head = b < 0 ? Eigen::RowVector2d(positions.row(head[e])) : Eigen::RowVector2d::Zero();
      if (b >= 0) rhs.row(b) += g + fixed_tail;
      if (a >= 0) rhs.row(a) += fixed_head - g;
    }
    const Eigen::MatrixX2d solution = factorisation.solve(rhs);
    for (size_t v = 0; v < row_of_vertex.size(); ++v)
      if (row_of_vertex[v] >= 0) positions.row(static_cast<Eigen::Index>(v)) = solution.row(row_of_vertex[v]);
  }
};

}  // namespace

struct LeastSquaresReciprocal::Impl {
  const ForceDiagramTopology* topology = nullptr;
  Eigen::MatrixX2i edges;
  std::vector<int> form_edges;  // indices of the edges in Gamma
  EdgeLeastSquares form, force;
};

LeastSquaresReciprocal::LeastSquaresReciprocal(const ForceDiagramTopology& topology, const Eigen::MatrixX2i& edges,
                                               const std::vector<bool>& supported,
                                               const LeastSquaresReciprocalOptions& options)
    : impl_(std::make_unique<Impl>()), options_(options) {
  Impl& s = *impl_;
  s.topology = &topology;
  s.edges = edges;
  std::vector<int> tails, heads, dual_tails, dual_heads;
  for (Eigen::Index e = 0; e < edges.rows(); ++e)
    if (topology.in_form[e]) {
      s.form_edges.push_back(static_cast<int>(e));
      tails.push_back(edges(e, 0));
      heads.push_back(edges(e, 1));
      dual_tails.push_back(topology.dual_edges(e, 0));
      dual_heads.push_back(topology.dual_edges(e, 1));
    }
  const int num_vertices = static_cast<int>(supported.size());
  // Gamma: hold the supports, or one vertex per component when there are none.
  std::vector<bool> held(static_cast<size_t>(num_vertices), false);
  if (options.hold_supports) held = supported;
  for (int v : options.held_vertices) held[static_cast<size_t>(v)] = true;
  {
    std::vector<int> parent(static_cast<size_t>(num_vertices));
    for (int v = 0; v < num_vertices; ++v) parent[v] = v;
    auto root = [&](int x) {
      while (parent[x] != x) x = parent[x] = parent[parent[x]];
      return x;
    };
    for (size_t k = 0; k < tails.size(); ++k) parent[root(tails[k])] = root(heads[k]);
    std::vector<bool> component_held(static_cast<size_t>(num_vertices), false);
    for (int v = 0; v < num_vertices; ++v)
      if (held[v]) component_held[root(v)] = true;
    for (int v = 0; v < num_vertices; ++v)
      if (!component_held[root(v)]) held[v] = component_held[root(v)] = true;
  }
  s.form.build(num_vertices, tails, heads, held);
  std::vector<bool> dual_held(static_cast<size_t>(topology.num_dual_vertices()), false);
  for (int anchor : topology.component_anchor) dual_held[anchor] = true;
  s.force.build(topology.num_dual_vertices(), dual_tails, dual_heads, dual_held);
}

LeastSquaresReciprocal::~LeastSquaresReciprocal() = default;

void LeastSquaresReciprocal::iterate(Eigen::MatrixX2d& plan, Eigen::MatrixX2d& dual,
                                     const Eigen::VectorXd& target_densities) const {
  const Impl& s = *impl_;
  const size_t m = s.form_edges.size();
  Eigen::MatrixX2d form_targets(m, 2), force_targets(m, 2);
  const double beta = options_.beta;
  for (size_t k = 0; k < m; ++k) {
    const int e = s.form_edges[k];
    const Eigen::RowVector2d form = plan.row(s.edges(e, 1)) - plan.row(s.edges(e, 0));
    const Eigen::RowVector2d force =
        dual.row(s.topology->dual_edges(e, 1)) - dual.row(s.topology->dual_edges(e, 0));
    const double form_length = form.norm(), force_length = force.norm();
    Eigen::RowVector2d direction = (1 - beta) * form / std::max(form_length, 1e-300);
    if (force_length > 0) direction += beta * force / force_length;  // a vanished force has no direction
    direction /= std::max(direction.norm(), 1e-300);
    form_targets.row(k) = form_length * direction;
    const double force_target_length =
        target_densities.size() > 0 ? target_densities(e) * form_length : force_length;
    force_targets.row(k) = force_target_length * direction;
  }
  s.form.solve(plan, form_targets);
  s.force.solve(dual, force_targets);
}

void LeastSquaresReciprocal::integrate_force_diagram(const Eigen::MatrixX2d& plan, Eigen::MatrixX2d& dual,
                                                     const Eigen::VectorXd& force_densities) const {
  const Impl& s = *impl_;
  Eigen::MatrixX2d targets(s.form_edges.size(), 2);
  for (size_t k = 0; k < s.form_edges.size(); ++k) {
    const int e = s.form_edges[k];
    targets.row(static_cast<Eigen::Index>(k)) = force_densities(e) * (plan.row(s.edges(e, 1)) - plan.row(s.edges(e, 0)));
  }
  s.force.solve(dual, targets);
}

LeastSquaresReciprocalResult LeastSquaresReciprocal::run(Eigen::MatrixX2d& plan, Eigen::MatrixX2d& dual,
                                                         const Eigen::VectorXd& target_densities) const {
  const auto start = std::chrono::steady_clock::now();
  LeastSquaresReciprocalResult result;
  result.max_angle_deg = reciprocal_max_angle_deg(*impl_->topology, plan, dual, impl_->edges);
  while (result.max_angle_deg > options_.tolerance_deg && result.iterations < options_.max_iterations) {
    iterate(plan, dual, target_densities);
    ++result.iterations;
    // The angle costs as much as an iteration: measure it every few.
    if (result.iterations % 4 == 0 || result.iterations == options_.max_iterations) {
      result.max_angle_deg = reciprocal_max_angle_deg(*impl_->topology, plan, dual, impl_->edges);
      if (!report_progress(options_.progress, double(result.iterations) / options_.max_iterations,
                           "least-squares reciprocal diagrams")) {
        result.cancelled = true;
        result.message = cancelled_message();
        result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return result;
      }
    }
  }
  result.success = result.max_angle_deg <= options_.tolerance_deg && plan.allFinite() && dual.allFinite();
  if (!result.success) {
    std::ostringstream message;
    message << "least-squares reciprocal diagrams did not converge: after " << result.iterations
            << " iterations the largest angle between corresponding edges is " << result.max_angle_deg
            << " degrees (tolerance " << options_.tolerance_deg << ")";
    result.message = message.str();
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace voussoir
