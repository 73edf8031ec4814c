#include "core/power/weights_from_reciprocal.h"

#include <Eigen/OrderingMethods>
#include <Eigen/SparseQR>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <string>

#include "core/cross2.h"
#include "core/input_error.h"

namespace voussoir {
namespace {

const char* kReciprocalSource = "weights_from_reciprocal";

// Every interior edge incident to each vertex.
std::vector<std::vector<int>> incident_interior_edges(const TriangleEdgeTopology& topology, int num_vertices) {
  std::vector<std::vector<int>> incident(num_vertices);
  for (Eigen::Index e = 0; e < topology.edges.rows(); ++e) {
    if (topology.is_boundary(e)) continue;
    incident[topology.edges(e, 0)].push_back(static_cast<int>(e));
    incident[topology.edges(e, 1)].push_back(static_cast<int>(e));
  }
  return incident;
}

std::vector<bool> boundary_vertex_mask(const TriangleEdgeTopology& topology, int num_vertices) {
  std::vector<bool> on_boundary(num_vertices, false);
  for (Eigen::Index e = 0; e < topology.edges.rows(); ++e)
    if (topology.is_boundary(e)) on_boundary[topology.edges(e, 0)] = on_boundary[topology.edges(e, 1)] = true;
  return on_boundary;
}

// Throws InputError unless F triangulates a convex disk using every vertex.
void check_convex_disk(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F, const TriangleEdgeTopology& topology) {
  const int num_vertices = static_cast<int>(V.rows());
  std::vector<int> used(num_vertices, 0);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int c = 0; c < 3; ++c) used[F(f, c)] = 1;
  for (int v = 0; v < num_vertices; ++v)
    if (!used[v])
      throw InputError(kReciprocalSource, "vertices[" + std::to_string(v) + "]", "the vertex is in no triangle",
                       "triangulate every vertex (the extended primal diagram covers the whole plan)");
  // Boundary edges oriented with the interior on their left: next[a] = b.
  std::vector<int> next(num_vertices, -1), previous(num_vertices, -1);
  int num_boundary_edges = 0;
  for (Eigen::Index e = 0; e < topology.edges.rows(); ++e) {
    if (!topology.is_boundary(e)) continue;
    ++num_boundary_edges;
    int a = topology.edges(e, 0), b = topology.edges(e, 1);
    if (topology.edge_triangles(e, 0) < 0) std::swap(a, b);
    if (next[a] >= 0 || previous[b] >= 0)
      throw InputError(kReciprocalSource, "vertices[" + std::to_string(a) + "]",
                       "the boundary touches itself at this vertex (not a disk)",
                       "extend the primal diagram to a convex, hole-free triangulation");
    next[a] = b;
    previous[b] = a;
  }
  // One boundary loop (no holes): Euler V - E + F = 1 and a single cycle.
  if (num_vertices - topology.edges.rows() + F.rows() != 1)
    throw InputError(kReciprocalSource, "faces", "the triangulation is not a disk (it has holes or several parts)",
                     "triangulate the holes with added edges of force density 0");
  int start = -1;
  for (int v = 0; v < num_vertices && start < 0; ++v)
    if (next[v] >= 0) start = v;
  int loop_length = 0;
  for (int v = start; loop_length <= num_boundary_edges; v = next[v]) {
    ++loop_length;
    if (next[v] == start) break;
  }
  if (loop_length != num_boundary_edges)
    throw InputError(kReciprocalSource, "faces", "the boundary has several loops (the triangulation has holes)",
                     "triangulate the holes with added edges of force density 0");
  for (int v = 0; v < num_vertices; ++v) {
    if (next[v] < 0) continue;
    const Eigen::Vector2d in = V.row(v) - V.row(previous[v]), out = V.row(next[v]) - V.row(v);
    if (cross2(in, out) < -1e-12 * in.norm() * out.norm())
      throw InputError(kReciprocalSource, "vertices[" + std::to_string(v) + "]", "the boundary is concave at this vertex",
                       "extend the primal diagram to its convex hull with added edges of force density 0");
  }
}

}  // namespace

