#include "core/remeshing/boundary_snapping.h"

#include "core/cross2.h"
#include "core/remeshing/plan_graph_cleanup.h"
#include "core/remeshing/planar_faces.h"
#include "core/remeshing/segment_crossings.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

namespace voussoir {

namespace {


// One snap: the triangle (p1, p2, c) CCW with p1 p2 on a supported chain,
// its neighbours X across c p1 and Y across c p2, and what changes.
struct Snap {
  int triangle = -1, x = -1, y = -1;
  int c = -1, p1 = -1, p2 = -1;
  int p0 = -1, p3 = -1;  // the boundary neighbours of p1 and p2 beyond them
  Eigen::Vector2d target;
  int gain = 0;          // faces that are no longer non-quads
};

class Snapper {
 public:
  Snapper(PlanGraph& g, const std::vector<char>& supported, const BoundarySnapOptions& o)
      : g_(g), supported_(supported), options_(o), alive_(g.edges.size(), 1) {
    faces_ = trace_planar_faces(g).faces;
    face_alive_.assign(faces_.size(), 1);
    refused_.assign(faces_.size(), 0);
    rebuild();
  }

  // The best snap left, if any.
  std::optional<Snap> best() const {
    std::optional<Snap> found;
    for (size_t f = 0; f < faces_.size(); ++f) {
      if (!face_alive_[f] || faces_[f].size() != 3 || refused_[f]) continue;
      for (int k = 0; k < 3; ++k) {
        const auto snap = candidate(static_cast<int>(f), k);
        if (snap && (!found || snap->gain > found->gain)) found = snap;
      }
    }
    return found;
  }

  // Applies the snap; false (nothing changed, the triangle not tried again)
  // if it would break planarity.
  bool apply(const Snap& s) {
    const PlanGraph before = g_;
    const std::vector<char> alive_before = alive_;
    const int chain = g_.edge_chain[edge(s.p1, s.p2)];
    const int side = side_along(s.p1, s.p2);
    g_.points[s.c] = s.target;
    kill(edge(s.p1, s.p2));
    const int c1 = edge(s.c, s.p1), c2 = edge(s.c, s.p2);
    kill(c1);
    kill(c2);
    // p1 and p2 go: the boundary runs p0 -> c -> p3.
    kill(edge(s.p0, s.p1));
    kill(edge(s.p2, s.p3));
    add(s.p0, s.c, chain, side);
    add(s.c, s.p3, chain, side);
    std::vector<int> affected;
    for (size_t e = 0; e < g_.edges.size(); ++e)
      if (alive_[e] && (g_.edges[e][0] == s.c || g_.edges[e][1] == s.c)) affected.push_back(static_cast<int>(e));
    std::vector<int> x = faces_[s.x], y = faces_[s.y];
    x.erase(std::find(x.begin(), x.end(), s.p1));
    y.erase(std::find(y.begin(), y.end(), s.p2));
    if (!planar(affected) || polygon_area(g_.points, x) <= 0 || polygon_area(g_.points, y) <= 0) {
      g_ = before;
      alive_ = alive_before;
      refused_[s.triangle] = 1;
      rebuild();
      return false;
    }
    faces_[s.x] = std::move(x);
    faces_[s.y] = std::move(y);
    face_alive_[s.triangle] = 0;
    rebuild();
    return true;
  }

  // The graph without the removed edges and vertices.
  void finish() {
    g_ = with_alive_edges(g_, alive_);
    prune_dangling_edges(g_);  // drops the vertices no edge uses
  }

