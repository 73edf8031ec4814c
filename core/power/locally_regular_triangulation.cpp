#include "core/power/locally_regular_triangulation.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <unordered_map>

#include "core/power/lawson_flips.h"

namespace voussoir {
namespace {

// The flip engine with hidden-vertex removal (Step 2) on top.
class HiddenVertexMesh : public LawsonFlipMesh {
 public:
  HiddenVertexMesh(const Eigen::MatrixX2d& V, const Eigen::VectorXd& w, const Eigen::MatrixX3i& F, double tolerance)
      : LawsonFlipMesh(V, w, F, LawsonLocalTest::lifted_rows(tolerance)) {}

  // Step 1. Returns false when the flip budget runs out.
  bool flip_all(long long max_flips, long long& flips) {
    return !run(LawsonOrder::edge_stack, max_flips, flips).budget_ran_out;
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
      for (int c = 0; c < 3; ++c) push_edge(3 * fan[e] + c);
    return true;
  }

  // Step 2 scan: the reflex-corner vertices of the non-flippable non-regular edges.
  int remove_hidden(std::vector<int>& removed, int& unresolved) {
    std::vector<char> gone(static_cast<size_t>(V_.rows()), 0);
    int count = 0;
    unresolved = 0;
    for (int h = 0; h < static_cast<int>(twin_.size()); ++h) {
      if (!alive_[h / 3] || twin_[h] < h || !non_regular(h)) continue;
      if (convex_quad(h)) { push_edge(h); continue; }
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
};

}  // namespace

LocallyRegularResult locally_regular_triangulation(const Eigen::MatrixX2d& V, const Eigen::VectorXd& w,
                                                   const Eigen::MatrixX3i& F, const LocallyRegularOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  LocallyRegularResult result;
  HiddenVertexMesh mesh(V, w, F, options.relative_tolerance);
  const long long max_flips = options.max_flips >= 0 ? options.max_flips : 50 * F.rows() + 10000;
  const std::vector<bool> initially_used = mesh.used_vertices();
  const long long initially_count = std::count(initially_used.begin(), initially_used.end(), true);

  mesh.push_all_edges();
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
      result.unresolved_non_regular_edges = static_cast<int>(mesh.non_regular_edges().size());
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
