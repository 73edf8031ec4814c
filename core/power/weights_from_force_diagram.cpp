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
  if (!V.allFinite()) throw InputError(kSource, "vertices", "not all finite", "give finite plan positions");
  for (size_t f = 0; f < faces.size(); ++f) {
    if (faces[f].size() < 3)
      throw InputError(kSource, "faces[" + std::to_string(f) + "]", "has fewer than 3 corners",
                       "give every face at least 3 vertices");
    for (int v : faces[f])
      if (v < 0 || v >= num_vertices)
        throw InputError(kSource, "faces[" + std::to_string(f) + "]", "vertex index out of range",
                         "use indices below " + std::to_string(num_vertices));
  }
  if (edges.rows() > 0 && (edges.minCoeff() < 0 || edges.maxCoeff() >= num_vertices))
    throw InputError(kSource, "edges", "vertex index out of range", "use indices below " + std::to_string(num_vertices));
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
  if (!force_vertices.allFinite())
    throw InputError(kSource, "force_diagram.vertices", "not all finite", "run bestfit again for a finite force diagram");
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
  int num_loose = 0;  // vertices at a supported edge
  int pair(int v, int d) const { return pair_index.at(static_cast<std::int64_t>(v) * num_dual + d); }
  int class_of(int v, int d) const { return pair_class[static_cast<size_t>(pair(v, d))]; }
};

Fans vertex_fans(int num_vertices, const std::vector<std::vector<int>>& faces, const Eigen::MatrixX2i& edges,
                 const Eigen::MatrixX2i& force_edges, int num_dual) {
  Fans fans;
  fans.num_dual = num_dual;
  auto add = [&](int v, int d) {
    const std::int64_t key = static_cast<std::int64_t>(v) * num_dual + d;
    auto inserted = fans.pair_index.emplace(key, static_cast<int>(fans.pair_vertex.size()));
    if (inserted.second) fans.pair_vertex.push_back(v);
    return inserted.first->second;
  };
  // A supported edge's ends: the support takes whatever their faces' planes
  // disagree by, so their faces are not joined there.
  std::vector<bool> loose(static_cast<size_t>(num_vertices), false);
  for (Eigen::Index e = 0; e < edges.rows(); ++e)
    if (force_edges(e, 0) < 0) loose[edges(e, 0)] = loose[edges(e, 1)] = true;
  for (size_t f = 0; f < faces.size(); ++f)
    for (int v : faces[f]) add(v, static_cast<int>(f));
  std::vector<Eigen::Vector2i> joins;
  for (Eigen::Index e = 0; e < edges.rows(); ++e) {
    const int a = force_edges(e, 0), b = force_edges(e, 1);
    if (a < 0) continue;
    for (int c = 0; c < 2; ++c) {
      const int v = edges(e, c), pair_a = add(v, a), pair_b = add(v, b);
      if (!loose[v]) joins.emplace_back(pair_a, pair_b);
    }
  }
  Eigen::MatrixX2i join_rows(static_cast<Eigen::Index>(joins.size()), 2);
  for (size_t k = 0; k < joins.size(); ++k) join_rows.row(static_cast<Eigen::Index>(k)) = joins[k].transpose();
  fans.pair_class = connected_components(static_cast<int>(fans.pair_vertex.size()), join_rows);
  fans.num_classes =
      fans.pair_class.empty() ? 0 : *std::max_element(fans.pair_class.begin(), fans.pair_class.end()) + 1;
  for (int v = 0; v < num_vertices; ++v) fans.num_loose += loose[v];
  return fans;
}

// Phi_j - Phi_i = c_d . (p_j - p_i) for every dual edge and both its dual vertices.
struct PotentialEquations {
  Eigen::MatrixX2i classes;  // (class of i, class of j) per row
  Eigen::VectorXi dual;      // d per row
  Eigen::VectorXd rhs;
  double inconsistency = 0;  // max over dual edges of the two rows' difference: the diagram's own non-parallelism
};

PotentialEquations potential_equations(const Eigen::MatrixX2d& V, const Eigen::MatrixX2i& edges,
                                       const Eigen::MatrixX2d& force_vertices, const Eigen::MatrixX2i& force_edges,
                                       const Fans& fans) {
  std::vector<Eigen::Vector3i> rows;  // class of i, class of j, d
  std::vector<double> rhs;
  PotentialEquations equations;
  for (Eigen::Index e = 0; e < edges.rows(); ++e) {
    if (force_edges(e, 0) < 0) continue;
    const int i = edges(e, 0), j = edges(e, 1);
    for (int side = 0; side < 2; ++side) {
      const int d = force_edges(e, side);
      rows.emplace_back(fans.class_of(i, d), fans.class_of(j, d), d);
      rhs.push_back(power_point(force_vertices, d).dot((V.row(j) - V.row(i)).transpose()));
    }
    equations.inconsistency = std::max(equations.inconsistency, std::abs(rhs[rhs.size() - 1] - rhs[rhs.size() - 2]));
  }
  const Eigen::Index num_rows = static_cast<Eigen::Index>(rows.size());
  equations.classes.resize(num_rows, 2);
  equations.dual.resize(num_rows);
  equations.rhs.resize(num_rows);
  for (Eigen::Index k = 0; k < num_rows; ++k) {
    equations.classes.row(k) << rows[k](0), rows[k](1);
    equations.dual(k) = rows[k](2);
    equations.rhs(k) = rhs[k];
  }
  return equations;
}

