#include "core/plan_loops.h"

#include <algorithm>
#include <cmath>

#include "core/input_error.h"

namespace voussoir {
namespace {

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
  return (p - o).x() * (q - o).y() - (p - o).y() * (q - o).x();
}

// Does segment ab properly cross or touch segment cd (shared end points of
// neighbouring segments excepted by the caller)?
bool segments_meet(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                   const Eigen::Vector2d& d) {
  const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  auto on_segment = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r) {
    return r.x() >= std::min(p.x(), q.x()) && r.x() <= std::max(p.x(), q.x()) && r.y() >= std::min(p.y(), q.y()) &&
           r.y() <= std::max(p.y(), q.y());
  };
  return (d1 == 0 && on_segment(c, d, a)) || (d2 == 0 && on_segment(c, d, b)) || (d3 == 0 && on_segment(a, b, c)) ||
         (d4 == 0 && on_segment(a, b, d));
}

// Twice the signed area, against the square of the loop's box: zero (up to
// round-off) for collinear points.
bool has_area(const std::vector<Eigen::Vector2d>& loop) {
  double twice_area = 0;
  Eigen::Vector2d low = loop[0], high = loop[0];
  for (size_t i = 0; i < loop.size(); ++i) {
    twice_area += cross(Eigen::Vector2d::Zero(), loop[i], loop[(i + 1) % loop.size()]);
    low = low.cwiseMin(loop[i]);
    high = high.cwiseMax(loop[i]);
  }
  return std::abs(twice_area) > 1e-12 * (high - low).squaredNorm();
}

}  // namespace

bool polygon_contains(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p) {
  bool inside = false;
  for (size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      inside = !inside;
  }
  return inside;
}

void check_plan_loops(const std::vector<std::vector<Eigen::Vector2d>>& loops, const std::vector<std::string>& names,
                      bool has_outer, const std::string& source) {
  auto fail = [&](const std::string& element, const std::string& problem, const std::string& fix) {
    throw InputError(source, element, problem, fix);
  };
  for (size_t l = 0; l < loops.size(); ++l)
    if (loops[l].size() < 3) fail(names[l], "has fewer than 3 points", "give a polygon of at least 3 points");
  // Segments of every loop against every other (n^2: domains have hundreds of points, not millions).
  for (size_t l = 0; l < loops.size(); ++l)
    for (size_t m = l; m < loops.size(); ++m) {
      const auto& p = loops[l];
      const auto& q = loops[m];
      for (size_t i = 0; i < p.size(); ++i)
        for (size_t j = (l == m ? i + 1 : 0); j < q.size(); ++j) {
          const size_t ni = (i + 1) % p.size(), nj = (j + 1) % q.size();
          if (l == m && (j == ni || nj == i)) continue;  // neighbours share a corner
          if (segments_meet(p[i], p[ni], q[j], q[nj]))
            fail(l == m ? names[l] : names[l] + " and " + names[m],
                 "segment " + std::to_string(i) + " meets segment " + std::to_string(j) +
                     (l == m ? " of the same loop (the polygon crosses itself)" : " (the loops cross or touch)"),
                 "make every loop a simple polygon and keep the holes apart, inside the outer loop");
        }
    }
  // A simple polygon without area has collinear points (neighbouring segments overlap, which the test above skips).
  for (size_t l = 0; l < loops.size(); ++l)
    if (!has_area(loops[l]))
      fail(names[l], "has no area (its points are collinear)", "give a polygon that encloses an area");
  const size_t first_hole = has_outer ? 1 : 0;
  for (size_t h = first_hole; h < loops.size(); ++h) {
    if (has_outer && !polygon_contains(loops[0], loops[h][0]))
      fail(names[h], "lies outside " + names[0], "move the hole inside the domain or remove it");
    for (size_t g = first_hole; g < loops.size(); ++g)
      if (g != h && polygon_contains(loops[g], loops[h][0])) fail(names[h], "lies inside " + names[g], "remove the nested hole");
  }
}

}  // namespace voussoir
