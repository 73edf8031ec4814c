#pragma once
// A planar straight-line graph in plan: the working form of Gamma_+ between
// the arrangement of lines and the final polygon mesh (Panozzo Sec. 4.2).

#include <Eigen/Core>
#include <array>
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
  std::vector<std::vector<int>> star(g.points.size());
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

}  // namespace voussoir
