#include "core/bestfit/force_diagram.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <string>

#include "core/input_error.h"

namespace voussoir {
namespace {

int find_root(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

}  // namespace

ForceDiagramTopology force_diagram_topology(int num_vertices, const std::vector<std::vector<int>>& faces,
                                            const Eigen::MatrixX2i& edges, const std::vector<bool>& supported) {
  ForceDiagramTopology topology;
  const int num_edges = static_cast<int>(edges.rows());
  topology.num_faces = static_cast<int>(faces.size());
  std::map<std::pair<int, int>, int> edge_index;
  for (int e = 0; e < num_edges; ++e) edge_index[{std::min(edges(e, 0), edges(e, 1)), std::max(edges(e, 0), edges(e, 1))}] = e;
  std::vector<int> left(static_cast<size_t>(num_edges), -1), right(static_cast<size_t>(num_edges), -1);
  for (int f = 0; f < topology.num_faces; ++f) {
    const auto& face = faces[f];
    for (size_t k = 0; k < face.size(); ++k) {
      const int a = face[k], b = face[(k + 1) % face.size()];
      const auto found = edge_index.find({std::min(a, b), std::max(a, b)});
      // A side between two supports is not in Gamma, listed or not (COMPAS
      // marks it _is_edge false after update_boundaries).
      if (found == edge_index.end() && supported[a] && supported[b]) continue;
      if (found == edge_index.end())
        throw InputError("form diagram", "faces[" + std::to_string(f) + "]",
                         "uses the edge " + std::to_string(a) + "-" + std::to_string(b) + " that is not in \"edges\"",
                         "list every face edge in \"edges\", or omit \"edges\"");
      const int e = found->second;
      int& side = edges(e, 0) == a ? left[e] : right[e];
      if (side >= 0)
        throw InputError("form diagram", "edges[" + std::to_string(e) + "]",
                         "is used twice in the same direction (faces not consistently CCW or non-manifold)",
                         "orient every face counter-clockwise in plan");
      side = f;
    }
  }
  topology.in_form.assign(static_cast<size_t>(num_edges), false);
  topology.chain_of_edge.assign(static_cast<size_t>(num_edges), -1);
  topology.dual_edges = Eigen::MatrixX2i::Constant(num_edges, 2, -1);
  // Open edges, grouped into chains through their unsupported vertices.
  std::vector<int> parent(static_cast<size_t>(num_edges));
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<int> open_edge_at_vertex(static_cast<size_t>(num_vertices), -1);
  for (int e = 0; e < num_edges; ++e) {
    const int a = edges(e, 0), b = edges(e, 1);
    topology.in_form[e] = !(supported[a] && supported[b]);
    if (!topology.in_form[e]) continue;
    if (left[e] < 0 && right[e] < 0)
      throw InputError("form diagram", "edges[" + std::to_string(e) + "]",
                       "is unsupported but belongs to no face, so it has no place in the force diagram",
                       "give faces that cover every unsupported edge");
    if (left[e] >= 0 && right[e] >= 0) continue;
    for (int v : {a, b})
      if (!supported[v]) {
        if (open_edge_at_vertex[v] >= 0) parent[find_root(parent, e)] = find_root(parent, open_edge_at_vertex[v]);
        open_edge_at_vertex[v] = e;
      }
  }
  std::map<int, int> chain_of_root;
  for (int e = 0; e < num_edges; ++e) {
    if (!topology.in_form[e] || (left[e] >= 0 && right[e] >= 0)) continue;
    const int root = find_root(parent, e);
    if (!chain_of_root.count(root)) {
      chain_of_root[root] = topology.num_chains++;
      topology.chain_edges.emplace_back();
    }
    topology.chain_of_edge[e] = chain_of_root[root];
    topology.chain_edges[chain_of_root[root]].push_back(e);
  }
  for (int e = 0; e < num_edges; ++e) {
    if (!topology.in_form[e]) continue;
    const int chain_vertex = topology.chain_of_edge[e] >= 0 ? topology.num_faces + topology.chain_of_edge[e] : -1;
    topology.dual_edges(e, 0) = left[e] >= 0 ? left[e] : chain_vertex;
    topology.dual_edges(e, 1) = right[e] >= 0 ? right[e] : chain_vertex;
  }
  // Components of the dual graph.
  const int num_dual = topology.num_dual_vertices();
  std::vector<int> dual_parent(static_cast<size_t>(num_dual));
  std::iota(dual_parent.begin(), dual_parent.end(), 0);
  for (int e = 0; e < num_edges; ++e)
    if (topology.in_form[e])
      dual_parent[find_root(dual_parent, topology.dual_edges(e, 0))] = find_root(dual_parent, topology.dual_edges(e, 1));
  std::map<int, int> component_of_root;
  topology.dual_component.assign(static_cast<size_t>(num_dual), -1);
  for (int d = 0; d < num_dual; ++d) {
    const int root = find_root(dual_parent, d);
    if (!component_of_root.count(root)) {
      component_of_root[root] = static_cast<int>(topology.component_anchor.size());
      topology.component_anchor.push_back(d);
    }
    topology.dual_component[d] = component_of_root[root];
  }
  return topology;
}

Eigen::MatrixX2d initial_force_diagram(const ForceDiagramTopology& topology, const Eigen::MatrixX2d& plan,
                                       const std::vector<std::vector<int>>& faces, const Eigen::MatrixX2i& edges) {
  Eigen::MatrixX2d centres = Eigen::MatrixX2d::Zero(topology.num_dual_vertices(), 2);
  for (int f = 0; f < topology.num_faces; ++f) {
    for (int v : faces[f]) centres.row(f) += plan.row(v);
    centres.row(f) /= static_cast<double>(faces[f].size());
  }
  for (int c = 0; c < topology.num_chains; ++c) {
    Eigen::RowVector2d sum = Eigen::RowVector2d::Zero();
    for (int e : topology.chain_edges[c]) {
      const int face = topology.dual_edges(e, 0) < topology.num_faces ? topology.dual_edges(e, 0) : topology.dual_edges(e, 1);
      const Eigen::RowVector2d midpoint = 0.5 * (plan.row(edges(e, 0)) + plan.row(edges(e, 1)));
      sum += 2 * midpoint - centres.row(face);
    }
    centres.row(topology.num_faces + c) = sum / static_cast<double>(topology.chain_edges[c].size());
  }
  Eigen::MatrixX2d rotated(centres.rows(), 2);
  rotated.col(0) = -centres.col(1);
  rotated.col(1) = centres.col(0);
  return rotated;
}

double reciprocal_max_angle_deg(const ForceDiagramTopology& topology, const Eigen::MatrixX2d& plan,
                                const Eigen::MatrixX2d& dual, const Eigen::MatrixX2i& edges) {
  double longest = 0;
  for (Eigen::Index e = 0; e < edges.rows(); ++e)
    if (topology.in_form[e])
      longest = std::max(longest, (dual.row(topology.dual_edges(e, 1)) - dual.row(topology.dual_edges(e, 0))).norm());
  double worst = 0;
  for (Eigen::Index e = 0; e < edges.rows(); ++e) {
    if (!topology.in_form[e]) continue;
    const Eigen::Vector2d form = (plan.row(edges(e, 1)) - plan.row(edges(e, 0))).transpose();
    const Eigen::Vector2d force = (dual.row(topology.dual_edges(e, 1)) - dual.row(topology.dual_edges(e, 0))).transpose();
    if (force.norm() <= 1e-8 * longest) continue;
    const double angle = std::atan2(std::abs(form.x() * force.y() - form.y() * force.x()), form.dot(force));
    worst = std::max(worst, angle * 180 / M_PI);
  }
  return worst;
}

Eigen::VectorXd reciprocal_force_densities(const ForceDiagramTopology& topology, const Eigen::MatrixX2d& plan,
                                           const Eigen::MatrixX2d& dual, const Eigen::MatrixX2i& edges) {
  Eigen::VectorXd densities = Eigen::VectorXd::Zero(edges.rows());
  for (Eigen::Index e = 0; e < edges.rows(); ++e) {
    if (!topology.in_form[e]) continue;
    const Eigen::RowVector2d form = plan.row(edges(e, 1)) - plan.row(edges(e, 0));
    const Eigen::RowVector2d force = dual.row(topology.dual_edges(e, 1)) - dual.row(topology.dual_edges(e, 0));
    densities(e) = force.dot(form) / form.squaredNorm();
  }
  return densities;
}

nlohmann::json force_diagram_to_json(const ForceDiagramTopology& topology, const Eigen::MatrixX2d& dual) {
  nlohmann::json vertices = nlohmann::json::array(), edges = nlohmann::json::array();
  for (Eigen::Index d = 0; d < dual.rows(); ++d) vertices.push_back({dual(d, 0), dual(d, 1)});
  for (Eigen::Index e = 0; e < topology.dual_edges.rows(); ++e)
    edges.push_back({topology.dual_edges(e, 0), topology.dual_edges(e, 1)});
  return {{"vertices", vertices}, {"edges", edges}};
}

}  // namespace voussoir
