#include "core/blocks/staggered_pattern.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <set>
#include <string>

#include "core/input_error.h"

namespace voussoir {
namespace {

// The two entries of `edges` of lowest score (ties: lower edge index).
std::pair<int, int> two_lowest(std::vector<int> edges, const Eigen::VectorXd& scores) {
  std::sort(edges.begin(), edges.end(), [&](int a, int b) {
    return scores[a] != scores[b] ? scores[a] < scores[b] : a < b;
  });
  return {std::min(edges[0], edges[1]), std::max(edges[0], edges[1])};
}

std::vector<std::pair<int, int>> graph_of_lowest_scores(const QuadSurfaceMesh& mesh,
                                                        const QuadMeshConnectivity& connectivity,
                                                        const Eigen::VectorXd& scores) {
  std::set<std::pair<int, int>> edges;
  for (int f = 0; f < mesh.num_faces(); ++f) edges.insert(two_lowest(connectivity.face_edges[f], scores));
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    const auto& incident = connectivity.vertex_edges[v];
    if (incident.size() < 2) continue;
    const bool interior = std::none_of(incident.begin(), incident.end(),
                                       [&](int e) { return connectivity.is_boundary_edge(e); });
    if (interior) edges.insert(two_lowest(incident, scores));
  }
  return {edges.begin(), edges.end()};
}

// Vertices and edges of Q on the faces of a cell.
void cell_elements(const QuadSurfaceMesh& mesh, const QuadMeshConnectivity& connectivity,
                   const std::vector<int>& faces, std::set<int>& vertices, std::set<int>& edges) {
  for (int f : faces) {
    vertices.insert(mesh.faces[f].begin(), mesh.faces[f].end());
    edges.insert(connectivity.face_edges[f].begin(), connectivity.face_edges[f].end());
  }
}

// True when merging the cells on both sides of edge e gives one disc: they
// share edge e and nothing else (no other edge, no other vertex).
bool merge_keeps_disc(const QuadSurfaceMesh& mesh, const QuadMeshConnectivity& connectivity,
                      const std::vector<int>& a, const std::vector<int>& b) {
  std::set<int> va, ea, vb, eb;
  cell_elements(mesh, connectivity, a, va, ea);
  cell_elements(mesh, connectivity, b, vb, eb);
  int shared_vertices = 0, shared_edges = 0;
  for (int v : va) shared_vertices += static_cast<int>(vb.count(v));
  for (int e : ea) shared_edges += static_cast<int>(eb.count(e));
  return shared_vertices == 2 && shared_edges == 1;
}

}  // namespace

Eigen::VectorXd alignment_scores(const QuadSurfaceMesh& mesh, const QuadMeshConnectivity& connectivity,
                                 const Eigen::MatrixX3d& edge_field) {
  if (edge_field.rows() != connectivity.num_edges())
    throw InputError("orientation field", "F", "has " + std::to_string(edge_field.rows()) + " rows for " +
                                                   std::to_string(connectivity.num_edges()) + " edges of Q",
                     "give one unit direction per edge of Q");
  Eigen::VectorXd scores(connectivity.num_edges());
  for (int e = 0; e < connectivity.num_edges(); ++e) {
    const double length = edge_field.row(e).norm();
    if (!std::isfinite(length) || std::abs(length - 1) > 1e-6)
      throw InputError("orientation field", "F[" + std::to_string(e) + "]", "is not a unit vector",
                       "normalise the field directions");
    const Eigen::Vector3d vector =
        (mesh.points.row(connectivity.edges(e, 1)) - mesh.points.row(connectivity.edges(e, 0))).transpose();
    if (!(vector.norm() > 0))
      throw InputError("quad mesh", "edge (" + std::to_string(connectivity.edges(e, 0)) + ", " +
                                        std::to_string(connectivity.edges(e, 1)) + ")",
                       "has zero length", "merge its two vertices");
    const Eigen::Vector3d direction = vector.normalized();
    scores[e] = std::min(1.0, std::abs(direction.dot(edge_field.row(e).transpose())));
  }
  return scores;
}

StaggeredPatternResult staggered_pattern(const QuadSurfaceMesh& mesh, const QuadMeshConnectivity& connectivity,
                                         const Eigen::MatrixX3d& edge_field) {
  StaggeredPatternResult result;
  result.scores = alignment_scores(mesh, connectivity, edge_field);
  result.graph_edges = graph_of_lowest_scores(mesh, connectivity, result.scores);
  const int num_edges = connectivity.num_edges();
  std::vector<std::vector<int>> neighbours(num_edges);
  for (const auto& [a, b] : result.graph_edges) {
    neighbours[a].push_back(b);
    neighbours[b].push_back(a);
  }

  // BFS colouring; seeds are interior edges first, in index order.
  result.colours.assign(num_edges, -1);
  std::vector<int> order;
  for (int pass = 0; pass < 2; ++pass)
    for (int seed = 0; seed < num_edges; ++seed) {
      if (result.colours[seed] >= 0 || neighbours[seed].empty()) continue;
      if (pass == 0 && connectivity.is_boundary_edge(seed)) continue;
      result.colours[seed] = 0;
      std::deque<int> queue = {seed};
      while (!queue.empty()) {
        const int u = queue.front();
        queue.pop_front();
        order.push_back(u);
        for (int w : neighbours[u])
          if (result.colours[w] < 0) {
            result.colours[w] = 1 - result.colours[u];
            queue.push_back(w);
          }
      }
    }
  for (const auto& [a, b] : result.graph_edges) result.conflicts += result.colours[a] == result.colours[b];

  // Remove colour-0 interior edges in BFS order, keeping cells discs.
  std::vector<bool> removed(num_edges, false);
  std::vector<int> face_cell(mesh.num_faces());
  std::vector<std::vector<int>> cells(mesh.num_faces());
  for (int f = 0; f < mesh.num_faces(); ++f) face_cell[f] = f, cells[f] = {f};
  for (int e : order) {
    if (result.colours[e] != 0 || connectivity.is_boundary_edge(e)) continue;
    if (std::any_of(neighbours[e].begin(), neighbours[e].end(), [&](int w) { return removed[w]; })) {
      ++result.kept_for_conflict;
      continue;
    }
    const int a = face_cell[connectivity.edge_faces[e][0]], b = face_cell[connectivity.edge_faces[e][1]];
    if (a == b || !merge_keeps_disc(mesh, connectivity, cells[a], cells[b])) {
      ++result.kept_for_shape;
      continue;
    }
    removed[e] = true;
    ++result.removed_edges;
    for (int f : cells[b]) face_cell[f] = a;
    cells[a].insert(cells[a].end(), cells[b].begin(), cells[b].end());
    cells[b].clear();
  }
  result.pattern = pattern_from_removed_edges(mesh, connectivity, removed);
  return result;
}

}  // namespace voussoir
