#include "core/processing/weight_editing.h"

#include <Eigen/SparseCore>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "core/input_error.h"
#include "core/power/hodge_star.h"
#include "core/power/mesh_from_weights.h"
#include "core/processing/weight_edit_session.h"
#include "core/processing/weight_editing_qp.h"
#include "core/scene_triangles.h"

namespace voussoir {
namespace {

using Clock = std::chrono::steady_clock;

Eigen::MatrixX3i editing_triangles(const Scene& scene, const std::string& source) {
  return scene_triangles(scene, source, "editing needs the regular triangulation (triangles)",
                         "run 'voussoir from-weights' first");
}

void check_scene(const Scene& scene, const std::string& source) {
  const Eigen::Index n = scene.vertices.rows();
  if (scene.weights.size() != n)
    throw InputError(source, "weights", "editing needs one power weight per vertex", "run 'voussoir from-weights' or give weights");
  if (scene.loads.size() != n) throw InputError(source, "loads", "editing needs one load per vertex", "give \"loads\"");
}

std::set<std::array<int, 3>> canonical_triangles(const Eigen::MatrixX3i& F) {
  std::set<std::array<int, 3>> set;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    std::array<int, 3> t{F(f, 0), F(f, 1), F(f, 2)};
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    set.insert(t);
  }
  return set;
}

double min_interior_star(const MeshFromWeightsResult& mesh) {
  const TriangleEdgeTopology topology = triangle_edge_topology(mesh.triangles, static_cast<int>(mesh.heights.size()));
  double smallest = std::numeric_limits<double>::infinity();
  for (Eigen::Index e = 0; e < topology.edges.rows(); ++e)
    if (!topology.is_boundary(e)) smallest = std::min(smallest, mesh.force_densities(e));
  return smallest;
}

// Applies weights (and the scene's segment tuples) from the current
// triangulation; on success writes the scene, otherwise leaves it.
WeightEditResult apply_weights(Scene& scene, const Scene& trial_template, const Eigen::VectorXd& weights,
                               bool require_same_topology, const WeightEditOptions& options) {
  WeightEditResult result;
  Scene trial = trial_template;
  trial.weights = weights;
  MeshFromWeightsOptions mesh_options;
  mesh_options.initial_triangles = editing_triangles(scene, options.source);
  mesh_options.initial_triangles_field = "faces";
  mesh_options.workspace = options.workspace;
  mesh_options.source = options.source;
  const MeshFromWeightsResult mesh = mesh_from_weights(trial, mesh_options);
  result.weights = weights;
  result.edge_flips = mesh.edge_flips;
  if (!mesh.success) {
    result.message = "the edit cannot be applied: " + mesh.message + "; scene unchanged";
    return result;
  }
  // Vertices hidden before the edit (in no face) stay hidden and are no reason to refuse it.
  std::vector<bool> in_face(static_cast<size_t>(scene.num_vertices()), false);
  for (Eigen::Index f = 0; f < mesh_options.initial_triangles.rows(); ++f)
    for (int c = 0; c < 3; ++c) in_face[static_cast<size_t>(mesh_options.initial_triangles(f, c))] = true;
  for (int v : mesh.hidden_vertices)
    if (in_face[static_cast<size_t>(v)]) result.hidden_vertices.push_back(v);
  if (!result.hidden_vertices.empty()) {
    result.message = "the edit would hide " + std::to_string(result.hidden_vertices.size()) + " vertices (first: " +
                     std::to_string(result.hidden_vertices.front()) + "); scene unchanged";
    return result;
  }
  result.topology_kept = canonical_triangles(mesh.triangles) == canonical_triangles(mesh_options.initial_triangles);
  result.min_interior_star = min_interior_star(mesh);
  result.max_segment_plane_misfit = mesh.max_segment_plane_misfit;
  if (require_same_topology && !result.topology_kept) {
    result.message = "the edit changed the topology (" + std::to_string(mesh.edge_flips) + " flips); scene unchanged";
    return result;
  }
  if (mesh.max_relative_residual > 1e-6 || !mesh.heights.allFinite()) {
    result.message = "vertical equilibrium failed (relative residual " + std::to_string(mesh.max_relative_residual) +
                     "); scene unchanged";
    return result;
  }
  scene = std::move(trial);
  store_mesh_from_weights(mesh, scene);
  scene.weights = weights;
  result.success = true;
  return result;
}

// Weight of every vertex as an affine expression of the QP variables.
struct WeightParameterisation {
  std::vector<AffineExpression> weight;  // #V
  int num_variables = 0;
  Eigen::VectorXd start;
  std::vector<AffineExpression> extra_objective;  // (h_k - h_hat_k) terms
};

// Hodge-star constraints of Liu Eq. 15 on the current triangulation, as affine
// expressions of the variables: star_e = star0_e + sum_m J_em w_m(x).
void star_constraints(const Scene& scene, const Eigen::MatrixX3i& F, const WeightParameterisation& parameters,
                      double relative_margin, std::vector<AffineExpression>& constraints, std::vector<double>& bounds,
                      std::vector<double>& scales) {
  const Eigen::MatrixX2d V = scene.vertices.leftCols<2>();
  const int n = static_cast<int>(V.rows());
  const TriangleEdgeTopology topology = triangle_edge_topology(F, n);
  const Eigen::VectorXd star0 = hodge_star_cotan(V, F, Eigen::VectorXd::Zero(n), topology);
  const Eigen::VectorXd star = hodge_star_cotan(V, F, scene.weights, topology);
  const Eigen::SparseMatrix<double, Eigen::RowMajor> J = hodge_star_weight_jacobian(V, F, topology);
  double mean_star = 0, mean_length_squared = 0;
  int interior = 0;
  for (Eigen::Index e = 0; e < topology.edges.rows(); ++e) {
    mean_length_squared += (V.row(topology.edges(e, 0)) - V.row(topology.edges(e, 1))).squaredNorm();
    if (topology.is_boundary(e)) continue;
    mean_star += std::abs(star(e));
    ++interior;
  }
  mean_star /= std::max(1, interior);
  mean_length_squared /= std::max<Eigen::Index>(1, topology.edges.rows());
  const double bound = relative_margin * mean_star;
  for (Eigen::Index e = 0; e < topology.edges.rows(); ++e) {
    if (topology.is_boundary(e)) continue;
    std::map<int, double> terms;
    double constant = star0(e);
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(J, e); it; ++it) {
      const AffineExpression& w = parameters.weight[static_cast<size_t>(it.col())];
      constant += it.value() * w.constant;
      for (const auto& [variable, coefficient] : w.terms) terms[variable] += it.value() * coefficient;
    }
    AffineExpression expression;
    expression.constant = constant;
    for (const auto& [variable, coefficient] : terms) expression.terms.emplace_back(variable, coefficient);
    constraints.push_back(std::move(expression));
    bounds.push_back(bound);
    scales.push_back(mean_length_squared);
  }
}

