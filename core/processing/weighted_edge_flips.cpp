#include "core/processing/weighted_edge_flips.h"

#include <algorithm>
#include <cmath>

namespace voussoir {
namespace {

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

double orientation(const Eigen::MatrixX2d& V, int a, int b, int c) {
  const Eigen::Vector2d u = V.row(b) - V.row(a), v = V.row(c) - V.row(a);
  return cross2(u, v);
}

// Local regularity of edge a-b between CCW (a, b, c) and (b, a, d): the lifted
// point of d (z = |p|^2 - w) must not lie below the plane of the lifted a, b, c,
// i.e. the power in-circle determinant is <= 0. Same sign as the Hodge star of
// Eq. 4/5, far cheaper; tolerance relative to the quadrilateral's size^4.
// lifted: (x, y, |p|^2 - w) per vertex, contiguous (built once per call).
bool non_regular(const std::vector<double>& lifted, int a, int b, int c, int d, double tolerance) {
  const double* p_a = &lifted[3 * static_cast<size_t>(a)];
  const double* p_b = &lifted[3 * static_cast<size_t>(b)];
  const double* p_c = &lifted[3 * static_cast<size_t>(c)];
  const double* p_d = &lifted[3 * static_cast<size_t>(d)];
  const double ux = p_a[0] - p_d[0], uy = p_a[1] - p_d[1], lu = p_a[2] - p_d[2];
  const double vx = p_b[0] - p_d[0], vy = p_b[1] - p_d[1], lv = p_b[2] - p_d[2];
  const double tx = p_c[0] - p_d[0], ty = p_c[1] - p_d[1], lt = p_c[2] - p_d[2];
  const double det = ux * (vy * lt - lv * ty) - uy * (vx * lt - lv * tx) + lu * (vx * ty - vy * tx);
  const double size = std::max({ux * ux + uy * uy, vx * vx + vy * vy, tx * tx + ty * ty});
  return det > tolerance * size * size;
}

}  // namespace

WeightedEdgeFlipsResult flip_to_locally_regular(const Eigen::MatrixX2d& V, const Eigen::VectorXd& w,
                                                Eigen::MatrixX3i& F, double tolerance, int max_flips) {
  Eigen::MatrixX3i neighbor;
  return flip_to_locally_regular(V, w, F, neighbor, tolerance, max_flips);
}

WeightedEdgeFlipsResult flip_to_locally_regular(const Eigen::MatrixX2d& V, const Eigen::VectorXd& w,
                                                Eigen::MatrixX3i& F, Eigen::MatrixX3i& neighbor, double tolerance,
                                                int max_flips) {
  WeightedEdgeFlipsResult result;
  const int num_triangles = static_cast<int>(F.rows());
  const long long n = V.rows();
  // neighbor(f, c): the triangle across the edge opposite corner c, -1 on the
  // boundary; found through per-vertex lists of outgoing directed edges (unless
  // the caller passes the adjacency of F from an earlier call).
  if (neighbor.rows() != num_triangles) {
    neighbor = Eigen::MatrixX3i::Constant(num_triangles, 3, -1);
    std::vector<int> start(static_cast<size_t>(n) + 1, 0);
    for (int f = 0; f < num_triangles; ++f)
      for (int c = 0; c < 3; ++c) ++start[static_cast<size_t>(F(f, (c + 1) % 3)) + 1];
    for (long long v = 0; v < n; ++v) start[v + 1] += start[v];
    std::vector<int> fill(start.begin(), start.end() - 1), outgoing(static_cast<size_t>(num_triangles) * 3);
    for (int f = 0; f < num_triangles; ++f)
      for (int c = 0; c < 3; ++c) outgoing[static_cast<size_t>(fill[F(f, (c + 1) % 3)]++)] = f * 3 + c;
    for (int f = 0; f < num_triangles; ++f)
      for (int c = 0; c < 3; ++c) {
        const int a = F(f, (c + 1) % 3), b = F(f, (c + 2) % 3);
        // The twin b -> a starts at b.
        for (int k = start[b]; k < start[b + 1]; ++k) {
          const int g = outgoing[static_cast<size_t>(k)] / 3, d = outgoing[static_cast<size_t>(k)] % 3;
          if (F(g, (d + 2) % 3) == a) {
            neighbor(f, c) = g;
            break;
          }
        }
      }
  }
  if (max_flips < 0) max_flips = 50 * num_triangles + 1000;
  std::vector<double> lifted(3 * static_cast<size_t>(n));
  for (long long v = 0; v < n; ++v) {
    lifted[3 * v] = V(v, 0);
    lifted[3 * v + 1] = V(v, 1);
    lifted[3 * v + 2] = V.row(v).squaredNorm() - w(v);
  }
  auto corner_facing = [&](int g, int f) {
    for (int c = 0; c < 3; ++c)
      if (neighbor(g, c) == f) return c;
    return -1;
  };
  std::vector<int> stack(static_cast<size_t>(num_triangles));
  std::vector<char> queued(static_cast<size_t>(num_triangles), 1);
  // First visit: each interior edge from its lower-numbered triangle only;
  // a triangle pushed again after a flip checks all three.
  std::vector<char> full_check(static_cast<size_t>(num_triangles), 0);
  for (int f = 0; f < num_triangles; ++f) stack[f] = num_triangles - 1 - f;
  auto push = [&](int f) {
    if (f >= 0) full_check[f] = 1;
    if (f >= 0 && !queued[f]) {
      queued[f] = 1;
      stack.push_back(f);
    }
  };
  bool any_blocked = false;
  while (!stack.empty()) {
    const int f = stack.back();
    stack.pop_back();
    queued[f] = 0;
    for (int i = 0; i < 3; ++i) {
      const int g = neighbor(f, i);
      if (g < 0 || (!full_check[f] && g < f)) continue;
      const int c = F(f, i), a = F(f, (i + 1) % 3), b = F(f, (i + 2) % 3);
      const int j = corner_facing(g, f);
      const int d = F(g, j);
      if (!non_regular(lifted, a, b, c, d, tolerance)) continue;
      // Flip a-b to c-d when both new triangles are strictly CCW.
      const double scale = (V.row(a) - V.row(b)).squaredNorm();
      if (orientation(V, c, a, d) <= 1e-14 * scale || orientation(V, d, b, c) <= 1e-14 * scale) {
        any_blocked = true;  // re-checked at the end: a later flip may resolve it
        continue;
      }
      if (result.flips >= max_flips) return result;
      const int nf_a = neighbor(f, (i + 1) % 3), nf_b = neighbor(f, (i + 2) % 3);
      const int ng_b = neighbor(g, (j + 1) % 3), ng_a = neighbor(g, (j + 2) % 3);
      F.row(f) << c, a, d;
      neighbor.row(f) << ng_b, g, nf_b;
      F.row(g) << d, b, c;
      neighbor.row(g) << nf_a, f, ng_a;
      if (nf_a >= 0) neighbor(nf_a, corner_facing(nf_a, f)) = g;
      if (ng_b >= 0) neighbor(ng_b, corner_facing(ng_b, g)) = f;
      ++result.flips;
      push(f);
      push(g);
      push(nf_a);
      push(nf_b);
      push(ng_a);
      push(ng_b);
      break;  // f changed; it is queued again
    }
  }
  // Which negative edges remain (not flippable)? Every edge was examined and
  // every edge around a flip re-examined, so only a blocked one can be left.
  if (!any_blocked) {
    result.success = true;
    return result;
  }
  for (int f = 0; f < num_triangles; ++f)
    for (int i = 0; i < 3; ++i) {
      const int g = neighbor(f, i);
      if (g < f) continue;
      const int c = F(f, i), a = F(f, (i + 1) % 3), b = F(f, (i + 2) % 3);
      const int d = F(g, corner_facing(g, f));
      if (non_regular(lifted, a, b, c, d, tolerance)) result.blocked_edges.emplace_back(a, b);
    }
  result.success = result.blocked_edges.empty();
  return result;
}

}  // namespace voussoir