 private:
  static std::pair<int, int> key(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

  void rebuild() {
    index_.clear();
    star_.assign(g_.points.size(), {});
    for (size_t e = 0; e < g_.edges.size(); ++e) {
      if (!alive_[e]) continue;
      index_[key(g_.edges[e][0], g_.edges[e][1])] = static_cast<int>(e);
      for (int v : g_.edges[e]) star_[v].push_back(static_cast<int>(e));
    }
    face_of_.clear();
    for (size_t f = 0; f < faces_.size(); ++f)
      if (face_alive_[f])
        for (size_t k = 0; k < faces_[f].size(); ++k)
          face_of_[{faces_[f][k], faces_[f][(k + 1) % faces_[f].size()]}] = static_cast<int>(f);
  }

  int edge(int a, int b) const {
    const auto it = index_.find(key(a, b));
    return it == index_.end() ? -1 : it->second;
  }
  int face(int a, int b) const {
    const auto it = face_of_.find({a, b});
    return it == face_of_.end() ? -1 : it->second;
  }
  bool on_supported_chain(int e) const {
    const int chain = g_.edge_chain[e];
    return chain >= 0 && static_cast<size_t>(chain) < supported_.size() && supported_[chain];
  }
  // edge_side of the boundary edge a b, taken along a -> b.
  int side_along(int a, int b) const {
    const int e = edge(a, b);
    return g_.edges[e][0] == a ? g_.edge_side[e] : -g_.edge_side[e];
  }
  void kill(int e) { alive_[e] = 0; }
  void add(int a, int b, int chain, int side) {
    g_.edges.push_back({a, b});
    g_.edge_chain.push_back(chain);
    g_.edge_side.push_back(side);
    alive_.push_back(1);
  }

  // The boundary neighbour of p beyond it, away from q, if p is a straight,
  // movable point of the same chain with one edge into the domain.
  int straight_beyond(int p, int q, int chain) const {
    if (g_.corner[p] || star_[p].size() != 3) return -1;
    for (int e : star_[p]) {
      const int o = g_.edges[e][0] == p ? g_.edges[e][1] : g_.edges[e][0];
      if (o == q || g_.edge_chain[e] != chain) continue;
      const Eigen::Vector2d u = g_.points[p] - g_.points[o], w = g_.points[q] - g_.points[p];
      if (std::abs(cross2(u, w)) > options_.straight_sine * u.norm() * w.norm() || u.dot(w) <= 0) return -1;
      return o;
    }
    return -1;
  }

  // The snap of triangle f whose boundary edge starts at corner k, if allowed.
  std::optional<Snap> candidate(int f, int k) const {
    const auto& t = faces_[f];
    Snap s;
    s.triangle = f;
    s.p1 = t[k];
    s.p2 = t[(k + 1) % 3];
    s.c = t[(k + 2) % 3];
    const int boundary = edge(s.p1, s.p2), e1 = edge(s.c, s.p1), e2 = edge(s.c, s.p2);
    if (boundary < 0 || e1 < 0 || e2 < 0 || !on_supported_chain(boundary)) return std::nullopt;
    if (g_.corner[s.c]) return std::nullopt;
    for (int e : star_[s.c])
      if (g_.edge_chain[e] >= 0) return std::nullopt;  // c is free: no chain edge
    const int chain = g_.edge_chain[boundary];
    s.p0 = straight_beyond(s.p1, s.p2, chain);
    s.p3 = straight_beyond(s.p2, s.p1, chain);
    if (s.p0 < 0 || s.p3 < 0 || s.p0 == s.p3) return std::nullopt;
    s.x = face(s.p1, s.c);
    s.y = face(s.c, s.p2);
    if (s.x < 0 || s.y < 0 || s.x == s.y || s.x == f || s.y == f) return std::nullopt;
    const Eigen::Vector2d a = g_.points[s.p1], d = g_.points[s.p2] - a;
    const double along = (g_.points[s.c] - a).dot(d) / d.squaredNorm();
    if (!(along > 0.05 && along < 0.95)) return std::nullopt;
    s.target = a + along * d;
    if ((s.target - g_.points[s.c]).norm() > options_.max_distance) return std::nullopt;
    auto nonquad = [](size_t n) { return n == 4 ? 0 : 1; };
    const size_t nx = faces_[s.x].size(), ny = faces_[s.y].size();
    if (nx < 4 || ny < 4) return std::nullopt;
    s.gain = 1 + nonquad(nx) - nonquad(nx - 1) + nonquad(ny) - nonquad(ny - 1);
    if (s.gain <= 0) return std::nullopt;
    return s;
  }

  bool planar(const std::vector<int>& affected) const {
    return alive_edges_planar(g_.points, g_.edges, alive_, affected);
  }

  PlanGraph& g_;
  const std::vector<char>& supported_;
  BoundarySnapOptions options_;
  std::vector<char> alive_;
  std::vector<std::vector<int>> faces_;
  std::vector<char> face_alive_;
  std::vector<char> refused_;  // triangles whose snap was not planar
  std::map<std::pair<int, int>, int> index_;      // undirected edge -> edge index
  std::map<std::pair<int, int>, int> face_of_;    // directed edge -> face on its left
  std::vector<std::vector<int>> star_;
};

}  // namespace

int snap_boundary_crossings(PlanGraph& graph, const std::vector<char>& supported, const BoundarySnapOptions& options) {
  Snapper snapper(graph, supported, options);
  int snaps = 0;
  while (const auto snap = snapper.best()) snaps += snapper.apply(*snap);
  if (snaps > 0) snapper.finish();
  return snaps;
}

}  // namespace voussoir
