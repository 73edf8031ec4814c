#include "core/remeshing/segment_crossings.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <numeric>

namespace voussoir {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_2;

Point point(const Eigen::Vector2d& p) { return Point(p.x(), p.y()); }

// Segments (a, b) and (a, c) share the end a: they offend when they overlap.
bool overlap_from_shared_end(const Point& a, const Point& b, const Point& c) {
  if (CGAL::orientation(a, b, c) != CGAL::COLLINEAR) return false;
  return CGAL::collinear_are_ordered_along_line(a, b, c) || CGAL::collinear_are_ordered_along_line(a, c, b);
}

bool offend(const std::vector<Eigen::Vector2d>& points, const std::array<int, 2>& s, const std::array<int, 2>& t) {
  const int shared = (s[0] == t[0]) + (s[0] == t[1]) + (s[1] == t[0]) + (s[1] == t[1]);
  if (shared >= 2) return true;  // repeated edge (or a loop)
  const Point a = point(points[s[0]]), b = point(points[s[1]]), c = point(points[t[0]]), d = point(points[t[1]]);
  if (shared == 1) {
    if (s[0] == t[0]) return overlap_from_shared_end(a, b, d);
    if (s[0] == t[1]) return overlap_from_shared_end(a, b, c);
    if (s[1] == t[0]) return overlap_from_shared_end(b, a, d);
    return overlap_from_shared_end(b, a, c);
  }
  return CGAL::do_intersect(Kernel::Segment_2(a, b), Kernel::Segment_2(c, d));
}

}  // namespace

std::vector<std::array<int, 2>> crossing_edge_pairs(const std::vector<Eigen::Vector2d>& points,
                                                    const std::vector<std::array<int, 2>>& edges,
                                                    const std::vector<int>& only) {
  std::vector<char> marked(edges.size(), only.empty() ? 1 : 0);
  for (int e : only) marked[e] = 1;
  std::vector<double> lo(edges.size()), hi(edges.size());
  for (size_t e = 0; e < edges.size(); ++e) {
    lo[e] = std::min(points[edges[e][0]].x(), points[edges[e][1]].x());
    hi[e] = std::max(points[edges[e][0]].x(), points[edges[e][1]].x());
  }
  std::vector<int> order(edges.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return lo[a] < lo[b]; });
  std::vector<std::array<int, 2>> pairs;
  for (size_t e = 0; e < edges.size(); ++e)
    if (marked[e] && points[edges[e][0]] == points[edges[e][1]]) pairs.push_back({int(e), int(e)});
  for (size_t i = 0; i < order.size(); ++i) {
    const int s = order[i];
    const double s_lo = std::min(points[edges[s][0]].y(), points[edges[s][1]].y());
    const double s_hi = std::max(points[edges[s][0]].y(), points[edges[s][1]].y());
    for (size_t j = i + 1; j < order.size() && lo[order[j]] <= hi[s]; ++j) {
      const int t = order[j];
      if (!marked[s] && !marked[t]) continue;
      const double t_lo = std::min(points[edges[t][0]].y(), points[edges[t][1]].y());
      const double t_hi = std::max(points[edges[t][0]].y(), points[edges[t][1]].y());
      if (t_lo > s_hi || t_hi < s_lo) continue;
      if (offend(points, edges[s], edges[t])) pairs.push_back({s, t});
    }
  }
  return pairs;
}

// The pairs crossing_edge_pairs would test with `affected` marked are those
// of an affected edge and another alive edge whose closed bounding boxes
// overlap: tested here directly, without copying and sorting every alive
// edge per call (one call per tried merge, collapse and retraction). No
// affected edge: every pair, as crossing_edge_pairs with none marked.
bool alive_edges_planar(const std::vector<Eigen::Vector2d>& points, const std::vector<std::array<int, 2>>& edges,
                        const std::vector<char>& alive, const std::vector<int>& affected) {
  auto box = [&](int e, double& x_lo, double& x_hi, double& y_lo, double& y_hi) {
    const Eigen::Vector2d& a = points[edges[e][0]];
    const Eigen::Vector2d& b = points[edges[e][1]];
    x_lo = std::min(a.x(), b.x()), x_hi = std::max(a.x(), b.x());
    y_lo = std::min(a.y(), b.y()), y_hi = std::max(a.y(), b.y());
  };
  if (affected.empty()) {  // crossing_edge_pairs marks every edge then: the whole graph is checked
    std::vector<std::array<int, 2>> kept;
    for (size_t e = 0; e < edges.size(); ++e)
      if (alive[e]) kept.push_back(edges[e]);
    return crossing_edge_pairs(points, kept).empty();
  }
  for (int s : affected) {
    if (!alive[s]) continue;  // a removed edge crosses nothing
    if (points[edges[s][0]] == points[edges[s][1]]) return false;
    double sx_lo, sx_hi, sy_lo, sy_hi;
    box(s, sx_lo, sx_hi, sy_lo, sy_hi);
    for (size_t t = 0; t < edges.size(); ++t) {
      if (!alive[t] || static_cast<int>(t) == s) continue;
      double tx_lo, tx_hi, ty_lo, ty_hi;
      box(static_cast<int>(t), tx_lo, tx_hi, ty_lo, ty_hi);
      if (tx_lo > sx_hi || tx_hi < sx_lo || ty_lo > sy_hi || ty_hi < sy_lo) continue;
      if (offend(points, edges[s], edges[t])) return false;
    }
  }
  return true;
}

}  // namespace voussoir
