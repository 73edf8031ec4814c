#include "core/remeshing/vertex_merging.h"

#include "core/remeshing/segment_crossings.h"

#include <algorithm>

namespace voussoir {

namespace {

class Merger {
 public:
  explicit Merger(PlanGraph& g) : g_(g), alive_(g.edges.size(), 1), star_(incident_edges(g)), chains_(vertex_chains(g)) {}

  // Merges the ends of edge e if allowed and planar; true if merged.
  bool try_merge(int e, double distance) {
    if (!alive_[e]) return false;
    const int u = g_.edges[e][0], v = g_.edges[e][1];
    if (u == v || (g_.points[u] - g_.points[v]).norm() >= distance) return false;
    int keep, gone;
    Eigen::Vector2d position;
    if (!merge_ends(g_, chains_, u, v, keep, gone, position)) return false;
    // Apply, remembering how to undo.
    const Eigen::Vector2d old_position = g_.points[keep];
    const std::vector<int> old_star_keep = star_[keep];
    std::vector<std::pair<int, int>> renamed;  // (edge, end slot)
    std::vector<int> killed = {e};
    alive_[e] = 0;
    g_.points[keep] = position;
    for (int f : star_[gone]) {
      if (!alive_[f]) continue;
      const int slot = g_.edges[f][0] == gone ? 0 : 1;
      g_.edges[f][slot] = keep;
      renamed.emplace_back(f, slot);
      star_[keep].push_back(f);
    }
    kill_repeated_edges(g_, keep, star_[keep], alive_, killed);
    std::vector<int> affected;
    for (int f : star_[keep])
      if (alive_[f]) affected.push_back(f);
    if (!planar(affected)) {
      for (int f : killed) alive_[f] = 1;
      for (const auto& r : renamed) g_.edges[r.first][r.second] = gone;
      g_.points[keep] = old_position;
      star_[keep] = old_star_keep;
      return false;
    }
    return true;
  }

  void finish() {
    g_ = with_alive_edges(g_, alive_);
  }

 private:
  bool planar(const std::vector<int>& affected) const {
    return alive_edges_planar(g_.points, g_.edges, alive_, affected);
  }

  PlanGraph& g_;
  std::vector<char> alive_;
  std::vector<std::vector<int>> star_, chains_;
};

}  // namespace

int merge_close_vertices(PlanGraph& graph, double distance) {
  std::vector<int> order;
  std::vector<double> length(graph.edges.size());
  for (size_t e = 0; e < graph.edges.size(); ++e) {
    length[e] = (graph.points[graph.edges[e][0]] - graph.points[graph.edges[e][1]]).norm();
    if (length[e] < distance) order.push_back(static_cast<int>(e));
  }
  std::sort(order.begin(), order.end(), [&](int a, int b) { return length[a] < length[b]; });
  Merger merger(graph);
  int merges = 0;
  for (int e : order) merges += merger.try_merge(e, distance);
  merger.finish();
  return merges;
}

}  // namespace voussoir
