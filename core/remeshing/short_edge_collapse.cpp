#include "core/remeshing/short_edge_collapse.h"

#include "core/remeshing/plan_graph_cleanup.h"
#include "core/remeshing/planar_faces.h"
#include "core/remeshing/segment_crossings.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace voussoir {

namespace {

// True if a and b follow each other in the cycle `face`.
bool consecutive(const std::vector<int>& face, int a, int b) {
  for (size_t k = 0; k < face.size(); ++k) {
    const int p = face[k], q = face[(k + 1) % face.size()];
    if ((p == a && q == b) || (p == b && q == a)) return true;
  }
  return false;
}

// `face` with `gone` renamed `keep` and repeated neighbours removed.
std::vector<int> renamed_face(const std::vector<int>& face, int gone, int keep) {
  std::vector<int> out;
  for (int v : face) {
    const int w = v == gone ? keep : v;
    if (out.empty() || out.back() != w) out.push_back(w);
  }
  while (out.size() > 1 && out.front() == out.back()) out.pop_back();
  return out;
}

// Angle between edge e and the nearest direction of the cross at its
// midpoint (0 where the midpoint is outside the field's mesh).
double field_deviation(const PlanGraph& g, int e, const CrossFieldSampler& field) {
  const Eigen::Vector2d a = g.points[g.edges[e][0]], b = g.points[g.edges[e][1]];
  const Eigen::Vector2d mid = 0.5 * (a + b);
  const int t = field.locate(mid);
  if (t < 0) return 0;
  const double phi = std::atan2(b.y() - a.y(), b.x() - a.x());
  return std::abs(std::remainder(phi - field.angle(mid, t), M_PI / 2));
}

bool simple(std::vector<int> face) {
  std::sort(face.begin(), face.end());
  return std::adjacent_find(face.begin(), face.end()) == face.end();
}

class Collapser {
 public:
  Collapser(PlanGraph& g, const std::vector<std::vector<int>>& faces)
      : g_(g), alive_(g.edges.size(), 1), star_(incident_edges(g)), chains_(vertex_chains(g)), faces_(faces),
        vertex_faces_(g.points.size()) {
    for (size_t f = 0; f < faces_.size(); ++f)
      for (int v : faces_[f]) vertex_faces_[v].push_back(static_cast<int>(f));
  }

  double length(int e) const { return (g_.points[g_.edges[e][0]] - g_.points[g_.edges[e][1]]).norm(); }

  // The faces beside edge e; empty if one of them would become a non-quad.
  std::vector<int> collapsible_faces(int e) const {
    const int u = g_.edges[e][0], v = g_.edges[e][1];
    std::vector<int> beside;
    for (int f : vertex_faces_[u]) {
      if (faces_[f].empty() || !consecutive(faces_[f], u, v)) continue;
      const size_t n = faces_[f].size();
      if (n != 3 && n < 5) return {};
      beside.push_back(f);
    }
    return beside;
  }

  // Pentagons made quads plus triangles removed by collapsing e (-1: not allowed).
  int gain(int e) const {
    if (!alive_[e]) return -1;
    const std::vector<int> beside = collapsible_faces(e);
    if (beside.empty()) return -1;
    int gain = 0;
    for (int f : beside) gain += faces_[f].size() == 5 || faces_[f].size() == 3;
    return gain;
  }

  // Field deviation of each alive edge in `edges` other than `except`.
  std::vector<std::pair<int, double>> deviations(const std::vector<int>& edges, const CrossFieldSampler& field,
                                                 int except = -1) const {
    std::vector<std::pair<int, double>> out;
    for (int f : edges)
      if (alive_[f] && f != except) out.emplace_back(f, field_deviation(g_, f, field));
    return out;
  }

  bool free_vertex(int w) const { return chains_[w].empty() && !g_.corner[w]; }

  // The point closest in the least-squares sense to the field lines through
  // w's neighbours, each along the cross direction nearest its edge: where w
  // would sit were its edges along the field. A small pull towards w keeps
  // the point defined when w's edges are all of one family.
  Eigen::Vector2d field_aligned_point(int w, const CrossFieldSampler& field) const {
    const Eigen::Vector2d p = g_.points[w];
    constexpr double pull = 1e-3;
    Eigen::Matrix2d a = pull * Eigen::Matrix2d::Identity();
    Eigen::Vector2d b = pull * p;
    for (int f : star_[w]) {
      if (!alive_[f]) continue;
      const Eigen::Vector2d q = g_.points[g_.edges[f][0] == w ? g_.edges[f][1] : g_.edges[f][0]];
      const Eigen::Vector2d mid = 0.5 * (p + q);
      const int t = field.locate(mid);
      if (t < 0 || (p - q).squaredNorm() == 0) continue;
      const Eigen::Vector2d d = field.direction(mid, t, p - q);
      const Eigen::Vector2d n(-d.y(), d.x());
      a += n * n.transpose();
      b += n * n.dot(q);
    }
    return a.ldlt().solve(b);
  }

