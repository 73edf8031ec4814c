#include "core/processing/weight_edit_session.h"

#include <Eigen/CholmodSupport>
#include <Eigen/SparseCore>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "core/input_error.h"
#include "core/processing/weighted_edge_flips.h"
#include "core/scene_triangles.h"

namespace voussoir {

// Reduced equilibrium system L_UU z_U = F_U - L_UB z_B with a reusable factor.
struct WeightEditSession::Solver {
  using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
  std::vector<int> row_of_vertex, vertex_of_row;
  Eigen::MatrixX2i edges;           // edges the pattern was built for
  std::vector<int> slot_a, slot_b, slot_ab, slot_ba;  // value slots per edge in `matrix` (full symmetric storage)
  SparseMatrix matrix;
  Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower> factor;
  bool factored = false;
  int factorisations = 0, pattern_builds = 0, last_iterations = 0, max_preconditioned_iterations = 25;

  // Numbers the unknowns (unsupported vertices) and builds the pattern of
  // L_UU for `new_edges`.
  void build_pattern(int n, const Eigen::MatrixX2i& new_edges, const std::vector<bool>& supported) {
    row_of_vertex.assign(static_cast<size_t>(n), -1);
    vertex_of_row.clear();
    for (int v = 0; v < n; ++v)
      if (!supported[v]) {
        row_of_vertex[v] = static_cast<int>(vertex_of_row.size());
        vertex_of_row.push_back(v);
      }
    matrix.resize(0, 0);
    set_edges(new_edges);
  }

  // Points the edges' value slots into the pattern. The pattern is only ever
  // widened: an edge flipped away keeps its entry (assembled as zero), so a
  // drag that flips edges back and forth stops rebuilding it after its first
  // flips. The unknowns are unchanged by flips, so an earlier factor stays a
  // valid preconditioner for the new matrix.
  void set_edges(const Eigen::MatrixX2i& new_edges) {
    edges = new_edges;
    const int m = static_cast<int>(vertex_of_row.size());
    auto slot = [&](int row, int col) {
      const int* rows = matrix.innerIndexPtr();
      const int begin = matrix.outerIndexPtr()[col], end = matrix.outerIndexPtr()[col + 1];
      const int* at = std::lower_bound(rows + begin, rows + end, row);
      return at != rows + end && *at == row ? static_cast<int>(at - rows) : -1;
    };
    const auto place = [&]() {
      slot_a.assign(static_cast<size_t>(edges.rows()), -1);
      slot_b = slot_a;
      slot_ab = slot_a;
      slot_ba = slot_a;
      for (Eigen::Index e = 0; e < edges.rows(); ++e) {
        const int ra = row_of_vertex[edges(e, 0)], rb = row_of_vertex[edges(e, 1)];
        if (ra >= 0) slot_a[e] = slot(ra, ra);
        if (rb >= 0) slot_b[e] = slot(rb, rb);
        if (ra >= 0 && rb >= 0) {
          slot_ab[e] = slot(ra, rb);
          slot_ba[e] = slot(rb, ra);
          if (slot_ab[e] < 0 || slot_ba[e] < 0) return false;
        }
      }
      return true;
    };
    if (matrix.rows() == m && place()) return;
    std::vector<Eigen::Triplet<double, int>> pattern;
    pattern.reserve(static_cast<size_t>(matrix.nonZeros() + m + 2 * edges.rows()));
    if (matrix.rows() == m)
      for (int col = 0; col < m; ++col)
        for (SparseMatrix::InnerIterator it(matrix, col); it; ++it) pattern.emplace_back(it.row(), col, 1.0);
    for (int r = 0; r < m; ++r) pattern.emplace_back(r, r, 1.0);
    for (Eigen::Index e = 0; e < edges.rows(); ++e) {
      const int ra = row_of_vertex[edges(e, 0)], rb = row_of_vertex[edges(e, 1)];
      if (ra >= 0 && rb >= 0) pattern.emplace_back(ra, rb, 1.0), pattern.emplace_back(rb, ra, 1.0);
    }
    matrix.resize(m, m);
    matrix.setFromTriplets(pattern.begin(), pattern.end(), [](double a, double) { return a; });
    matrix.makeCompressed();
    ++pattern_builds;
    place();
  }

