#include "core/remeshing/plan_graph_cleanup.h"

#include "core/remeshing/segment_crossings.h"

#include <algorithm>
#include <numeric>

namespace voussoir {

namespace {

// Keeps the edges with keep[e] and the vertices they use.
void compact(PlanGraph& g, const std::vector<char>& keep) {
  PlanGraph out;
  std::vector<int> index(g.points.size(), -1);
  auto use = [&](int v) {
    if (index[v] < 0) {
      index[v] = static_cast<int>(out.points.size());
      out.points.push_back(g.points[v]);
      out.corner.push_back(g.corner[v]);
    }
    return index[v];
  };
  for (size_t e = 0; e < g.edges.size(); ++e) {
    if (!keep[e]) continue;
    out.edges.push_back({use(g.edges[e][0]), use(g.edges[e][1])});
    out.edge_chain.push_back(g.edge_chain[e]);
    out.edge_side.push_back(g.edge_side[e]);
  }
  g = std::move(out);
}

void drop_components_without_chains(const PlanGraph& g, std::vector<char>& keep) {
  std::vector<int> parent(g.points.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (size_t e = 0; e < g.edges.size(); ++e)
    if (keep[e]) parent[find(g.edges[e][0])] = find(g.edges[e][1]);
  std::vector<char> has_chain(g.points.size(), 0);
  bool any = false;
  for (size_t e = 0; e < g.edges.size(); ++e)
    if (keep[e] && g.edge_chain[e] >= 0) has_chain[find(g.edges[e][0])] = 1, any = true;
  if (!any) return;
  for (size_t e = 0; e < g.edges.size(); ++e)
    if (keep[e] && !has_chain[find(g.edges[e][0])]) keep[e] = 0;
}

}  // namespace

int remove_outside_edges(PlanGraph& g, const CrossFieldSampler& domain) {
  std::vector<char> keep(g.edges.size(), 1);
  int removed = 0;
  for (size_t e = 0; e < g.edges.size(); ++e) {
    if (g.edge_chain[e] >= 0) continue;
    const Eigen::Vector2d mid = 0.5 * (g.points[g.edges[e][0]] + g.points[g.edges[e][1]]);
    if (domain.locate(mid) < 0) keep[e] = 0, ++removed;
  }
  compact(g, keep);
  return removed;
}

int prune_dangling_edges(PlanGraph& g) {
  const auto star = incident_edges(g);
  std::vector<char> keep(g.edges.size(), 1);
  std::vector<int> degree(g.points.size()), queue;
  for (size_t v = 0; v < star.size(); ++v) {
    degree[v] = static_cast<int>(star[v].size());
    if (degree[v] == 1) queue.push_back(static_cast<int>(v));
  }
  while (!queue.empty()) {
    const int v = queue.back();
    queue.pop_back();
    for (int e : star[v]) {
      if (!keep[e] || g.edge_chain[e] >= 0) continue;
      keep[e] = 0;
      for (int w : g.edges[e])
        if (--degree[w] == 1) queue.push_back(w);
    }
  }
  drop_components_without_chains(g, keep);
  const int removed = static_cast<int>(std::count(keep.begin(), keep.end(), 0));
  compact(g, keep);
  return removed;
}

}  // namespace voussoir