  // A few Gauss-Seidel sweeps moving the free vertices of `ring` (gone, at
  // ring[1], excepted) to their field-aligned points, each at most
  // `reach` from where it was; `moved` records the first position of each.
  void relax_onto_field(const std::vector<int>& ring, int gone, const CrossFieldSampler& field, double reach,
                        std::vector<std::pair<int, Eigen::Vector2d>>& moved) {
    for (int sweep = 0; sweep < 3; ++sweep)
      for (int w : ring) {
        if (w == gone || !free_vertex(w)) continue;
        auto it = std::find_if(moved.begin(), moved.end(), [w](const auto& m) { return m.first == w; });
        const Eigen::Vector2d first = it == moved.end() ? g_.points[w] : it->second;
        const Eigen::Vector2d p = field_aligned_point(w, field);
        if (!p.allFinite() || (p - first).norm() > reach) continue;
        if (it == moved.end()) moved.emplace_back(w, g_.points[w]);
        g_.points[w] = p;
      }
  }

  // The collapse of e with keep placed at `position`, then (relax) the free
  // vertices among keep and its neighbours moved onto their field lines;
  // undone unless valid (and along the field, when a field is given).
  bool try_collapse_at(int e, int keep, int gone, const Eigen::Vector2d& position, bool relax,
                       const std::vector<int>& beside, const ShortEdgeCollapseOptions& options,
                       ShortEdgeCollapses& counts) {
    std::vector<int> ring = {keep, gone};  // keep, gone and their neighbours
    for (int end : {keep, gone})
      for (int f : star_[end])
        if (alive_[f] && f != e) ring.push_back(g_.edges[f][0] == end ? g_.edges[f][1] : g_.edges[f][0]);
    std::sort(ring.begin() + 2, ring.end());
    ring.erase(std::unique(ring.begin() + 2, ring.end()), ring.end());
    std::vector<std::pair<int, double>> deviation_before;
    if (options.field) {
      std::vector<int> edges;
      for (int w : ring) edges.insert(edges.end(), star_[w].begin(), star_[w].end());
      std::sort(edges.begin(), edges.end());
      edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
      deviation_before = deviations(edges, *options.field, e);  // e itself goes
    }
    std::vector<std::pair<int, Eigen::Vector2d>> moved = {{keep, g_.points[keep]}};
    g_.points[keep] = position;

    std::vector<int> killed = {e}, renamed;
    alive_[e] = 0;
    for (int f : star_[gone]) {
      if (!alive_[f]) continue;
      g_.edges[f][g_.edges[f][0] == gone ? 0 : 1] = keep;
      renamed.push_back(f);
    }
    const std::vector<int> old_star_keep = star_[keep];
    star_[keep].insert(star_[keep].end(), renamed.begin(), renamed.end());
    kill_repeated_edges(g_, keep, star_[keep], alive_, killed);
    if (relax && options.field) relax_onto_field(ring, gone, *options.field, options.min_length, moved);

    std::vector<int> touched;
    for (const auto& [w, old] : moved) touched.insert(touched.end(), vertex_faces_[w].begin(), vertex_faces_[w].end());
    touched.insert(touched.end(), vertex_faces_[gone].begin(), vertex_faces_[gone].end());
    std::sort(touched.begin(), touched.end());
    touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
    touched.erase(std::remove_if(touched.begin(), touched.end(), [&](int f) { return faces_[f].empty(); }),
                  touched.end());  // triangles gone in earlier collapses
    std::vector<std::vector<int>> new_faces;
    bool valid = true;
    for (int f : touched) {
      new_faces.push_back(renamed_face(faces_[f], gone, keep));
      const std::vector<int>& face = new_faces.back();
      if (face.size() >= 3) valid = valid && simple(face) && polygon_area(g_.points, face) > 0;
      else valid = valid && std::find(beside.begin(), beside.end(), f) != beside.end();  // the triangle that goes
    }
    std::vector<int> affected;
    for (const auto& [w, old] : moved)
      for (int f : star_[w])
        if (alive_[f]) affected.push_back(f);
    valid = valid && alive_edges_planar(g_.points, g_.edges, alive_, affected);
    bool along = true;
    if (valid && options.field) {
      // Each edge that moved stays within the limit, or no further off than it was.
      const double limit = options.max_field_angle_degrees * M_PI / 180;
      for (const auto& [f, before] : deviation_before)
        if (alive_[f]) along = along && field_deviation(g_, f, *options.field) <= std::max(limit, before);
      valid = along;
    }
    if (!valid) {
      for (int f : killed) alive_[f] = 1;
      for (int f : renamed) g_.edges[f][g_.edges[f][0] == keep ? 0 : 1] = gone;
      star_[keep] = old_star_keep;
      for (auto it = moved.rbegin(); it != moved.rend(); ++it) g_.points[it->first] = it->second;
      last_refused_off_field_ = !along;
      return false;
    }
    for (int f : beside) {
      counts.pentagons_made_quads += faces_[f].size() == 5;
      counts.triangles_removed += faces_[f].size() == 3;
    }
    for (size_t k = 0; k < touched.size(); ++k) {
      faces_[touched[k]] = new_faces[k].size() >= 3 ? new_faces[k] : std::vector<int>{};
      if (!faces_[touched[k]].empty() && std::find(faces_[touched[k]].begin(), faces_[touched[k]].end(), keep) != faces_[touched[k]].end())
        vertex_faces_[keep].push_back(touched[k]);
    }
    std::sort(vertex_faces_[keep].begin(), vertex_faces_[keep].end());
    vertex_faces_[keep].erase(std::unique(vertex_faces_[keep].begin(), vertex_faces_[keep].end()),
                              vertex_faces_[keep].end());
    vertex_faces_[gone].clear();
    star_[gone].clear();
    ++counts.collapses;
    counts.relaxed += relax && moved.size() > 1;
    return true;
  }

