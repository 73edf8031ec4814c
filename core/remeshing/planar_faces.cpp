#include "core/remeshing/planar_faces.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <limits>
#include <numeric>

namespace voussoir {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

// Upper half-plane (angle in [0, pi)) or lower, exactly.
bool upper_half(const Eigen::Vector2d& centre, const Eigen::Vector2d& p) {
  return p.y() > centre.y() || (p.y() == centre.y() && p.x() > centre.x());
}

// Outgoing half-edges around each vertex, counter-clockwise from +x.
std::vector<std::vector<int>> sorted_stars(const PlanGraph& g) {
  std::vector<int> degree(g.points.size(), 0);  // one allocation per list
  for (const auto& edge : g.edges) ++degree[edge[0]], ++degree[edge[1]];
  std::vector<std::vector<int>> star(g.points.size());
  for (size_t v = 0; v < star.size(); ++v) star[v].reserve(degree[v]);
  for (size_t e = 0; e < g.edges.size(); ++e) {
    star[g.edges[e][0]].push_back(static_cast<int>(2 * e));
    star[g.edges[e][1]].push_back(static_cast<int>(2 * e + 1));
  }
  auto head = [&](int h) { return g.edges[h / 2][1 - h % 2]; };
  for (size_t v = 0; v < star.size(); ++v) {
    const Eigen::Vector2d& c = g.points[v];
    const Kernel::Point_2 pc(c.x(), c.y());
    std::sort(star[v].begin(), star[v].end(), [&](int a, int b) {
      const Eigen::Vector2d& pa = g.points[head(a)];
      const Eigen::Vector2d& pb = g.points[head(b)];
      const bool ua = upper_half(c, pa), ub = upper_half(c, pb);
      if (ua != ub) return ua;
      return CGAL::orientation(pc, Kernel::Point_2(pa.x(), pa.y()), Kernel::Point_2(pb.x(), pb.y())) ==
             CGAL::LEFT_TURN;
    });
  }
  return star;
}

int count_components(const PlanGraph& g) {
  std::vector<int> parent(g.points.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  std::vector<char> used(g.points.size(), 0);
  for (const auto& e : g.edges) {
    parent[find(e[0])] = find(e[1]);
    used[e[0]] = used[e[1]] = 1;
  }
  int count = 0;
  for (size_t v = 0; v < parent.size(); ++v) count += used[v] && find(static_cast<int>(v)) == static_cast<int>(v);
  return count;
}

}  // namespace

double polygon_area(const std::vector<Eigen::Vector2d>& points, const std::vector<int>& polygon) {
  double twice = 0;
  for (size_t k = 0; k < polygon.size(); ++k) {
    const Eigen::Vector2d& a = points[polygon[k]];
    const Eigen::Vector2d& b = points[polygon[(k + 1) % polygon.size()]];
    twice += (a.x() - b.x()) * (a.y() + b.y());
  }
  return 0.5 * twice;
}

PlanarFaces trace_planar_faces(const PlanGraph& g) {
  const auto star = sorted_stars(g);
  const size_t halfedges = 2 * g.edges.size();
  std::vector<int> position(halfedges);  // index of each half-edge in its tail's star
  for (const auto& s : star)
    for (size_t k = 0; k < s.size(); ++k) position[s[k]] = static_cast<int>(k);
  auto tail = [&](int h) { return g.edges[h / 2][h % 2]; };
  auto exterior_side = [&](int h) {
    const int side = g.edge_side[h / 2];
    return h % 2 == 0 ? side < 0 : side > 0;
  };
  PlanarFaces out;
  out.components = count_components(g);
  out.smallest_area = std::numeric_limits<double>::infinity();
  std::vector<char> seen(halfedges, 0);
  std::vector<int> sorted;  // each face's vertices, sorted (one buffer for all)
  for (size_t start = 0; start < halfedges; ++start) {
    if (seen[start]) continue;
    std::vector<int> cycle;
    bool outside = false;
    for (int h = static_cast<int>(start); !seen[h];) {
      seen[h] = 1;
      cycle.push_back(tail(h));
      outside = outside || exterior_side(h);
      const auto& s = star[tail(h ^ 1)];  // star of the head
      h = s[(position[h ^ 1] + s.size() - 1) % s.size()];
    }
    if (outside) {
      out.exterior.push_back(std::move(cycle));
      continue;
    }
    const double area = polygon_area(g.points, cycle);
    sorted.assign(cycle.begin(), cycle.end());
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) ++out.nonsimple_faces;
    if (!(area > 0)) ++out.nonpositive_faces;
    out.smallest_area = std::min(out.smallest_area, area);
    out.faces.push_back(std::move(cycle));
  }
  if (out.faces.empty()) out.smallest_area = 0;
  return out;
}

}  // namespace voussoir