// Phi per class: least squares, and when some row misses by more than
// seam_tolerance, minimising sum_k |residual_k| (iteratively reweighted least
// squares on the graph Laplacian, one class of every connected component held
// at 0): where supports inside the plan carry a moment, Phi cannot close
// around them, and the L1 fit puts that jump on the fewest equations (a seam)
// instead of spreading it over the diagram; the other rows are then solved
// again without the seam's. NaN for classes in no equation.
struct PotentialSolve {
  Eigen::VectorXd class_phi;
  Eigen::VectorXd residuals;  // per row
  int num_components = 0, num_unknowns = 0, iterations = 0;
  bool converged = true;  // the L1 fit stopped on its gain, not on the step cap
};

PotentialSolve solve_potential(const PotentialEquations& equations, int num_classes, double seam_tolerance) {
  PotentialSolve solve;
  const Eigen::Index num_rows = equations.rhs.size();
  std::vector<bool> used(static_cast<size_t>(num_classes), false);
  for (Eigen::Index r = 0; r < num_rows; ++r) used[equations.classes(r, 0)] = used[equations.classes(r, 1)] = true;
  const std::vector<int> component = connected_components(num_classes, equations.classes);
  std::vector<int> column(static_cast<size_t>(num_classes), -1);
  std::vector<bool> anchored(static_cast<size_t>(num_classes), false);  // per component id
  for (int c = 0; c < num_classes; ++c) {
    if (!used[c]) continue;
    if (!anchored[component[c]]) {
      anchored[component[c]] = true;  // this class holds Phi = 0
      ++solve.num_components;
      continue;
    }
    column[c] = solve.num_unknowns++;
  }
  solve.class_phi = Eigen::VectorXd::Constant(num_classes, std::numeric_limits<double>::quiet_NaN());
  for (int c = 0; c < num_classes; ++c)
    if (used[c]) solve.class_phi(c) = 0;
  solve.residuals = -equations.rhs;
  if (solve.num_unknowns == 0) return solve;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
  bool analysed = false;
  auto weighted_solve = [&](const Eigen::VectorXd& row_weight) {
    std::vector<Eigen::Triplet<double>> entries;
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(solve.num_unknowns);
    for (Eigen::Index r = 0; r < num_rows; ++r) {
      const int ci = column[equations.classes(r, 0)], cj = column[equations.classes(r, 1)];
      const double weight = row_weight(r), b = weight * equations.rhs(r);  // Phi_j - Phi_i = rhs
      if (cj >= 0) entries.emplace_back(cj, cj, weight), rhs(cj) += b;
      if (ci >= 0) entries.emplace_back(ci, ci, weight), rhs(ci) -= b;
      if (ci >= 0 && cj >= 0) entries.emplace_back(ci, cj, -weight), entries.emplace_back(cj, ci, -weight);
    }
    Eigen::SparseMatrix<double> normal(solve.num_unknowns, solve.num_unknowns);
    normal.setFromTriplets(entries.begin(), entries.end());
    if (!analysed) ldlt.analyzePattern(normal), analysed = true;
    ldlt.factorize(normal);
    const Eigen::VectorXd solution = ldlt.solve(rhs);
    if (ldlt.info() != Eigen::Success || !solution.allFinite())
      throw NumericalFailure("weights from the force diagram: the stress potential's normal equations are singular (" +
                             std::to_string(solve.num_unknowns) + " unknowns, " + std::to_string(num_rows) +
                             " edge equations)");
    for (int c = 0; c < num_classes; ++c)
      if (column[c] >= 0) solve.class_phi(c) = solution(column[c]);
    for (Eigen::Index r = 0; r < num_rows; ++r)
      solve.residuals(r) =
          solve.class_phi(equations.classes(r, 1)) - solve.class_phi(equations.classes(r, 0)) - equations.rhs(r);
    return solve.residuals.cwiseAbs().sum();
  };
  Eigen::VectorXd row_weight = Eigen::VectorXd::Ones(num_rows);
  double objective = weighted_solve(row_weight);
  solve.iterations = 1;
  if (solve.residuals.cwiseAbs().maxCoeff() <= seam_tolerance) return solve;  // consistent: least squares is exact
  const double floor = std::max(equations.inconsistency, 1e-12 * equations.rhs.cwiseAbs().maxCoeff()) +
                       std::numeric_limits<double>::min();
  constexpr int kMaxL1Steps = 100;
  solve.converged = false;
  for (; solve.iterations < kMaxL1Steps; ++solve.iterations) {
    row_weight = (solve.residuals.cwiseAbs().array().max(floor)).inverse().matrix() * floor;
    const double next = weighted_solve(row_weight);
    if (!(next < objective * (1 - 1e-9))) {
      solve.converged = true;
      break;
    }
    objective = next;
  }
  // The seam's rows stand out: solve the rest exactly without them.
  for (Eigen::Index r = 0; r < num_rows; ++r) row_weight(r) = std::abs(solve.residuals(r)) > seam_tolerance ? 1e-12 : 1.0;
  weighted_solve(row_weight);
  ++solve.iterations;
  return solve;
}

