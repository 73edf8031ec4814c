#pragma once
// A planar straight-line graph in plan: the working form of Gamma_+ between
// the arrangement of lines and the final polygon mesh (Panozzo Sec. 4.2).

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <utility>
#include <vector>

namespace voussoir {

struct PlanGraph {
  std::vector<Eigen::Vector2d> points;      // #V plan positions
  std::vector<std::array<int, 2>> edges;    // #E vertex pairs
  std::vector<int> edge_chain;              // #E: the constraint chain an edge lies on, -1 off chains
  std::vector<int> edge_side;               // #E: +1 domain left of edges[e][0] -> [1], -1 right, 0 both
  std::vector<char> corner;                 // #V: chain end or sharp chain turn, never moved or merged
};

// The edges at each vertex: #V lists of edge indices.
inline std::vector<std::vector<int>> incident_edges(const PlanGraph& g) {
  // Degrees first: one allocation per list (the clean-up steps make the
  // stars many times per pass).
  std::vector<int> degree(g.points.size(), 0);
  for (const auto& edge : g.edges) ++degree[edge[0]], ++degree[edge[1]];
  std::vector<std::vector<int>> star(g.points.size());
  for (size_t v = 0; v < star.size(); ++v) star[v].reserve(degree[v]);
  for (size_t e = 0; e < g.edges.size(); ++e) {
    star[g.edges[e][0]].push_back(static_cast<int>(e));
    star[g.edges[e][1]].push_back(static_cast<int>(e));
  }
  return star;
}

// The graph with only the edges where alive[e] is set (every vertex kept).
inline PlanGraph with_alive_edges(const PlanGraph& g, const std::vector<char>& alive) {
  PlanGraph out;
  out.points = g.points;
  out.corner = g.corner;
  for (size_t e = 0; e < g.edges.size(); ++e)
    if (alive[e]) {
      out.edges.push_back(g.edges[e]);
      out.edge_chain.push_back(g.edge_chain[e]);
      out.edge_side.push_back(g.edge_side[e]);
    }
  return out;
}

// Per vertex, the chains of its edges (sorted, each once).
inline std::vector<std::vector<int>> vertex_chains(const PlanGraph& g) {
  std::vector<std::vector<int>> chains(g.points.size());
  for (size_t e = 0; e < g.edges.size(); ++e)
    if (g.edge_chain[e] >= 0)
      for (int v : g.edges[e]) chains[v].push_back(g.edge_chain[e]);
  for (auto& c : chains) {
    std::sort(c.begin(), c.end());
    c.erase(std::unique(c.begin(), c.end()), c.end());
  }
  return chains;
}

// Which end of (u, v) stays when they merge (Gamma_+ clean-up): a free
// vertex moves onto a chain vertex, two chain vertices merge only when one
// lies on every chain of the other, corners never go; two free vertices
// meet halfway (`position`). False when neither may go.
inline bool merge_ends(const PlanGraph& g, const std::vector<std::vector<int>>& chains, int u, int v, int& keep,
                       int& gone, Eigen::Vector2d& position) {
  const bool u_covers = std::includes(chains[u].begin(), chains[u].end(), chains[v].begin(), chains[v].end());
  const bool v_covers = std::includes(chains[v].begin(), chains[v].end(), chains[u].begin(), chains[u].end());
  if (u_covers && !g.corner[v]) keep = u, gone = v;
  else if (v_covers && !g.corner[u]) keep = v, gone = u;
  else return false;
  position = chains[keep].empty() && !g.corner[keep] ? Eigen::Vector2d(0.5 * (g.points[u] + g.points[v])) : g.points[keep];
  return true;
}

// After vertices were merged into v: of v's alive edges (its star) that
// became loops or repeat another, all but one of each repeat (a chain edge
// if any) are marked dead and appended to `killed`.
inline void kill_repeated_edges(const PlanGraph& g, int v, const std::vector<int>& star, std::vector<char>& alive,
                                std::vector<int>& killed) {
  std::vector<std::pair<int, int>> ends;  // (other end, edge)
  for (int f : star) {
    if (alive[f] && g.edges[f][0] == g.edges[f][1]) {  // the merged edge's twin: a loop
      alive[f] = 0;
      killed.push_back(f);
    }
    if (alive[f]) ends.emplace_back(g.edges[f][0] == v ? g.edges[f][1] : g.edges[f][0], f);
  }
  std::sort(ends.begin(), ends.end(), [&](const auto& a, const auto& b) {
    if (a.first != b.first) return a.first < b.first;
    return g.edge_chain[a.second] > g.edge_chain[b.second];
  });
  for (size_t k = 1; k < ends.size(); ++k)
    if (ends[k].first == ends[k - 1].first && alive[ends[k].second]) {
      alive[ends[k].second] = 0;
      killed.push_back(ends[k].second);
    }
}

}  // namespace voussoir