// The scene's segment tuples with a plane (a, b, h), fitted or given.
std::vector<BoundarySegment> scene_segments(const Scene& scene) {
  std::vector<BoundarySegment> segments;
  if (scene.segments)
    for (const BoundarySegment& segment : *scene.segments)
      if (segment.has_plane) segments.push_back(segment);
  return segments;
}

struct EditQpSolution {
  AffineQpResult qp;
  Eigen::VectorXd weights;  // #V, the parameterisation evaluated at the solution
};

// Liu Eq. 15 for a parameterisation: min sum_i (w_i - desired_i)^2 plus its extra
// terms, subject to the Hodge-star constraints on star_scene's triangulation.
EditQpSolution solve_edit_qp(const Scene& star_scene, const Eigen::MatrixX3i& F, const WeightParameterisation& parameters,
                             const Eigen::VectorXd& desired, const WeightEditOptions& options) {
  std::vector<AffineExpression> objective = parameters.extra_objective;
  for (size_t i = 0; i < parameters.weight.size(); ++i) {
    if (parameters.weight[i].terms.empty()) continue;  // a constant weight adds a constant
    AffineExpression residual = parameters.weight[i];
    residual.constant -= desired(static_cast<Eigen::Index>(i));
    objective.push_back(residual);
  }
  std::vector<AffineExpression> constraints;
  std::vector<double> bounds, scales;
  star_constraints(star_scene, F, parameters, options.relative_star_margin, constraints, bounds, scales);
  AffineQpOptions qp_options;
  qp_options.max_rounds = options.max_penalty_rounds;
  qp_options.initial_penalty = options.initial_penalty;
  EditQpSolution solution;
  solution.qp =
      solve_affine_qp(parameters.num_variables, objective, constraints, bounds, scales, parameters.start, qp_options);
  solution.weights.resize(static_cast<Eigen::Index>(parameters.weight.size()));
  for (size_t i = 0; i < parameters.weight.size(); ++i)
    solution.weights(static_cast<Eigen::Index>(i)) = parameters.weight[i].evaluate(solution.qp.x);
  return solution;
}