  // Assembles L_UU (both triangles) and the right-hand side.
  Eigen::VectorXd assemble(const Eigen::VectorXd& q, const Eigen::VectorXd& loads, const Eigen::VectorXd& heights) {
    const int m = static_cast<int>(vertex_of_row.size());
    double* values = matrix.valuePtr();
    std::fill(values, values + matrix.nonZeros(), 0.0);
    Eigen::VectorXd rhs(m);
    for (int r = 0; r < m; ++r) rhs(r) = loads(vertex_of_row[r]);
    for (Eigen::Index e = 0; e < edges.rows(); ++e) {
      const int a = edges(e, 0), b = edges(e, 1);
      if (slot_a[e] >= 0) values[slot_a[e]] += q(e);
      if (slot_b[e] >= 0) values[slot_b[e]] += q(e);
      if (slot_ab[e] >= 0) {
        values[slot_ab[e]] -= q(e);
        values[slot_ba[e]] -= q(e);
      } else if (row_of_vertex[a] >= 0) {
        rhs(row_of_vertex[a]) += q(e) * heights(b);
      } else if (row_of_vertex[b] >= 0) {
        rhs(row_of_vertex[b]) += q(e) * heights(a);
      }
    }
    return rhs;
  }

  bool refactor() {
    factor.compute(matrix);  // CHOLMOD reads the lower triangle
    ++factorisations;
    factored = factor.info() == Eigen::Success;
    return factored;
  }

