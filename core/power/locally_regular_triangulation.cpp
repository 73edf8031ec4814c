#include "core/power/locally_regular_triangulation.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <Eigen/Geometry>
#include <unordered_map>

namespace voussoir {
namespace {

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Triangles with halfedges: halfedge 3t + c runs from corner c to corner c + 1
// of triangle t; twin -1 on the boundary.
class FlipMesh {
 public:
  FlipMesh(const Eigen::MatrixX2d& V, const Eigen::VectorXd& w, const Eigen::MatrixX3i& F, double tolerance)
      : V_(V), w_(w), tolerance_(tolerance) {
    corners_.resize(static_cast<size_t>(F.rows()));
    for (Eigen::Index f = 0; f < F.rows(); ++f) corners_[f] = {F(f, 0), F(f, 1), F(f, 2)};
    alive_.assign(corners_.size(), 1);
    twin_.assign(3 * corners_.size(), -1);
    std::unordered_map<long long, int> halfedge_of;
    halfedge_of.reserve(3 * corners_.size());
    const long long n = V.rows();
    for (int h = 0; h < static_cast<int>(twin_.size()); ++h) halfedge_of.emplace(from(h) * n + to(h), h);
    for (int h = 0; h < static_cast<int>(twin_.size()); ++h) {
      const auto it = halfedge_of.find(static_cast<long long>(to(h)) * n + from(h));
      if (it != halfedge_of.end()) twin_[h] = it->second;
    }
    in_stack_.assign(twin_.size(), 0);
  }

  int from(int h) const { return corners_[h / 3][h % 3]; }
  int to(int h) const { return corners_[h / 3][(h % 3 + 1) % 3]; }
  int apex(int h) const { return corners_[h / 3][(h % 3 + 2) % 3]; }
  static int next(int h) { return 3 * (h / 3) + (h % 3 + 1) % 3; }
  static int previous(int h) { return 3 * (h / 3) + (h % 3 + 2) % 3; }
  Eigen::Vector2d point(int v) const { return V_.row(v).transpose(); }

  double orient(int a, int b, int c) const { return cross2(point(b) - point(a), point(c) - point(a)); }
  bool strictly_left(int a, int b, int c) const {
    const Eigen::Vector2d u = point(b) - point(a), v = point(c) - point(a);
    return cross2(u, v) > 1e-12 * u.norm() * v.norm();
  }

  // Power test of interior halfedge h = i->j: positive when the right apex l
  // lies below the plane of the lifted left triangle (i, j, k), i.e. the edge
  // is not locally regular (its Hodge star is negative).
  bool non_regular(int h) const {
    const int g = twin_[h];
    if (g < 0) return false;
    const int i = from(h), j = to(h), k = apex(h), l = apex(g);
    const Eigen::Vector2d p_l = point(l);
    auto row = [&](int a) {
      const Eigen::Vector2d d = point(a) - p_l;
      return Eigen::Vector3d(d.x(), d.y(), d.squaredNorm() - w_(a) + w_(l));
    };
    const Eigen::Vector3d r_i = row(i), r_j = row(j), r_k = row(k);
    const double determinant = r_i.dot(r_j.cross(r_k));
    return determinant > tolerance_ * r_i.norm() * r_j.norm() * r_k.norm();
  }

  // The quadrilateral i, l, j, k of interior halfedge h is strictly convex.
  bool convex_quad(int h) const {
    const int g = twin_[h];
    const int i = from(h), j = to(h), k = apex(h), l = apex(g);
    return strictly_left(k, l, j) && strictly_left(l, k, i);
  }

  void push(int h) {
    if (h < 0 || !alive_[h / 3] || twin_[h] < 0) return;
    if (twin_[h] < h) h = twin_[h];  // one entry per edge
    if (in_stack_[h]) return;
    in_stack_[h] = 1;
    stack_.push_back(h);
  }

  void link(int a, int b) {
    twin_[a] = b;
    if (b >= 0) twin_[b] = a;
  }

  // (i, j, k) + (j, i, l) -> (k, i, l) + (l, j, k).
  void flip(int h) {
    const int g = twin_[h];
    const int t1 = h / 3, t2 = g / 3;
    const int i = from(h), j = to(h), k = apex(h), l = apex(g);
    const int twin_jk = twin_[next(h)], twin_ki = twin_[previous(h)];
    const int twin_il = twin_[next(g)], twin_lj = twin_[previous(g)];
    corners_[t1] = {k, i, l};
    corners_[t2] = {l, j, k};
    link(3 * t1 + 0, twin_ki);
    link(3 * t1 + 1, twin_il);
    link(3 * t1 + 2, 3 * t2 + 2);
    link(3 * t2 + 0, twin_lj);
    link(3 * t2 + 1, twin_jk);
    for (int halfedge : {3 * t1 + 0, 3 * t1 + 1, 3 * t2 + 0, 3 * t2 + 1}) push(halfedge);
  }