bool closure_rule_removed_edges(const Eigen::MatrixX2d& V, const TriangleEdgeTopology& topology,
                                std::vector<int>& removed_edges, std::vector<int>& removed_by) {
  const int num_vertices = static_cast<int>(V.rows());
  const std::vector<std::vector<int>> incident = incident_interior_edges(topology, num_vertices);
  const std::vector<bool> on_boundary = boundary_vertex_mask(topology, num_vertices);
  std::vector<int> owner(topology.edges.rows(), -1);  // the tag: which vertex removed the edge
  std::vector<std::vector<int>> owned(num_vertices);

  auto direction = [&](int e) -> Eigen::Vector2d {
    return (V.row(topology.edges(e, 1)) - V.row(topology.edges(e, 0))).transpose();
  };
  // Two edges at one vertex may be removed together only if not parallel
  // (the closure condition decomposes along two independent directions).
  auto compatible = [&](int v, int e) {
    for (int other : owned[v]) {
      const Eigen::Vector2d a = direction(other), b = direction(e);
      if (std::abs(cross2(a, b)) <= 1e-9 * a.norm() * b.norm()) return false;
    }
    return true;
  };
  std::vector<int> visited(num_vertices, -1);
  int round = 0;
  // Find one more edge for v: a free one, or one a neighbour gives up after
  // finding a replacement (augmenting path).
  std::function<bool(int)> take_one = [&](int v) -> bool {
    for (int e : incident[v])
      if (owner[e] < 0 && compatible(v, e)) {
        owner[e] = v;
        owned[v].push_back(e);
        return true;
      }
    for (int e : incident[v]) {
      const int u = owner[e];
      if (u < 0 || u == v || visited[u] == round || !compatible(v, e)) continue;
      visited[u] = round;
      auto& list = owned[u];
      list.erase(std::find(list.begin(), list.end(), e));
      owner[e] = v;  // reserved for v while u looks elsewhere
      if (take_one(u)) {
        owned[v].push_back(e);
        return true;
      }
      owner[e] = u;
      list.push_back(e);
    }
    return false;
  };
  for (int v = 0; v < num_vertices; ++v) {
    if (on_boundary[v]) continue;
    while (owned[v].size() < 2) {
      ++round;
      visited[v] = round;
      if (!take_one(v)) return false;
    }
  }
  removed_edges.clear();
  removed_by.clear();
  for (Eigen::Index e = 0; e < topology.edges.rows(); ++e)
    if (owner[e] >= 0) {
      removed_edges.push_back(static_cast<int>(e));
      removed_by.push_back(owner[e]);
    }
  return true;
}

Eigen::SparseMatrix<double> selected_hodge_star_system(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F,
                                                       const TriangleEdgeTopology& topology,
                                                       const std::vector<int>& selected_edges, int fixed_vertex,
                                                       std::vector<int>* column_vertex) {
  const int num_vertices = static_cast<int>(V.rows());
  const Eigen::SparseMatrix<double, Eigen::RowMajor> jacobian = hodge_star_weight_jacobian(V, F, topology);
  std::vector<Eigen::Triplet<double>> entries;
  for (size_t row = 0; row < selected_edges.size(); ++row)
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(jacobian, selected_edges[row]); it; ++it)
      if (it.col() != fixed_vertex)
        entries.emplace_back(static_cast<int>(row), it.col() < fixed_vertex ? it.col() : it.col() - 1, it.value());
  Eigen::SparseMatrix<double> system(static_cast<Eigen::Index>(selected_edges.size()), num_vertices - 1);
  system.setFromTriplets(entries.begin(), entries.end());
  if (column_vertex) {
    column_vertex->clear();
    for (int v = 0; v < num_vertices; ++v)
      if (v != fixed_vertex) column_vertex->push_back(v);
  }
  return system;
}