// Phi per vertex (Phi of its only class, or the median over the classes of a
// vertex at a supported edge); vertices in no equation take Phi from a
// neighbouring face's plane. Faces whose plane their corners' Phi do not
// follow (beyond `seam_tolerance`) are marked.
Eigen::VectorXd vertex_potential(const Eigen::MatrixX2d& V, const std::vector<std::vector<int>>& faces,
                                 const Eigen::MatrixX2d& force_vertices, const Fans& fans,
                                 const PotentialEquations& equations, const PotentialSolve& solve,
                                 double seam_tolerance, WeightsFromForceDiagramResult& result) {
  const int num_vertices = static_cast<int>(V.rows());
  std::vector<std::vector<double>> values(static_cast<size_t>(num_vertices));
  std::vector<bool> counted(static_cast<size_t>(fans.num_classes), false);
  for (size_t p = 0; p < fans.pair_vertex.size(); ++p) {
    const int c = fans.pair_class[p];
    if (std::isnan(solve.class_phi(c)) || counted[c]) continue;
    counted[c] = true;
    values[fans.pair_vertex[p]].push_back(solve.class_phi(c));
  }
  Eigen::VectorXd phi = Eigen::VectorXd::Constant(num_vertices, std::numeric_limits<double>::quiet_NaN());
  for (int v = 0; v < num_vertices; ++v) {
    std::vector<double>& list = values[v];
    if (list.empty()) continue;
    std::nth_element(list.begin(), list.begin() + list.size() / 2, list.end());
    phi(v) = list[list.size() / 2];
  }
  result.face_split.assign(faces.size(), false);
  result.face_constrained.assign(faces.size(), false);
  std::vector<bool> vertex_split(static_cast<size_t>(num_vertices), false);
  for (size_t f = 0; f < faces.size(); ++f)
    for (int v : faces[f]) {
      const double own = solve.class_phi(fans.class_of(v, static_cast<int>(f)));
      if (std::isnan(own)) continue;
      result.face_constrained[f] = true;
      if (std::abs(own - phi(v)) > seam_tolerance) result.face_split[f] = true, vertex_split[v] = true;
    }
  for (Eigen::Index r = 0; r < equations.rhs.size(); ++r) {
    const int d = equations.dual(r);
    if (std::abs(solve.residuals(r)) > seam_tolerance && d < static_cast<int>(faces.size())) result.face_split[d] = true;
  }
  for (int v = 0; v < num_vertices; ++v) result.split_vertices += vertex_split[v];
  // Corners in no equation: the plane of a face with a known corner.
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
  const Fans fans =
      vertex_fans(static_cast<int>(V.rows()), faces, edges, force_edges, static_cast<int>(force_vertices.rows()));
  const PotentialEquations equations = potential_equations(V, edges, force_vertices, force_edges, fans);
  result.num_equations = static_cast<int>(equations.rhs.size());
  result.loose_vertices = fans.num_loose;
  // A plane its corners miss by more than 100 times the diagram's own worst
  // non-parallelism is on a seam.
  const double scale = equations.rhs.size() ? equations.rhs.cwiseAbs().maxCoeff() : 0.0;
  const double seam_tolerance = std::max(100 * equations.inconsistency, 1e-9 * scale);
  const PotentialSolve solve = solve_potential(equations, fans.num_classes, seam_tolerance);
  result.num_components = solve.num_components;
  result.num_unknowns = solve.num_unknowns;
  result.iterations = solve.iterations;
  result.l1_converged = solve.converged;
  const Eigen::VectorXd phi =
      vertex_potential(V, faces, force_vertices, fans, equations, solve, seam_tolerance, result);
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
