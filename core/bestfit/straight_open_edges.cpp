#include "core/bestfit/straight_open_edges.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace voussoir {

std::vector<StraightOpenEdge> straight_loaded_open_edges(const ForceDiagramTopology& topology,
                                                         const Eigen::MatrixX2d& plan, const Eigen::VectorXd& heights,
                                                         const Eigen::MatrixX2i& edges,
                                                         const std::vector<bool>& supported,
                                                         double relative_tolerance) {
  const int num_vertices = static_cast<int>(plan.rows());
  std::vector<std::vector<int>> neighbours(static_cast<size_t>(num_vertices));
  for (Eigen::Index e = 0; e < edges.rows(); ++e) {
    neighbours[edges(e, 0)].push_back(edges(e, 1));
    neighbours[edges(e, 1)].push_back(edges(e, 0));
  }
  std::vector<StraightOpenEdge> found;
  for (int chain = 0; chain < static_cast<int>(topology.chain_edges.size()); ++chain) {
    // Chain neighbours of every vertex of the chain.
    std::map<int, std::vector<int>> along;
    for (int e : topology.chain_edges[chain]) {
      along[edges(e, 0)].push_back(edges(e, 1));
      along[edges(e, 1)].push_back(edges(e, 0));
    }
    // Walk the chain from an end (a vertex with one chain edge), or anywhere on a loop.
    int start = along.begin()->first;
    for (const auto& [v, next] : along)
      if (next.size() == 1) start = v;
    std::vector<int> order{start};
    for (int previous = -1, current = start;;) {
      const auto& next = along[current];
      int step = -1;
      for (int candidate : next)
        if (candidate != previous) step = candidate;
      if (step < 0 || step == start || order.size() > along.size()) break;
      order.push_back(step);
      previous = current, current = step;
    }
    StraightOpenEdge entry;
    entry.chain = chain;
    for (int i : order) {
      const auto& chain_neighbours = along[i];
      if (supported[i] || chain_neighbours.size() != 2) continue;
      const int a = chain_neighbours[0], b = chain_neighbours[1];
      const Eigen::Vector2d xa = plan.row(a), xb = plan.row(b), xi = plan.row(i);
      const Eigen::Vector2d ab = xb - xa;
      const double length2 = ab.squaredNorm();
      if (!(length2 > 0)) continue;
      auto cross = [&](const Eigen::Vector2d& p) { return ab.x() * (p.y() - xa.y()) - ab.y() * (p.x() - xa.x()); };
      if (std::abs(cross(xi)) > relative_tolerance * length2) continue;  // curved in plan: other edges can help
      // Every other neighbour strictly on one side, so no other edge can carry force.
      int positive = 0, negative = 0;
      for (int j : neighbours[i]) {
        if (j == a || j == b) continue;
        const double side = cross(plan.row(j).transpose());
        if (side > relative_tolerance * length2) ++positive;
        else if (side < -relative_tolerance * length2) ++negative;
        else ++positive, ++negative;  // on the line: no conclusion
      }
      if (positive > 0 && negative > 0) continue;
      const double t = std::clamp((xi - xa).dot(ab) / length2, 0.0, 1.0);
      const double chord = (1 - t) * heights(a) + t * heights(b);
      const double rise = heights(i) - chord;
      if (rise > relative_tolerance * std::sqrt(length2)) continue;  // an arch: it can stand
      entry.vertices.push_back(i);
      entry.largest_sag = std::max(entry.largest_sag, -rise);
    }
    if (entry.vertices.empty()) continue;
    entry.largest_sag = std::max(entry.largest_sag, 0.0);
    entry.first = entry.vertices.front();
    entry.last = entry.vertices.back();
    found.push_back(entry);
  }
  return found;
}

}  // namespace voussoir