namespace {

// Throws InputError unless F is a CCW triangulation of a convex disk over V with one
// force density per edge and the pinned vertex and triangle exist. Returns F's topology.
TriangleEdgeTopology checked_reciprocal_input(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F,
                                              const Eigen::VectorXd& force_densities,
                                              const WeightsFromReciprocalOptions& options) {
  const int num_vertices = static_cast<int>(V.rows());
  if (num_vertices < 3 || F.rows() < 1)
    throw InputError(kReciprocalSource, "faces", "fewer than 3 vertices or no triangle", "give a triangulated plan");
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int c = 0; c < 3; ++c)
      if (F(f, c) < 0 || F(f, c) >= num_vertices)
        throw InputError(kReciprocalSource, "faces[" + std::to_string(f) + "]", "vertex index out of range", "");
  TriangleEdgeTopology topology;
  try {
    topology = triangle_edge_topology(F, num_vertices);
  } catch (const std::invalid_argument& error) {
    throw InputError(kReciprocalSource, "faces", error.what(), "give consistently counter-clockwise triangles");
  }
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Vector2d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    const double doubled_area = cross2(b - a, c - a);
    if (!(doubled_area > 1e-14 * std::max((b - a).squaredNorm(), (c - a).squaredNorm())))
      throw InputError(kReciprocalSource, "faces[" + std::to_string(f) + "]", "the triangle is degenerate or clockwise",
                       "give non-degenerate counter-clockwise triangles");
  }
  check_convex_disk(V, F, topology);
  if (force_densities.size() != topology.edges.rows())
    throw InputError(kReciprocalSource, "force_densities",
                     "has " + std::to_string(force_densities.size()) + " values for " +
                         std::to_string(topology.edges.rows()) + " edges",
                     "give one value per edge of triangle_edge_topology(F)");
  if (!force_densities.allFinite()) throw InputError(kReciprocalSource, "force_densities", "not all finite", "");
  if (options.fixed_vertex < 0 || options.fixed_vertex >= num_vertices)
    throw InputError(kReciprocalSource, "fixed_vertex", "out of range", "");
  if (options.fixed_triangle < 0 || options.fixed_triangle >= F.rows())
    throw InputError(kReciprocalSource, "fixed_triangle", "out of range", "");
  return topology;
}

// The interior edges the closure rule did not remove, in edge order.
std::vector<int> kept_interior_edges(const TriangleEdgeTopology& topology, const std::vector<int>& removed_edges) {
  std::vector<bool> removed(topology.edges.rows(), false);
  for (int e : removed_edges) removed[e] = true;
  std::vector<int> kept;
  for (Eigen::Index e = 0; e < topology.edges.rows(); ++e)
    if (!topology.is_boundary(e) && !removed[e]) kept.push_back(static_cast<int>(e));
  return kept;
}

// Sec. 3.4 step 2: star_e(w) = r_e on row_edges with the fixed weight moved to the
// right-hand side, and two rows pinning one weighted circumcentre.
struct WeightSystem {
  Eigen::SparseMatrix<double> matrix;  // (#row_edges + 2) by (N_v - 1)
  Eigen::VectorXd rhs;
  std::vector<int> column_vertex;      // the vertex of each column
};

class WeightSystemBuilder {
 public:
  WeightSystemBuilder(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F, const TriangleEdgeTopology& topology,
                      const Eigen::VectorXd& force_densities, const WeightsFromReciprocalOptions& options)
      : V_(V), F_(F), topology_(topology), r_(force_densities), options_(options),
        star0_(hodge_star_cotan(V, F, Eigen::VectorXd::Zero(V.rows()), topology)),
        fixed_column_(Eigen::SparseMatrix<double>(hodge_star_weight_jacobian(V, F, topology)).col(options.fixed_vertex)) {}

  WeightSystem build(const std::vector<int>& row_edges) const {
    WeightSystem system;
    const Eigen::SparseMatrix<double> star_rows =
        selected_hodge_star_system(V_, F_, topology_, row_edges, options_.fixed_vertex, &system.column_vertex);
    const int num_star_rows = static_cast<int>(row_edges.size());
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(star_rows.nonZeros() + 4);
    for (int k = 0; k < star_rows.outerSize(); ++k)
      for (Eigen::SparseMatrix<double>::InnerIterator it(star_rows, k); it; ++it)
        entries.emplace_back(it.row(), it.col(), it.value());
    system.rhs.resize(num_star_rows + 2);
    for (int row = 0; row < num_star_rows; ++row) {
      const int e = row_edges[row];
      system.rhs(row) = r_(e) - star0_(e) - fixed_column_(e) * options_.fixed_weight;
    }
    add_circumcenter_rows(num_star_rows, entries, system.rhs);
    system.matrix.resize(num_star_rows + 2, V_.rows() - 1);
    system.matrix.setFromTriplets(entries.begin(), entries.end());
    system.matrix.makeCompressed();
    return system;
  }