  // Step 1. Returns false when the flip budget runs out.
  bool flip_all(long long max_flips, long long& flips) {
    while (!stack_.empty()) {
      const int h = stack_.back();
      stack_.pop_back();
      in_stack_[h] = 0;
      if (!alive_[h / 3] || twin_[h] < 0) continue;
      if (non_regular(h) && convex_quad(h)) {
        if (flips >= max_flips) return false;
        flip(h);
        ++flips;
      }
    }
    return true;
  }

  void push_all() {
    for (int h = 0; h < static_cast<int>(twin_.size()); ++h) push(h);
  }

  // Step 2: removes vertex v (interior) with its triangles and ear-clips the
  // hole. Returns false (changing nothing) when v is on the boundary or the
  // hole cannot be ear-clipped (overlapping link).
  bool remove_vertex(int v, int outgoing) {
    std::vector<int> fan, polygon, outer_twins;
    int h = outgoing;
    do {
      if (from(h) != v || fan.size() > corners_.size()) return false;
      fan.push_back(h / 3);
      polygon.push_back(to(h));
      outer_twins.push_back(twin_[next(h)]);  // across link edge to(h) -> apex(h)
      const int back = twin_[previous(h)];    // apex(h) -> v, its twin v -> apex(h)
      if (back < 0) return false;
      h = back;
    } while (h != outgoing);
    // Ear clipping on a copy first.
    std::vector<int> remaining(polygon.size());
    for (size_t m = 0; m < polygon.size(); ++m) remaining[m] = static_cast<int>(m);
    std::vector<std::array<int, 3>> ears;  // positions in polygon
    while (remaining.size() > 3) {
      bool clipped = false;
      for (size_t m = 0; m < remaining.size() && !clipped; ++m) {
        const int a = remaining[(m + remaining.size() - 1) % remaining.size()], b = remaining[m],
                  c = remaining[(m + 1) % remaining.size()];
        if (!strictly_left(polygon[a], polygon[b], polygon[c])) continue;
        bool empty = true;
        for (int other : remaining) {
          if (other == a || other == b || other == c) continue;
          const int p = polygon[other];
          if (p == polygon[a] || p == polygon[b] || p == polygon[c]) continue;
          if (orient(polygon[a], polygon[b], p) >= 0 && orient(polygon[b], polygon[c], p) >= 0 &&
              orient(polygon[c], polygon[a], p) >= 0) { empty = false; break; }
        }
        if (!empty) continue;
        ears.push_back({a, b, c});
        remaining.erase(remaining.begin() + static_cast<long>(m));
        clipped = true;
      }
      if (!clipped) return false;
    }
    if (remaining.size() != 3 || !strictly_left(polygon[remaining[0]], polygon[remaining[1]], polygon[remaining[2]]))
      return false;
    ears.push_back({remaining[0], remaining[1], remaining[2]});

    // Commit: reuse the fan's triangle slots for the ears; the last two die.
    std::unordered_map<long long, int> diagonal;  // (from, to) positions -> halfedge
    const long long size = static_cast<long long>(polygon.size());
    for (int t : fan) alive_[t] = 0;
    for (size_t e = 0; e < ears.size(); ++e) {
      const int t = fan[e];
      alive_[t] = 1;
      corners_[t] = {polygon[ears[e][0]], polygon[ears[e][1]], polygon[ears[e][2]]};
      for (int c = 0; c < 3; ++c) {
        const int a = ears[e][c], b = ears[e][(c + 1) % 3];
        const int halfedge = 3 * t + c;
        twin_[halfedge] = -1;
        if ((a + 1) % size == b) {
          link(halfedge, outer_twins[static_cast<size_t>(a)]);  // a link edge
        } else {
          const auto it = diagonal.find(static_cast<long long>(b) * size + a);
          if (it != diagonal.end()) link(halfedge, it->second);
          else diagonal.emplace(static_cast<long long>(a) * size + b, halfedge);
        }
      }
    }
    for (size_t e = ears.size(); e < fan.size(); ++e)
      for (int c = 0; c < 3; ++c) twin_[3 * fan[e] + c] = -1;
    for (size_t e = 0; e < ears.size(); ++e)
      for (int c = 0; c < 3; ++c) push(3 * fan[e] + c);
    return true;
  }

