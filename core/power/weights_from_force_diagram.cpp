#include "core/power/weights_from_force_diagram.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <unordered_map>

#include "core/cross2.h"
#include "core/input_error.h"
#include "core/network.h"
#include "core/power/hodge_star.h"

namespace voussoir {
namespace {

const char* kSource = "weights_from_force_diagram";
constexpr double kPi = 3.14159265358979323846;

void check_input(const Eigen::MatrixX2d& V, const std::vector<std::vector<int>>& faces, const Eigen::MatrixX2i& edges,
                 const Eigen::MatrixX2d& force_vertices, const Eigen::MatrixX2i& force_edges) {
  const int num_vertices = static_cast<int>(V.rows());
  for (size_t f = 0; f < faces.size(); ++f)
    for (int v : faces[f])
      if (v < 0 || v >= num_vertices)
        throw InputError(kSource, "faces[" + std::to_string(f) + "]", "vertex index out of range", "");
  if (edges.rows() > 0 && (edges.minCoeff() < 0 || edges.maxCoeff() >= num_vertices))
    throw InputError(kSource, "edges", "vertex index out of range", "");
  if (force_vertices.rows() < static_cast<Eigen::Index>(faces.size()))
    throw InputError(kSource, "force_diagram.vertices",
                     "has " + std::to_string(force_vertices.rows()) + " points for " + std::to_string(faces.size()) +
                         " faces",
                     "give one dual vertex per face first (run bestfit again)");
  if (force_edges.rows() != edges.rows())
    throw InputError(kSource, "force_diagram.edges",
                     "has " + std::to_string(force_edges.rows()) + " rows for " + std::to_string(edges.rows()) +
                         " edges",
                     "give one dual edge per edge");
  for (Eigen::Index e = 0; e < force_edges.rows(); ++e) {
    const int a = force_edges(e, 0), b = force_edges(e, 1);
    if (a < 0 && b < 0) continue;
    if (a < 0 || b < 0 || a >= force_vertices.rows() || b >= force_vertices.rows())
      throw InputError(kSource, "force_diagram.edges[" + std::to_string(e) + "]", "index out of range or half set",
                       "give two dual vertices, or [-1, -1] for none");
  }
  if (!force_vertices.allFinite()) throw InputError(kSource, "force_diagram.vertices", "not all finite", "");
}

// The power-diagram point of dual vertex d: the force diagram turned back by -90 degrees.
Eigen::Vector2d power_point(const Eigen::MatrixX2d& force_vertices, int d) {
  return Eigen::Vector2d(force_vertices(d, 1), -force_vertices(d, 0));
}

// The fans: one Phi unknown per class of (vertex, dual vertex) pairs joined
// across the dual edges at that vertex.
struct Fans {
  std::unordered_map<std::int64_t, int> pair_index;  // key v * #D + d
  std::vector<int> pair_vertex;
  std::vector<int> pair_class;
  int num_classes = 0;
  int num_dual = 0;
  int pair(int v, int d) const { return pair_index.at(static_cast<std::int64_t>(v) * num_dual + d); }
  int class_of(int v, int d) const { return pair_class[static_cast<size_t>(pair(v, d))]; }
};

Fans vertex_fans(const std::vector<std::vector<int>>& faces, const Eigen::MatrixX2i& edges,
                 const Eigen::MatrixX2i& force_edges, int num_dual) {
  Fans fans;
  fans.num_dual = num_dual;
  auto add = [&](int v, int d) {
    const std::int64_t key = static_cast<std::int64_t>(v) * num_dual + d;
    auto [it, inserted] = fans.pair_index.emplace(key, static_cast<int>(fans.pair_vertex.size()));
    if (inserted) fans.pair_vertex.push_back(v);
    return it->second;
  };
  for (size_t f = 0; f < faces.size(); ++f)
    for (int v : faces[f]) add(v, static_cast<int>(f));
  std::vector<Eigen::Vector2i> joins;
  for (Eigen::Index e = 0; e < edges.rows(); ++e) {
    const int a = force_edges(e, 0), b = force_edges(e, 1);
    if (a < 0) continue;
    for (int c = 0; c < 2; ++c) joins.emplace_back(add(edges(e, c), a), add(edges(e, c), b));
  }
  Eigen::MatrixX2i join_rows(static_cast<Eigen::Index>(joins.size()), 2);
  for (size_t k = 0; k < joins.size(); ++k) join_rows.row(static_cast<Eigen::Index>(k)) = joins[k].transpose();
  fans.pair_class = connected_components(static_cast<int>(fans.pair_vertex.size()), join_rows);
  fans.num_classes =
      fans.pair_class.empty() ? 0 : *std::max_element(fans.pair_class.begin(), fans.pair_class.end()) + 1;
  return fans;
}

// Phi_j - Phi_i = c_d . (p_j - p_i) for every dual edge and both its dual vertices.
struct PotentialEquations {
  Eigen::MatrixX2i classes;  // (class of i, class of j) per row
  Eigen::VectorXd rhs;
};

PotentialEquations potential_equations(const Eigen::MatrixX2d& V, const Eigen::MatrixX2i& edges,
                                       const Eigen::MatrixX2d& force_vertices, const Eigen::MatrixX2i& force_edges,
                                       const Fans& fans) {
  std::vector<Eigen::Vector2i> rows;
  std::vector<double> rhs;
  for (Eigen::Index e = 0; e < edges.rows(); ++e) {
    if (force_edges(e, 0) < 0) continue;
    const int i = edges(e, 0), j = edges(e, 1);
    for (int side = 0; side < 2; ++side) {
      const int d = force_edges(e, side);
      rows.emplace_back(fans.class_of(i, d), fans.class_of(j, d));
      rhs.push_back(power_point(force_vertices, d).dot((V.row(j) - V.row(i)).transpose()));
    }
  }
  PotentialEquations equations;
  equations.classes.resize(static_cast<Eigen::Index>(rows.size()), 2);
  equations.rhs.resize(static_cast<Eigen::Index>(rows.size()));
  for (size_t k = 0; k < rows.size(); ++k) {
    equations.classes.row(static_cast<Eigen::Index>(k)) = rows[k].transpose();
    equations.rhs(static_cast<Eigen::Index>(k)) = rhs[k];
  }
  return equations;
}

// Least-squares Phi per class (graph Laplacian normal equations, one class of
// every connected component held at 0). NaN for classes in no equation.
Eigen::VectorXd solve_potential(const PotentialEquations& equations, int num_classes, int& num_components,
                                int& num_unknowns) {
  std::vector<bool> used(static_cast<size_t>(num_classes), false);
  for (Eigen::Index r = 0; r < equations.classes.rows(); ++r) used[equations.classes(r, 0)] = used[equations.classes(r, 1)] = true;
  const std::vector<int> component = connected_components(num_classes, equations.classes);
  std::vector<int> column(static_cast<size_t>(num_classes), -1);
  std::vector<bool> anchored(static_cast<size_t>(num_classes), false);  // per component id
  num_components = 0;
  num_unknowns = 0;
  for (int c = 0; c < num_classes; ++c) {
    if (!used[c]) continue;
    if (!anchored[component[c]]) {
      anchored[component[c]] = true;  // this class holds Phi = 0
      ++num_components;
      continue;
    }
    column[c] = num_unknowns++;
  }
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(num_unknowns);
  for (Eigen::Index r = 0; r < equations.classes.rows(); ++r) {
    const int ci = column[equations.classes(r, 0)], cj = column[equations.classes(r, 1)];
    const double b = equations.rhs(r);  // Phi_j - Phi_i = b
    if (cj >= 0) entries.emplace_back(cj, cj, 1.0), rhs(cj) += b;
    if (ci >= 0) entries.emplace_back(ci, ci, 1.0), rhs(ci) -= b;
    if (ci >= 0 && cj >= 0) entries.emplace_back(ci, cj, -1.0), entries.emplace_back(cj, ci, -1.0);
  }
  Eigen::VectorXd phi = Eigen::VectorXd::Constant(num_classes, std::numeric_limits<double>::quiet_NaN());
  for (int c = 0; c < num_classes; ++c)
    if (used[c] && column[c] < 0) phi(c) = 0;
  if (num_unknowns == 0) return phi;
  Eigen::SparseMatrix<double> normal(num_unknowns, num_unknowns);
  normal.setFromTriplets(entries.begin(), entries.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(normal);
  const Eigen::VectorXd solution = ldlt.solve(rhs);
  for (int c = 0; c < num_classes; ++c)
    if (column[c] >= 0) phi(c) = solution(column[c]);
  return phi;
}

// Phi per vertex: its fan with the most equations; vertices with none take
// Phi from a neighbouring face's plane. Marks split vertices and faces.
Eigen::VectorXd vertex_potential(const Eigen::MatrixX2d& V, const std::vector<std::vector<int>>& faces,
                                 const Eigen::MatrixX2d& force_vertices, const Fans& fans,
                                 const PotentialEquations& equations, const Eigen::VectorXd& class_phi,
                                 WeightsFromForceDiagramResult& result) {
  const int num_vertices = static_cast<int>(V.rows());
  std::vector<int> rows_of_class(static_cast<size_t>(fans.num_classes), 0);
  for (Eigen::Index r = 0; r < equations.classes.rows(); ++r)
    ++rows_of_class[equations.classes(r, 0)], ++rows_of_class[equations.classes(r, 1)];
  std::vector<int> main_class(static_cast<size_t>(num_vertices), -1), fans_with_rows(static_cast<size_t>(num_vertices), 0);
  std::vector<bool> counted(static_cast<size_t>(fans.num_classes), false);
  for (size_t p = 0; p < fans.pair_vertex.size(); ++p) {
    const int v = fans.pair_vertex[p], c = fans.pair_class[p];
    if (rows_of_class[c] == 0) continue;
    if (!counted[c]) counted[c] = true, ++fans_with_rows[v];
    if (main_class[v] < 0 || rows_of_class[c] > rows_of_class[main_class[v]]) main_class[v] = c;
  }
  Eigen::VectorXd phi = Eigen::VectorXd::Constant(num_vertices, std::numeric_limits<double>::quiet_NaN());
  for (int v = 0; v < num_vertices; ++v) {
    if (main_class[v] >= 0) phi(v) = class_phi(main_class[v]);
    result.split_vertices += fans_with_rows[v] > 1;
  }
  result.face_split.assign(faces.size(), false);
  result.face_constrained.assign(faces.size(), false);
  for (size_t f = 0; f < faces.size(); ++f)
    for (int v : faces[f]) {
      const int c = fans.class_of(v, static_cast<int>(f));
      if (rows_of_class[c] == 0) continue;
      result.face_constrained[f] = true;
      if (c != main_class[v]) result.face_split[f] = true;
    }
  // Unconstrained corners: the plane of a face with a known corner.
  for (bool changed = true; changed;) {
    changed = false;
    for (size_t f = 0; f < faces.size(); ++f) {
      int known = -1;
      for (int v : faces[f])
        if (!std::isnan(phi(v))) known = v;
      if (known < 0) continue;
      const Eigen::Vector2d c = power_point(force_vertices, static_cast<int>(f));
      for (int v : faces[f])
        if (std::isnan(phi(v))) phi(v) = phi(known) + c.dot((V.row(v) - V.row(known)).transpose()), changed = true;
    }
  }
  for (int v = 0; v < num_vertices; ++v)
    if (std::isnan(phi(v))) phi(v) = 0.5 * V.row(v).squaredNorm();  // in no face: weight 0
  return phi;
}

// Bounding-box diagonal of the force-diagram vertices that dual edges use.
double used_diagram_size(const Eigen::MatrixX2d& force_vertices, const Eigen::MatrixX2i& force_edges) {
  Eigen::Vector2d low = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity()), high = -low;
  for (Eigen::Index e = 0; e < force_edges.rows(); ++e)
    for (int c = 0; c < 2; ++c) {
      const int d = force_edges(e, c);
      if (d < 0) continue;
      low = low.cwiseMin(force_vertices.row(d).transpose());
      high = high.cwiseMax(force_vertices.row(d).transpose());
    }
  return low.allFinite() ? (high - low).norm() : 0.0;
}

// max_vertex_distance, max_split_distance, max_angle_degrees and zero_force_edges.
void measure_disagreement(const Eigen::MatrixX2d& force_vertices, const Eigen::MatrixX2i& force_edges,
                          const WeightsFromForceDiagramOptions& options, WeightsFromForceDiagramResult& result) {
  const int num_faces = static_cast<int>(result.power_vertices.rows());
  result.diagram_size = used_diagram_size(force_vertices, force_edges);
  const double size = result.diagram_size > 0 ? result.diagram_size : 1.0;
  auto rotated = [&](int f) { return Eigen::Vector2d(-result.power_vertices(f, 1), result.power_vertices(f, 0)); };
  auto usable = [&](int f) { return f < num_faces && result.face_constrained[f] && !result.face_split[f]; };
  for (int f = 0; f < num_faces; ++f) {
    if (!result.face_constrained[f]) continue;
    const double distance = (rotated(f) - force_vertices.row(f).transpose()).norm() / size;
    const double measured = std::isnan(distance) ? std::numeric_limits<double>::infinity() : distance;
    if (result.face_split[f]) {
      result.max_split_distance = std::max(result.max_split_distance, measured);
    } else if (measured > result.max_vertex_distance || result.worst_face < 0) {
      result.max_vertex_distance = measured;
      result.worst_face = f;
    }
  }
  for (Eigen::Index e = 0; e < force_edges.rows(); ++e) {
    const int a = force_edges(e, 0), b = force_edges(e, 1);
    if (a < 0 || !usable(a) || !usable(b)) continue;
    const Eigen::Vector2d force = (force_vertices.row(b) - force_vertices.row(a)).transpose();
    if (force.norm() <= options.zero_force_fraction * size) {
      ++result.zero_force_edges;
      continue;
    }
    const Eigen::Vector2d power = rotated(b) - rotated(a);
    const double angle = std::atan2(std::abs(cross2(force, power)), force.dot(power)) * 180 / kPi;
    const double measured = std::isnan(angle) ? 180.0 : angle;
    if (measured > result.max_angle_degrees || result.worst_edge < 0) {
      result.max_angle_degrees = measured;
      result.worst_edge = static_cast<int>(e);
    }
  }
}

}  // namespace

WeightsFromForceDiagramResult weights_from_force_diagram(const Eigen::MatrixX2d& V,
                                                         const std::vector<std::vector<int>>& faces,
                                                         const Eigen::MatrixX2i& edges,
                                                         const Eigen::MatrixX2d& force_vertices,
                                                         const Eigen::MatrixX2i& force_edges,
                                                         const WeightsFromForceDiagramOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  check_input(V, faces, edges, force_vertices, force_edges);
  if (options.fixed_vertex < 0 || options.fixed_vertex >= V.rows())
    throw InputError(kSource, "fixed_vertex", "out of range", "give a vertex index");
  WeightsFromForceDiagramResult result;
  const Fans fans = vertex_fans(faces, edges, force_edges, static_cast<int>(force_vertices.rows()));
  const PotentialEquations equations = potential_equations(V, edges, force_vertices, force_edges, fans);
  result.num_equations = static_cast<int>(equations.rhs.size());
  const Eigen::VectorXd class_phi =
      solve_potential(equations, fans.num_classes, result.num_components, result.num_unknowns);
  const Eigen::VectorXd phi = vertex_potential(V, faces, force_vertices, fans, equations, class_phi, result);
  // Liu Eq. 9 inverted, then shifted so the fixed vertex has its weight.
  result.weights = V.rowwise().squaredNorm() - 2 * phi;
  result.weights.array() += options.fixed_weight - result.weights(options.fixed_vertex);
  result.power_vertices = weighted_circumcenters(V, faces, result.weights);
  for (size_t f = 0; f < faces.size(); ++f) {
    result.split_faces += result.face_split[f];
    result.unconstrained_faces += !result.face_constrained[f];
  }
  measure_disagreement(force_vertices, force_edges, options, result);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace voussoir