 private:
  // Weighted circumcentre c of triangle (a, b, c): with u = c - p_a,
  // w_a - w_b = 2 (p_b - p_a).u - |p_b - p_a|^2 (and the same for c).
  void add_circumcenter_rows(int first_row, std::vector<Eigen::Triplet<double>>& entries, Eigen::VectorXd& rhs) const {
    auto column_of = [&](int v) { return v < options_.fixed_vertex ? v : v - 1; };
    const int t = options_.fixed_triangle;
    const int a = F_(t, 0);
    const Eigen::Vector2d p_a = V_.row(a);
    Eigen::Vector2d center = options_.fixed_circumcenter;
    if (!center.allFinite())
      center = weighted_circumcenter(p_a, V_.row(F_(t, 1)).transpose(), V_.row(F_(t, 2)).transpose(), 0, 0, 0);
    const Eigen::Vector2d u = center - p_a;
    const double row_scale = 1.0 / (V_.row(F_(t, 1)) - V_.row(a)).squaredNorm();  // star rows are ~1/|e|^2 per weight
    for (int corner = 1; corner <= 2; ++corner) {
      const int b = F_(t, corner), row = first_row + corner - 1;
      const Eigen::Vector2d edge = V_.row(b).transpose() - p_a;
      double value = row_scale * (2 * edge.dot(u) - edge.squaredNorm());
      if (a == options_.fixed_vertex) value -= row_scale * options_.fixed_weight;
      else entries.emplace_back(row, column_of(a), row_scale);
      if (b == options_.fixed_vertex) value += row_scale * options_.fixed_weight;
      else entries.emplace_back(row, column_of(b), -row_scale);
      rhs(row) = value;
    }
  }

  const Eigen::MatrixX2d& V_;
  const Eigen::MatrixX3i& F_;
  const TriangleEdgeTopology& topology_;
  const Eigen::VectorXd& r_;
  const WeightsFromReciprocalOptions& options_;
  Eigen::VectorXd star0_, fixed_column_;
};

// Sparse QR of the system (least squares when overdetermined): sets the counts and the
// rank. False, with a message, when the factorisation fails.
bool solve_weight_system(const WeightSystem& system, WeightsFromReciprocalResult& result, Eigen::VectorXd& solution) {
  result.num_equations = static_cast<int>(system.matrix.rows());
  result.num_unknowns = static_cast<int>(system.matrix.cols());
  Eigen::SparseQR<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> qr;
  qr.compute(system.matrix);
  if (qr.info() != Eigen::Success) {
    result.message = "sparse QR failed on the " + std::to_string(result.num_equations) + " by " +
                     std::to_string(result.num_unknowns) + " system";
    return false;
  }
  result.rank = static_cast<int>(qr.rank());
  solution = qr.solve(system.rhs);
  return true;
}

// The residual of star(w) = r on every interior edge (removed ones too) and the closure of
// the given diagram around every interior vertex: max_edge_residual, worst_edge, max_closure_residual.
void measure_reciprocal_residuals(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F,
                                  const TriangleEdgeTopology& topology, const Eigen::VectorXd& force_densities,
                                  WeightsFromReciprocalResult& result) {
  const int num_vertices = static_cast<int>(V.rows());
  const Eigen::VectorXd star = hodge_star_cotan(V, F, result.weights, topology);
  double max_force_density = 0, max_dual_length = 0;
  for (Eigen::Index e = 0; e < topology.edges.rows(); ++e) {
    if (topology.is_boundary(e)) continue;
    max_force_density = std::max(max_force_density, std::abs(force_densities(e)));
    max_dual_length = std::max(max_dual_length, std::abs(force_densities(e)) *
                                                    (V.row(topology.edges(e, 1)) - V.row(topology.edges(e, 0))).norm());
  }
  const double density_scale = max_force_density > 0 ? max_force_density : 1.0;
  Eigen::MatrixX2d closure = Eigen::MatrixX2d::Zero(num_vertices, 2);
  for (Eigen::Index e = 0; e < topology.edges.rows(); ++e) {
    if (topology.is_boundary(e)) continue;
    const double residual = std::abs(star(e) - force_densities(e)) / density_scale;
    if (residual > result.max_edge_residual || result.worst_edge < 0) {
      result.max_edge_residual = residual;
      result.worst_edge = static_cast<int>(e);
    }
    const int i = topology.edges(e, 0), j = topology.edges(e, 1);
    const Eigen::RowVector2d vector = force_densities(e) * (V.row(j) - V.row(i));
    closure.row(i) += vector;
    closure.row(j) -= vector;
  }
  const std::vector<bool> on_boundary = boundary_vertex_mask(topology, num_vertices);
  for (int v = 0; v < num_vertices; ++v)
    if (!on_boundary[v])
      result.max_closure_residual =
          std::max(result.max_closure_residual, closure.row(v).norm() / (max_dual_length > 0 ? max_dual_length : 1.0));
}