  // Solves for z_U; x holds the previous solution on entry.
  bool solve(const Eigen::VectorXd& rhs, Eigen::VectorXd& x) {
    last_iterations = 0;
    if (factored) {
      // Conjugate gradients preconditioned by the earlier factor.
      const double target = 1e-13 * std::max(rhs.norm(), 1e-300);
      Eigen::VectorXd r = rhs - matrix * x;
      if (r.norm() <= target) return true;
      Eigen::VectorXd z = factor.solve(r), p = z;
      double rz = r.dot(z);
      for (int k = 0; k < max_preconditioned_iterations; ++k) {
        const Eigen::VectorXd Ap = matrix * p;
        const double alpha = rz / p.dot(Ap);
        x += alpha * p;
        r -= alpha * Ap;
        last_iterations = k + 1;
        if (r.norm() <= target) return true;
        z = factor.solve(r);
        const double rz_next = r.dot(z);
        p = z + (rz_next / rz) * p;
        rz = rz_next;
      }
    }
    if (!refactor()) return false;
    x = factor.solve(rhs);
    return factor.info() == Eigen::Success && x.allFinite();
  }
};

WeightEditSession::WeightEditSession(WeightEditSession&&) noexcept = default;
WeightEditSession& WeightEditSession::operator=(WeightEditSession&&) noexcept = default;
WeightEditSession::~WeightEditSession() = default;
int WeightEditSession::factorisations() const { return solver_->factorisations; }
int WeightEditSession::pattern_builds() const { return solver_->pattern_builds; }
int WeightEditSession::last_cg_iterations() const { return solver_->last_iterations; }
double WeightEditSession::relative_residual() const {
  const Eigen::VectorXd residual =
      vertical_equilibrium_residuals(mesh_.topology.edges, mesh_.hodge_star, loads_, heights_, supported_);
  return residual.cwiseAbs().maxCoeff() / std::max(loads_.cwiseAbs().maxCoeff(), 1e-300);
}

WeightEditSession::WeightEditSession(const Scene& scene, const std::string& source) : solver_(std::make_unique<Solver>()) {
  const int n = scene.num_vertices();
  if (scene.weights.size() != n) throw InputError(source, "weights", "editing needs one power weight per vertex", "");
  if (scene.loads.size() != n) throw InputError(source, "loads", "editing needs one load per vertex", "");
  mesh_.V = scene.vertices.leftCols<2>();
  mesh_.w = scene.weights;
  mesh_.F = scene_triangles(scene, source, "editing needs the regular triangulation (triangles)",
                            "run 'voussoir from-weights' first");
  std::vector<bool> in_triangle(static_cast<size_t>(n), false);
  for (Eigen::Index f = 0; f < mesh_.F.rows(); ++f)
    for (int c = 0; c < 3; ++c) in_triangle[static_cast<size_t>(mesh_.F(f, c))] = true;
  for (int i = 0; i < n; ++i)
    if (!in_triangle[static_cast<size_t>(i)])
      throw InputError(source, "vertices[" + std::to_string(i) + "]",
                       "vertex " + std::to_string(i) + " is in no triangle (hidden by the regular triangulation)",
                       "edit through mesh_from_weights (edit_weights), which can bring hidden vertices back");
  update_power_mesh(mesh_);
  supported_ = scene.supported_mask();
  const std::vector<bool> boundary = boundary_vertex_mask(mesh_.topology, n);
  for (int i = 0; i < n; ++i)
    if (boundary[i] && !supported_[i])
      throw InputError(source, "supports", "boundary vertex " + std::to_string(i) + " is unsupported",
                       "the interactive session needs a supported boundary; use edit_weights for segment boundaries");
  loads_ = scene.loads;
  heights_ = scene.vertices.col(2);
  solver_->build_pattern(n, mesh_.topology.edges, supported_);
  const Eigen::VectorXd rhs = solver_->assemble(mesh_.hodge_star, loads_, heights_);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(rhs.size());
  if (solver_->solve(rhs, z))
    for (Eigen::Index r = 0; r < z.size(); ++r) heights_(solver_->vertex_of_row[r]) = z(r);
}

WeightEditResult WeightEditSession::set_weights(const Eigen::VectorXd& weights) {
  const auto start = std::chrono::steady_clock::now();
  WeightEditResult result;
  result.weights = weights;
  if (weights.size() != mesh_.w.size() || !weights.allFinite()) {
    result.message = "the edit needs one finite weight per vertex";
    return result;
  }
  PowerMesh trial;
  trial.V = mesh_.V;
  trial.w = weights;
  trial.F = mesh_.F;
  // The triangle adjacency is kept between edits (the flips update it).
  Eigen::MatrixX3i trial_neighbor = triangle_neighbors_;
  const WeightedEdgeFlipsResult flips =
      flip_to_locally_regular(trial.V, trial.w, trial.F, trial_neighbor);
  result.edge_flips = flips.flips;
  if (!flips.success) {
    // A non-regular edge that cannot be flipped: its reflex corner would be hidden.
    for (const Eigen::Vector2i& edge : flips.blocked_edges) result.hidden_vertices.push_back(edge(0));
    result.message = "the edit would hide a vertex (near vertex " + std::to_string(flips.blocked_edges.front()(0)) +
                     "); kept the previous state";
    return result;
  }
  result.topology_kept = flips.flips == 0;
  if (result.topology_kept) {
    trial.topology = mesh_.topology;
    update_power_mesh_weights(trial);
  } else {
    update_power_mesh(trial);
    solver_->set_edges(trial.topology.edges);
  }
  const Eigen::VectorXd rhs = solver_->assemble(trial.hodge_star, loads_, heights_);
  Eigen::VectorXd z(rhs.size());
  for (Eigen::Index r = 0; r < z.size(); ++r) z(r) = heights_(solver_->vertex_of_row[r]);
  if (!solver_->solve(rhs, z)) {
    result.message = "vertical equilibrium: the matrix is not positive definite; kept the previous state";
    if (!result.topology_kept) solver_->set_edges(mesh_.topology.edges);
    return result;
  }
  mesh_ = std::move(trial);
  triangle_neighbors_ = std::move(trial_neighbor);
  for (Eigen::Index r = 0; r < z.size(); ++r) heights_(solver_->vertex_of_row[r]) = z(r);
  double smallest = std::numeric_limits<double>::infinity();
  for (Eigen::Index e = 0; e < mesh_.hodge_star.size(); ++e)
    if (!mesh_.topology.is_boundary(e)) smallest = std::min(smallest, mesh_.hodge_star(e));
  result.min_interior_star = smallest;
  result.success = true;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

void WeightEditSession::store(Scene& scene) const {
  scene.weights = mesh_.w;
  set_scene_triangles(mesh_.F, scene);  // in place: a live drag stores every frame
  scene.edges = mesh_.topology.edges;
  scene.edges_from_file = true;
  scene.force_densities = mesh_.hodge_star;
  scene.vertices.col(2) = heights_;
}

}  // namespace voussoir