// Solves Liu Eq. 15 for a parameterisation, applies the result.
WeightEditResult solve_and_apply(Scene& scene, const Scene& trial_template, const WeightParameterisation& parameters,
                                 const Eigen::VectorXd& desired, const WeightEditOptions& options) {
  const auto start = Clock::now();
  const Eigen::MatrixX3i F = editing_triangles(scene, options.source);
  const EditQpSolution solution = solve_edit_qp(trial_template, F, parameters, desired, options);
  const AffineQpResult& qp = solution.qp;
  const Eigen::VectorXd& weights = solution.weights;
  WeightEditResult result;
  if (!qp.success) {
    result.weights = weights;
    result.message = "Liu Eq. 15 cannot keep the topology: " + qp.message + "; scene unchanged";
    result.penalty_rounds = qp.rounds;
    result.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return result;
  }
  result = apply_weights(scene, trial_template, weights, true, options);
  result.objective = qp.objective;
  result.penalty_rounds = qp.rounds;
  result.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

// Every weight a variable except fixed ones and segment vertices (set by their tuple).
WeightParameterisation free_weights(const Scene& scene, const Eigen::VectorXd& desired, const std::vector<bool>& fixed) {
  const int n = scene.num_vertices();
  WeightParameterisation parameters;
  parameters.weight.resize(static_cast<size_t>(n));
  std::vector<bool> on_segment(static_cast<size_t>(n), false);
  for (const BoundarySegment& segment : scene_segments(scene))
    for (int v : segment.vertices) on_segment[static_cast<size_t>(v)] = true;
  std::vector<double> start;
  for (int i = 0; i < n; ++i) {
    AffineExpression& w = parameters.weight[static_cast<size_t>(i)];
    if (on_segment[i]) {
      w.constant = scene.weights(i);
    } else if (!fixed.empty() && fixed[i]) {
      w.constant = desired(i);
    } else {
      w.terms.emplace_back(parameters.num_variables++, 1.0);
      start.push_back(scene.weights(i));
    }
  }
  parameters.start = Eigen::Map<Eigen::VectorXd>(start.data(), static_cast<Eigen::Index>(start.size()));
  return parameters;
}

}  // namespace

double weight_change_limit(const Eigen::MatrixXd& V) {
  if (V.rows() == 0) return 0;
  const Eigen::RowVector2d extent = V.leftCols<2>().colwise().maxCoeff() - V.leftCols<2>().colwise().minCoeff();
  return 1e3 * extent.squaredNorm();
}

Eigen::VectorXd falloff_weight_change(const Eigen::MatrixXd& V, int center_vertex, double center_change, double sigma) {
  Eigen::VectorXd change(V.rows());
  const Eigen::Vector2d center = V.row(center_vertex).head<2>().transpose();
  for (Eigen::Index i = 0; i < V.rows(); ++i)
    change(i) = std::exp(-(V.row(i).head<2>().transpose() - center).squaredNorm() / sigma) * center_change;
  return change;
}