// What the result says: reproduced, or which edge is off and by how much.
std::string consistency_message(const WeightsFromReciprocalResult& result) {
  std::string message = result.consistent
                            ? "the power diagram reproduces the reciprocal diagram"
                            : "not a reciprocal diagram of this triangulation: edge " + std::to_string(result.worst_edge) +
                                  " is off by " + std::to_string(result.max_edge_residual) +
                                  " of the largest force density (closure residual " +
                                  std::to_string(result.max_closure_residual) + ")";
  if (result.used_all_interior_edges)
    message += " (the closure rule's " + std::to_string(result.selected_edges.size()) +
               " equations with the 2 circumcentre rows had rank " + std::to_string(result.selected_rank) + " of " +
               std::to_string(result.num_unknowns) + ": solved all interior-edge equations by least squares instead)";
  return message;
}

}  // namespace

WeightsFromReciprocalResult weights_from_reciprocal(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F,
                                                    const Eigen::VectorXd& force_densities,
                                                    const WeightsFromReciprocalOptions& options) {
  const auto start_time = std::chrono::steady_clock::now();
  WeightsFromReciprocalResult result;
  const int num_vertices = static_cast<int>(V.rows());
  const TriangleEdgeTopology topology = checked_reciprocal_input(V, F, force_densities, options);

  // Step 1: the closure rule with edge tagging.
  if (!closure_rule_removed_edges(V, topology, result.removed_edges, result.removed_by)) {
    result.message = "the closure rule found no two free non-parallel edges for some interior vertex";
    return result;
  }
  result.selected_edges = kept_interior_edges(topology, result.removed_edges);

  // Step 2: the square system. The closure rule's pick is not always independent (e.g.
  // kernel dimension 3 on some perturbed grids): then every interior edge's equation is
  // kept and the consistent overdetermined system is solved in the least-squares sense.
  const WeightSystemBuilder builder(V, F, topology, force_densities, options);
  WeightSystem system = builder.build(result.selected_edges);
  Eigen::VectorXd solution;
  if (!solve_weight_system(system, result, solution)) return result;
  result.selected_rank = result.rank;
  if (result.rank < result.num_unknowns) {
    result.used_all_interior_edges = true;
    system = builder.build(kept_interior_edges(topology, {}));
    if (!solve_weight_system(system, result, solution)) return result;
  }
  result.weights.resize(num_vertices);
  for (int k = 0; k < result.num_unknowns; ++k) result.weights(system.column_vertex[k]) = solution(k);
  result.weights(options.fixed_vertex) = options.fixed_weight;
  result.solve_residual = (system.matrix * solution - system.rhs).lpNorm<Eigen::Infinity>();
  measure_reciprocal_residuals(V, F, topology, force_densities, result);

  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
  if (!result.weights.allFinite() || result.rank < result.num_unknowns) {
    result.message = "the system is rank deficient (rank " + std::to_string(result.rank) + " of " +
                     std::to_string(result.num_unknowns) +
                     "): degenerate triangles, or the closure rule removed dependent edges";
    if (!result.weights.allFinite()) result.weights.setZero();
    return result;
  }
  result.success = true;
  result.consistent = result.max_edge_residual <= options.consistency_tolerance;
  result.message = consistency_message(result);
  return result;
}

}  // namespace voussoir
