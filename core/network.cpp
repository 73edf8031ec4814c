#include "core/network.h"

#include <algorithm>
#include <numeric>
#include <unordered_set>

namespace voussoir {

Eigen::MatrixX2i edges_from_faces(const std::vector<std::vector<int>>& faces) {
  std::unordered_set<long long> seen;
  std::vector<std::pair<int, int>> edges;
  for (const auto& face : faces) {
    const size_t n = face.size();
    for (size_t k = 0; k < n; ++k) {
      int a = face[k], b = face[(k + 1) % n];
      if (a == b) continue;
      if (a > b) std::swap(a, b);
      const long long key = (static_cast<long long>(a) << 32) | static_cast<unsigned>(b);
      if (seen.insert(key).second) edges.emplace_back(a, b);
    }
  }
  Eigen::MatrixX2i result(static_cast<Eigen::Index>(edges.size()), 2);
  for (size_t e = 0; e < edges.size(); ++e) {
    result(static_cast<Eigen::Index>(e), 0) = edges[e].first;
    result(static_cast<Eigen::Index>(e), 1) = edges[e].second;
  }
  return result;
}

namespace {
int find_root(std::vector<int>& parent, int v) {
  while (parent[v] != v) {
    parent[v] = parent[parent[v]];
    v = parent[v];
  }
  return v;
}
}  // namespace

std::vector<int> connected_components(int num_vertices, const Eigen::MatrixX2i& edges,
                                      const std::vector<bool>& edge_active) {
  std::vector<int> parent(static_cast<size_t>(num_vertices));
  std::iota(parent.begin(), parent.end(), 0);
  for (Eigen::Index e = 0; e < edges.rows(); ++e) {
    if (!edge_active.empty() && !edge_active[static_cast<size_t>(e)]) continue;
    const int a = find_root(parent, edges(e, 0)), b = find_root(parent, edges(e, 1));
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
  std::vector<int> component(static_cast<size_t>(num_vertices), -1);
  std::vector<int> id_of_root(static_cast<size_t>(num_vertices), -1);
  int count = 0;
  for (int v = 0; v < num_vertices; ++v) {
    const int root = find_root(parent, v);
    if (id_of_root[root] < 0) id_of_root[root] = count++;
    component[v] = id_of_root[root];
  }
  return component;
}

std::vector<int> isolated_vertices(int num_vertices, const Eigen::MatrixX2i& edges) {
  std::vector<bool> touched(static_cast<size_t>(num_vertices), false);
  for (Eigen::Index e = 0; e < edges.rows(); ++e) {
    touched[edges(e, 0)] = true;
    touched[edges(e, 1)] = true;
  }
  std::vector<int> isolated;
  for (int v = 0; v < num_vertices; ++v)
    if (!touched[v]) isolated.push_back(v);
  return isolated;
}

}  // namespace voussoir