  bool try_collapse(int e, const ShortEdgeCollapseOptions& options, ShortEdgeCollapses& counts) {
    if (!alive_[e] || length(e) >= options.min_length) return false;
    const std::vector<int> beside = collapsible_faces(e);
    if (beside.empty()) return false;
    const int u = g_.edges[e][0], v = g_.edges[e][1];
    int keep, gone;
    Eigen::Vector2d position;
    if (!merge_ends(g_, chains_, u, v, keep, gone, position)) return false;
    // At most one triangle goes at a vertex per pass: the ends of a removed
    // triangle take no more collapses (the figures in docs/form-diagrams.md
    // were measured so).
    for (int end : {keep, gone})
      for (int f : vertex_faces_[end])
        if (faces_[f].empty()) return false;
    last_refused_off_field_ = false;
    if (try_collapse_at(e, keep, gone, position, false, beside, options, counts)) return true;
    // Off the field: the moved end dragged its edges round; placing the free
    // vertices around it on their field lines turns them back.
    if (!last_refused_off_field_ || !options.relax_onto_field) {
      counts.refused_off_field += last_refused_off_field_;
      return false;
    }
    if (try_collapse_at(e, keep, gone, position, true, beside, options, counts)) return true;
    ++counts.refused_off_field;
    return false;
  }

  void finish() { g_ = with_alive_edges(g_, alive_); }

 private:
  PlanGraph& g_;
  bool last_refused_off_field_ = false;
  std::vector<char> alive_;
  std::vector<std::vector<int>> star_, chains_, faces_, vertex_faces_;
};

}  // namespace

ShortEdgeCollapses collapse_short_edges(PlanGraph& graph, const std::vector<std::vector<int>>& faces,
                                        const ShortEdgeCollapseOptions& options) {
  ShortEdgeCollapses counts;
  Collapser collapser(graph, faces);
  std::vector<std::pair<int, int>> order;  // (gain, edge)
  for (size_t e = 0; e < graph.edges.size(); ++e) {
    const int gain = collapser.gain(static_cast<int>(e));
    if (gain >= 0 && collapser.length(static_cast<int>(e)) < options.min_length) order.emplace_back(gain, e);
  }
  std::sort(order.begin(), order.end(), [&](const auto& a, const auto& b) {
    if (a.first != b.first) return a.first > b.first;
    return collapser.length(a.second) < collapser.length(b.second);
  });
  for (const auto& candidate : order) collapser.try_collapse(candidate.second, options, counts);
  collapser.finish();
  if (counts.collapses > 0) prune_dangling_edges(graph);
  return counts;
}

}  // namespace voussoir