WeightEditResult edit_weights(Scene& scene, const Eigen::VectorXd& weights, const WeightEditOptions& options) {
  const auto start = Clock::now();
  check_scene(scene, options.source);
  if (weights.size() != scene.num_vertices() || !weights.allFinite())
    throw InputError(options.source, "weights", "the edit needs one finite weight per vertex", "");
  if (options.session) {
    if (options.session->weights().size() != scene.num_vertices())
      throw InputError(options.source, "edit session", "the session was made from a different scene",
                       "make a WeightEditSession from this scene");
    WeightEditResult result = options.session->set_weights(weights);
    if (result.success) {
      options.session->store(scene);
      scene.force_diagram.reset();
    }
    result.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return result;
  }
  WeightEditResult result = apply_weights(scene, scene, weights, false, options);
  result.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

WeightEditResult edit_weight_with_falloff(Scene& scene, int vertex, double change, double sigma,
                                          const WeightEditOptions& options) {
  check_scene(scene, options.source);
  if (vertex < 0 || vertex >= scene.num_vertices())
    throw InputError(options.source, "vertex " + std::to_string(vertex), "no such vertex", "");
  if (!(sigma > 0)) throw InputError(options.source, "sigma", "must be positive", "");
  return edit_weights(scene, scene.weights + falloff_weight_change(scene.vertices, vertex, change, sigma), options);
}

WeightEditResult edit_weights_keep_topology(Scene& scene, const Eigen::VectorXd& desired_weights,
                                            const std::vector<bool>& fixed, const WeightEditOptions& options) {
  check_scene(scene, options.source);
  if (desired_weights.size() != scene.num_vertices() || !desired_weights.allFinite())
    throw InputError(options.source, "weights", "the edit needs one finite desired weight per vertex", "");
  const WeightParameterisation parameters = free_weights(scene, desired_weights, fixed);
  return solve_and_apply(scene, scene, parameters, desired_weights, options);
}

WeightEditResult edit_segments_keep_topology(Scene& scene, const Eigen::MatrixX2d& new_points,
                                             const WeightEditOptions& options) {
  check_scene(scene, options.source);
  std::vector<BoundarySegment> segments = scene_segments(scene);
  if (segments.empty())
    throw InputError(options.source, "segments", "the scene has no segment tuples with a, b, h",
                     "run 'voussoir from-weights' on a scene with unsupported boundary vertices");
  if (new_points.rows() != static_cast<Eigen::Index>(segments.size()))
    throw InputError(options.source, "segment points", "give one (a, b) per segment (" + std::to_string(segments.size()) + ")", "");
  const int n = scene.num_vertices();
  const Eigen::MatrixX2d V = scene.vertices.leftCols<2>();
  std::vector<double> old_h(segments.size());
  for (size_t k = 0; k < segments.size(); ++k) {
    old_h[k] = segments[k].h;
    if (std::isfinite(new_points(static_cast<Eigen::Index>(k), 0))) {
      // Moving (a, b) with h fixed would move the lifted points; start h so that the
      // first vertex keeps its weight, the QP then trades h against the rest.
      const int first = segments[k].vertices.front();
      const double a = new_points(static_cast<Eigen::Index>(k), 0), b = new_points(static_cast<Eigen::Index>(k), 1);
      segments[k].h += (segments[k].a - a) * V(first, 0) + (segments[k].b - b) * V(first, 1);
      segments[k].a = a;
      segments[k].b = b;
    }
  }
  // Segments sharing a vertex must agree there: h_l = h_k + (a_k - a_l) x_s + (b_k - b_l) y_s.
  // One variable per group of linked segments (breadth-first through shared vertices).
  std::map<int, std::vector<size_t>> segments_at;
  for (size_t k = 0; k < segments.size(); ++k)
    for (int v : segments[k].vertices) segments_at[v].push_back(k);
  std::vector<int> group(segments.size(), -1);
  std::vector<double> offset(segments.size(), 0);  // h_k = variable + offset_k
  WeightParameterisation parameters;
  for (size_t root = 0; root < segments.size(); ++root) {
    if (group[root] >= 0) continue;
    const int variable = parameters.num_variables++;
    group[root] = variable;
    offset[root] = 0;
    std::vector<size_t> queue{root};
    for (size_t q = 0; q < queue.size(); ++q) {
      const size_t k = queue[q];
      for (int v : segments[k].vertices)
        for (size_t l : segments_at[v]) {
          const double linked = offset[k] + (segments[k].a - segments[l].a) * V(v, 0) + (segments[k].b - segments[l].b) * V(v, 1);
          if (group[l] < 0) {
            group[l] = variable;
            offset[l] = linked;
            queue.push_back(l);
          } else if (std::abs(offset[l] - linked) > 1e-9 * (1 + std::abs(linked))) {
            WeightEditResult result;
            result.message = "segments " + std::to_string(k) + " and " + std::to_string(l) +
                             " cannot agree at their shared vertices with the moved points; scene unchanged";
            return result;
          }
        }
    }
  }
  std::vector<double> start(static_cast<size_t>(parameters.num_variables), 0.0);
  for (size_t k = 0; k < segments.size(); ++k) start[static_cast<size_t>(group[k])] = segments[k].h - offset[k];
  parameters.weight.resize(static_cast<size_t>(n));
  std::vector<int> segment_of(static_cast<size_t>(n), -1);
  for (size_t k = 0; k < segments.size(); ++k)
    for (int v : segments[k].vertices) segment_of[static_cast<size_t>(v)] = static_cast<int>(k);
  std::vector<double> vertex_start;
  for (int i = 0; i < n; ++i) {
    AffineExpression& w = parameters.weight[static_cast<size_t>(i)];
    const int k = segment_of[static_cast<size_t>(i)];
    if (k >= 0) {
      // w = |p|^2 - 2 (a x + b y + variable + offset)
      const BoundarySegment& s = segments[static_cast<size_t>(k)];
      w.constant = V.row(i).squaredNorm() - 2 * (s.a * V(i, 0) + s.b * V(i, 1) + offset[static_cast<size_t>(k)]);
      w.terms.emplace_back(group[static_cast<size_t>(k)], -2.0);
    } else {
      w.terms.emplace_back(parameters.num_variables++, 1.0);
      vertex_start.push_back(scene.weights(i));
    }
  }
  start.insert(start.end(), vertex_start.begin(), vertex_start.end());
  parameters.start = Eigen::Map<Eigen::VectorXd>(start.data(), static_cast<Eigen::Index>(start.size()));
  for (size_t k = 0; k < segments.size(); ++k) {
    AffineExpression penalty;  // h_k - h_hat_k
    penalty.terms.emplace_back(group[k], 1.0);
    penalty.constant = offset[k] - old_h[k];
    parameters.extra_objective.push_back(penalty);
  }
  // The scene to apply: segment tuples written with their new (a, b); h filled after the solve.
  Scene trial = scene;
  // Solve with the segments as they will be (h from the solution), then store them.
  WeightEditResult result;
  {
    const Eigen::MatrixX3i F = editing_triangles(scene, options.source);
    const auto start_time = Clock::now();
    // Every weight here is a variable or set by its segment tuple, so none is skipped as constant.
    const EditQpSolution solution = solve_edit_qp(scene, F, parameters, scene.weights, options);
    const AffineQpResult& qp = solution.qp;
    const Eigen::VectorXd& weights = solution.weights;
    if (!qp.success) {
      result.weights = weights;
      result.message = "Liu Eq. 15 cannot keep the topology with the moved segment points: " + qp.message + "; scene unchanged";
      result.penalty_rounds = qp.rounds;
      return result;
    }
    std::vector<BoundarySegment> imposed;  // the moved tuples, imposed on the weights
    for (size_t k = 0; k < segments.size(); ++k) {
      BoundarySegment segment;
      segment.vertices = segments[k].vertices;
      segment.a = segments[k].a;
      segment.b = segments[k].b;
      segment.h = qp.x(group[k]) + offset[k];
      imposed.push_back(std::move(segment));
    }
    trial.segments = std::move(imposed);
    result = apply_weights(scene, trial, weights, true, options);
    result.objective = qp.objective;
    result.penalty_rounds = qp.rounds;
    result.seconds = std::chrono::duration<double>(Clock::now() - start_time).count();
  }
  return result;
}

std::vector<int> vertices_near_polyline(const Eigen::MatrixXd& V, const Eigen::MatrixX2d& polyline, double width) {
  std::vector<int> near;
  for (Eigen::Index i = 0; i < V.rows(); ++i) {
    const Eigen::Vector2d p = V.row(i).head<2>().transpose();
    double distance = std::numeric_limits<double>::infinity();
    for (Eigen::Index k = 0; k + 1 < polyline.rows() || (polyline.rows() == 1 && k == 0); ++k) {
      const Eigen::Vector2d a = polyline.row(k).transpose();
      const Eigen::Vector2d b = polyline.rows() == 1 ? a : Eigen::Vector2d(polyline.row(k + 1).transpose());
      const Eigen::Vector2d ab = b - a;
      const double t = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
      distance = std::min(distance, (a + t * ab - p).norm());
    }
    if (distance <= width) near.push_back(static_cast<int>(i));
  }
  return near;
}

WeightEditResult create_sharp_feature(Scene& scene, const Eigen::MatrixX2d& polyline, double change, double width,
                                      const WeightEditOptions& options) {
  check_scene(scene, options.source);
  if (polyline.rows() < 1) throw InputError(options.source, "polyline", "needs at least one point", "");
  if (width <= 0) {
    const Eigen::MatrixX3i F = editing_triangles(scene, options.source);
    double total = 0;
    for (Eigen::Index f = 0; f < F.rows(); ++f) total += (scene.vertices.row(F(f, 0)) - scene.vertices.row(F(f, 1))).head<2>().norm();
    width = 0.5 * total / std::max<Eigen::Index>(1, F.rows());
  }
  const std::vector<int> feature = vertices_near_polyline(scene.vertices, polyline, width);
  if (feature.empty()) {
    WeightEditResult result;
    result.message = "no vertex within " + std::to_string(width) + " of the feature polyline; scene unchanged";
    return result;
  }
  Eigen::VectorXd desired = scene.weights;
  std::vector<bool> fixed(static_cast<size_t>(scene.num_vertices()), false);
  for (int v : feature) {
    desired(v) += change;
    fixed[static_cast<size_t>(v)] = true;
  }
  return edit_weights_keep_topology(scene, desired, fixed, options);
}

}  // namespace voussoir