  // Step 2 scan: the reflex-corner vertices of the non-flippable non-regular edges.
  int remove_hidden(std::vector<int>& removed, int& unresolved) {
    std::vector<char> gone(static_cast<size_t>(V_.rows()), 0);
    int count = 0;
    unresolved = 0;
    for (int h = 0; h < static_cast<int>(twin_.size()); ++h) {
      if (!alive_[h / 3] || twin_[h] < h || !non_regular(h)) continue;
      if (convex_quad(h)) { push(h); continue; }
      const int g = twin_[h];
      const int i = from(h), j = to(h), k = apex(h), l = apex(g);
      // The reflex corner is the one of i, j nearer the line k-l.
      const bool reflex_i = std::abs(orient(k, l, i)) < std::abs(orient(k, l, j));
      const int v = reflex_i ? i : j;
      if (gone[static_cast<size_t>(v)]) continue;
      if (remove_vertex(v, reflex_i ? h : g)) {
        gone[static_cast<size_t>(v)] = 1;
        removed.push_back(v);
        ++count;
      } else {
        ++unresolved;
      }
    }
    return count;
  }

  int count_non_regular() const {
    int count = 0;
    for (int h = 0; h < static_cast<int>(twin_.size()); ++h)
      if (alive_[h / 3] && twin_[h] > h && non_regular(h)) ++count;
    return count;
  }

  std::vector<bool> used_vertices() const {
    std::vector<bool> used(static_cast<size_t>(V_.rows()), false);
    for (size_t t = 0; t < corners_.size(); ++t)
      if (alive_[t])
        for (int c : corners_[t]) used[static_cast<size_t>(c)] = true;
    return used;
  }

  Eigen::MatrixX3i triangles() const {
    const Eigen::Index count = std::count(alive_.begin(), alive_.end(), 1);
    Eigen::MatrixX3i F(count, 3);
    Eigen::Index f = 0;
    for (size_t t = 0; t < corners_.size(); ++t)
      if (alive_[t]) F.row(f++) << corners_[t][0], corners_[t][1], corners_[t][2];
    return F;
  }

 private:
  const Eigen::MatrixX2d& V_;
  const Eigen::VectorXd& w_;
  double tolerance_;
  std::vector<std::array<int, 3>> corners_;
  std::vector<char> alive_;
  std::vector<int> twin_;
  std::vector<char> in_stack_;
  std::vector<int> stack_;
};

}  // namespace

LocallyRegularResult locally_regular_triangulation(const Eigen::MatrixX2d& V, const Eigen::VectorXd& w,
                                                   const Eigen::MatrixX3i& F, const LocallyRegularOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  LocallyRegularResult result;
  FlipMesh mesh(V, w, F, options.relative_tolerance);
  const long long max_flips = options.max_flips >= 0 ? options.max_flips : 50 * F.rows() + 10000;
  const std::vector<bool> initially_used = mesh.used_vertices();
  const long long initially_count = std::count(initially_used.begin(), initially_used.end(), true);

  mesh.push_all();
  for (;;) {
    ++result.rounds;
    if (!mesh.flip_all(max_flips, result.edge_flips)) {  // Step 1
      result.message = "the flip budget (" + std::to_string(max_flips) + " flips) ran out: degenerate input?";
      return result;
    }
    int unresolved = 0;
    const int removed = mesh.remove_hidden(result.removed_vertices, unresolved);  // Step 2
    // Vertex count check after every rebuild.
    const std::vector<bool> used = mesh.used_vertices();
    const long long count = std::count(used.begin(), used.end(), true);
    if (count != initially_count - static_cast<long long>(result.removed_vertices.size())) {
      result.message = "vertex count check failed: " + std::to_string(count) + " vertices in the triangulation, " +
                       std::to_string(initially_count - static_cast<long long>(result.removed_vertices.size())) +
                       " expected";
      return result;
    }
    if (removed == 0) {
      // Edges pushed back as flippable by the scan get one more Step 1 pass.
      if (!mesh.flip_all(max_flips, result.edge_flips)) {
        result.message = "the flip budget ran out";
        return result;
      }
      result.unresolved_non_regular_edges = mesh.count_non_regular();
      break;
    }
  }
  result.triangles = mesh.triangles();  // Step 3
  const std::vector<bool> used = mesh.used_vertices();
  for (int v = 0; v < static_cast<int>(V.rows()); ++v)
    if (!used[static_cast<size_t>(v)]) result.hidden_vertices.push_back(v);
  result.success = true;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace voussoir
