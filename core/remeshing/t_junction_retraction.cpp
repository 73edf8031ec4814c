#include "core/remeshing/t_junction_retraction.h"

#include "core/parallel_jobs.h"
#include "core/remeshing/plan_graph_cleanup.h"
#include "core/remeshing/planar_faces.h"
#include "core/remeshing/segment_crossings.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iterator>
#include <map>
#include <numeric>
#include <unordered_map>

namespace voussoir {

namespace {

int other_end(const PlanGraph& g, int e, int v) { return g.edges[e][0] == v ? g.edges[e][1] : g.edges[e][0]; }

// The undirected edge (a, b) as one number.
std::uint64_t edge_key(int a, int b) {
  return static_cast<std::uint64_t>(static_cast<std::uint32_t>(std::min(a, b))) << 32 |
         static_cast<std::uint32_t>(std::max(a, b));
}

// Angle in degrees at c between edges e and f (both at c).
double angle_at(const PlanGraph& g, int c, int e, int f) {
  const Eigen::Vector2d u = g.points[other_end(g, e, c)] - g.points[c];
  const Eigen::Vector2d w = g.points[other_end(g, f, c)] - g.points[c];
  const double cosine = u.dot(w) / (u.norm() * w.norm());
  return std::acos(std::clamp(cosine, -1.0, 1.0)) * 180 / M_PI;
}

// Angle between segment a-b and the nearest cross direction at its midpoint
// (0 outside the field's mesh), radians.
double field_deviation(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const CrossFieldSampler& field) {
  const Eigen::Vector2d mid = 0.5 * (a + b);
  const int t = field.locate(mid);
  if (t < 0) return 0;
  return std::abs(std::remainder(std::atan2(b.y() - a.y(), b.x() - a.x()) - field.angle(mid, t), M_PI / 2));
}

// A vertex dissolved by a retraction: its two remaining edges become one.
struct Dissolve {
  int vertex, first, second;
};

// The last edges of a line from its T-junction, and the vertices that go.
struct Candidate {
  std::vector<int> removed;
  std::vector<Dissolve> dissolved;
  bool whole_line = false;
};

// What a retraction changes: the faces that replace the affected ones, and
// the counts of the two shares.
struct Effect {
  std::vector<int> affected_faces;
  std::vector<std::vector<int>> new_faces;
  int gamma_faces = 0, gamma_quads = 0, edges = 0, in_range = 0;  // differences
};

class Retractor {
 public:
  Retractor(PlanGraph& g, const std::vector<char>& supported, const TJunctionRetractionOptions& options)
      : g_(g), options_(options), alive_(g.edges.size(), 1), star_(incident_edges(g)), chains_(vertex_chains(g)),
        faces_(trace_planar_faces(g).faces), vertex_faces_(g.points.size()), edge_faces_(g.edges.size()),
        dirty_vertex_(g.points.size(), 0), dirty_face_(faces_.size(), 0), supported_vertex_(g.points.size(), 0) {
    edge_at_.reserve(g.edges.size());
    for (size_t e = 0; e < g.edges.size(); ++e) {
      edge_at_[edge_key(g.edges[e][0], g.edges[e][1])] = static_cast<int>(e);
      if (g.edge_chain[e] >= 0 && supported[g.edge_chain[e]])
        for (int v : g.edges[e]) supported_vertex_[v] = 1;
      edges_ += 1;
      in_range_ += in_range(length(static_cast<int>(e)));
    }
    for (size_t f = 0; f < faces_.size(); ++f) {
      const auto& face = faces_[f];
      for (size_t k = 0; k < face.size(); ++k) {
        vertex_faces_[face[k]].push_back(static_cast<int>(f));
        const auto it = edge_at_.find(edge_key(face[k], face[(k + 1) % face.size()]));
        if (it != edge_at_.end()) edge_faces_[it->second].push_back(static_cast<int>(f));
      }
      if (gamma_face(face)) ++gamma_faces_, gamma_quads_ += face.size() == 4;
    }
  }

  double length(int e) const { return (g_.points[g_.edges[e][0]] - g_.points[g_.edges[e][1]]).norm(); }
  bool in_range(double l) const {
    return l >= options_.short_ratio * options_.edge_length && l <= options_.long_ratio * options_.edge_length;
  }
  bool free_vertex(int v) const { return chains_[v].empty() && !g_.corner[v]; }

  // A cell is a face of Gamma when no edge of it has both ends supported.
  bool gamma_face(const std::vector<int>& face) const {
    for (size_t k = 0; k < face.size(); ++k)
      if (supported_vertex_[face[k]] && supported_vertex_[face[(k + 1) % face.size()]]) return false;
    return true;
  }

  std::vector<int> alive_star(int v, int except) const {
    std::vector<int> out;
    for (int e : star_[v])
      if (alive_[e] && e != except) out.push_back(e);
    return out;
  }

  // The retractions of the line whose T-junction is v, shortest first.
  std::vector<Candidate> candidates_at(int v) const {
    std::vector<Candidate> out;
    const std::vector<int> at_v = alive_star(v, -1);
    if (!free_vertex(v) || at_v.size() != 3 || dirty_vertex_[v]) return out;
    int stem = -1;
    for (int s = 0; s < 3; ++s) {
      const int a = at_v[(s + 1) % 3], b = at_v[(s + 2) % 3];
      if (angle_at(g_, v, a, b) >= options_.straight_degrees) stem = s;
    }
    if (stem < 0 || g_.edge_chain[at_v[stem]] >= 0) return out;
    Candidate line;
    line.dissolved.push_back({v, at_v[(stem + 1) % 3], at_v[(stem + 2) % 3]});
    int e = at_v[stem];
    for (int c = v, k = 0; k < options_.max_edges; ++k) {
      const int n = other_end(g_, e, c);
      if (g_.edge_chain[e] >= 0 || dirty_vertex_[n]) break;
      line.removed.push_back(e);
      const std::vector<int> rest = alive_star(n, e);
      if (!free_vertex(n)) {  // the line reaches a boundary or feature: it goes whole
        line.whole_line = true;
        if (rest.size() == 2 && g_.edge_chain[rest[0]] == g_.edge_chain[rest[1]] && !g_.corner[n] &&
            angle_at(g_, n, rest[0], rest[1]) >= options_.straight_degrees)
          line.dissolved.push_back({n, rest[0], rest[1]});
        if (rest.size() >= 2) out.push_back(line);
        break;
      }
      if (rest.size() == 2) {  // another T-junction, facing this one: the line goes whole
        if (angle_at(g_, n, rest[0], rest[1]) < options_.straight_degrees) break;
        line.whole_line = true;
        line.dissolved.push_back({n, rest[0], rest[1]});
        out.push_back(line);
        break;
      }
      if (rest.size() < 3) break;
      out.push_back(line);  // n becomes the T-junction
      if (rest.size() != 3) break;
      int on = -1;  // the edge that carries the line on through the crossing n
      for (int r = 0; r < 3; ++r)
        if (angle_at(g_, n, e, rest[r]) >= options_.straight_degrees) on = r;
      if (on < 0) break;
      const int p = rest[(on + 1) % 3], q = rest[(on + 2) % 3];
      if (angle_at(g_, n, p, q) < options_.straight_degrees) break;
      line.dissolved.push_back({n, p, q});
      e = rest[on];
      c = n;
    }
    return out;
  }

  bool evaluate(const Candidate& c, Effect& effect) const;
  bool apply(const Candidate& c, const Effect& effect);

  // The non-quads of Gamma and the edges out of range removed, each weighed
  // by its share; -1 unless one count falls and neither rises (a share
  // alone would refuse every retraction that leaves the T-junction: the
  // quads it joins lower the quad share by about 1 / F each).
  double gain(const Effect& d) const {
    const int non_quads = d.gamma_faces - d.gamma_quads, out_of_range = d.edges - d.in_range;
    if (non_quads > 0 || out_of_range > 0 || (non_quads == 0 && out_of_range == 0)) return -1;
    return -static_cast<double>(non_quads) / gamma_faces_ - static_cast<double>(out_of_range) / edges_;
  }

  // The best retraction of each T-junction among vertices [begin, end), in order.
  void best_retractions(size_t begin, size_t end, std::vector<std::pair<double, Candidate>>& best) const {
    for (size_t v = begin; v < end; ++v) {
      std::pair<double, Candidate> pick{1e-12, {}};
      for (const Candidate& c : candidates_at(static_cast<int>(v))) {
        Effect effect;
        if (!evaluate(c, effect)) continue;
        const double g = gain(effect);
        if (g > pick.first) pick = {g, c};
      }
      if (!pick.second.removed.empty()) best.push_back(std::move(pick));
    }
  }

  // One pass over the T-junctions, the best retraction of each, the best first.
  TJunctionRetractions round() {
    TJunctionRetractions counts;
    if (gamma_faces_ == 0 || edges_ == 0) return counts;
    // Each T-junction's pick reads the graph only: ranges of vertices on two
    // threads (most of the retraction's time), joined in vertex order.
    constexpr size_t kRanges = 8;
    const size_t n = g_.points.size();
    std::vector<std::vector<std::pair<double, Candidate>>> picks(kRanges);
    run_parallel_ranges(
        n, kRanges, [this, &picks](size_t k, size_t begin, size_t end) { best_retractions(begin, end, picks[k]); },
        {/*min_cost_for_thread=*/200});
    std::vector<std::pair<double, Candidate>> best;
    for (auto& range : picks) std::move(range.begin(), range.end(), std::back_inserter(best));
    std::stable_sort(best.begin(), best.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    for (const auto& [g, c] : best) {
      Effect effect;
      if (!evaluate(c, effect) || gain(effect) <= 1e-12 || !apply(c, effect)) continue;
      ++counts.retractions;
      counts.lines_removed += c.whole_line;
      counts.edges_removed += static_cast<int>(c.removed.size());
    }
    return counts;
  }

  void finish() {
    g_ = with_alive_edges(g_, alive_);
    prune_dangling_edges(g_);  // also drops the dissolved vertices
  }

 private:
  PlanGraph& g_;
  const TJunctionRetractionOptions& options_;
  std::vector<char> alive_;
  std::vector<std::vector<int>> star_, chains_, faces_, vertex_faces_, edge_faces_;
  std::vector<char> dirty_vertex_, dirty_face_, supported_vertex_;
  std::unordered_map<std::uint64_t, int> edge_at_;  // by edge_key, looked up only
  int gamma_faces_ = 0, gamma_quads_ = 0, edges_ = 0, in_range_ = 0;
};

// The faces after removing c's edges and dissolving its vertices (the
// faces beside the removed edges joined, the dissolved vertices dropped),
// and the change of the counts; false if a new face is not simple, has
// area <= 0, or a new edge repeats one or leaves the field.
bool Retractor::evaluate(const Candidate& c, Effect& effect) const {
  std::vector<int> removed = c.removed, gone;
  for (const Dissolve& d : c.dissolved) removed.push_back(d.first), removed.push_back(d.second), gone.push_back(d.vertex);
  std::vector<int> sorted = removed;
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) return false;
  for (int e : removed)
    if (!alive_[e]) return false;
  std::vector<int>& faces = effect.affected_faces;
  for (int e : c.removed) {
    if (edge_faces_[e].size() != 2) return false;
    faces.insert(faces.end(), edge_faces_[e].begin(), edge_faces_[e].end());
  }
  for (int v : gone) faces.insert(faces.end(), vertex_faces_[v].begin(), vertex_faces_[v].end());
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  for (int f : faces)
    if (dirty_face_[f]) return false;
  // Faces joined across the removed line edges (union-find on positions in `faces`).
  std::vector<int> parent(faces.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  auto slot = [&](int f) { return static_cast<int>(std::lower_bound(faces.begin(), faces.end(), f) - faces.begin()); };
  for (int e : c.removed) parent[root(slot(edge_faces_[e][0]))] = root(slot(edge_faces_[e][1]));
  std::map<std::pair<int, int>, char> cut;
  for (int e : c.removed) cut[std::minmax(g_.edges[e][0], g_.edges[e][1])] = 1;
  std::map<int, std::map<int, int>> next;  // component -> (from -> to) of the half-edges kept
  for (size_t i = 0; i < faces.size(); ++i) {
    const auto& face = faces_[faces[i]];
    if (gamma_face(face)) --effect.gamma_faces, effect.gamma_quads -= face.size() == 4;
    for (size_t k = 0; k < face.size(); ++k) {
      const int p = face[k], q = face[(k + 1) % face.size()];
      if (cut.count(std::minmax(p, q))) continue;
      if (!next[root(static_cast<int>(i))].emplace(p, q).second) return false;  // a vertex visited twice
    }
  }
  for (const auto& [component, half_edges] : next) {
    // One cycle through every kept half-edge, else the join left a hole.
    std::vector<int> cycle;
    const int start = half_edges.begin()->first;
    size_t walked = 0;
    for (int p = start; walked == 0 || p != start; ++walked) {
      const auto it = half_edges.find(p);
      if (it == half_edges.end() || walked > half_edges.size()) return false;
      if (std::find(gone.begin(), gone.end(), p) == gone.end()) cycle.push_back(p);
      p = it->second;
    }
    if (walked != half_edges.size() || cycle.size() < 3 || polygon_area(g_.points, cycle) <= 0) return false;
    if (gamma_face(cycle)) ++effect.gamma_faces, effect.gamma_quads += cycle.size() == 4;
    effect.new_faces.push_back(std::move(cycle));
  }
  for (int e : removed) --effect.edges, effect.in_range -= in_range(length(e));
  const double limit = options_.max_field_angle_degrees * M_PI / 180;
  for (const Dissolve& d : c.dissolved) {
    const int x = other_end(g_, d.first, d.vertex), y = other_end(g_, d.second, d.vertex);
    if (dirty_vertex_[x] || dirty_vertex_[y]) return false;  // beside a retraction of this round
    const auto at = edge_at_.find(edge_key(x, y));
    if (at != edge_at_.end() && alive_[at->second]) return false;
    ++effect.edges;
    effect.in_range += in_range((g_.points[x] - g_.points[y]).norm());
    if (!options_.field) continue;
    const auto& field = *options_.field;
    const double before = std::max(field_deviation(g_.points[x], g_.points[d.vertex], field),
                                   field_deviation(g_.points[d.vertex], g_.points[y], field));
    if (field_deviation(g_.points[x], g_.points[y], field) > std::max(limit, before)) return false;
  }
  return true;
}

// Removes c's edges, joins each dissolved vertex's two edges into one;
// undone unless the new edges are planar with the rest.
bool Retractor::apply(const Candidate& c, const Effect& effect) {
  std::vector<int> killed = c.removed, added;
  for (const Dissolve& d : c.dissolved) killed.push_back(d.first), killed.push_back(d.second);
  for (int e : killed) alive_[e] = 0;
  for (const Dissolve& d : c.dissolved) {
    const int x = other_end(g_, d.first, d.vertex), y = other_end(g_, d.second, d.vertex);
    const int side = g_.edges[d.first][0] == x ? g_.edge_side[d.first] : -g_.edge_side[d.first];
    added.push_back(static_cast<int>(g_.edges.size()));
    g_.edges.push_back({x, y});
    g_.edge_chain.push_back(g_.edge_chain[d.first]);
    g_.edge_side.push_back(side);
    alive_.push_back(1);
  }
  if (!alive_edges_planar(g_.points, g_.edges, alive_, added)) {
    for (int e : killed) alive_[e] = 1;
    g_.edges.resize(g_.edges.size() - added.size());
    g_.edge_chain.resize(g_.edges.size());
    g_.edge_side.resize(g_.edges.size());
    alive_.resize(g_.edges.size());
    return false;
  }
  for (int f : effect.affected_faces) {
    dirty_face_[f] = 1;
    for (int v : faces_[f]) dirty_vertex_[v] = 1;
  }
  gamma_faces_ += effect.gamma_faces;
  gamma_quads_ += effect.gamma_quads;
  edges_ += effect.edges;
  in_range_ += effect.in_range;
  return true;
}

}  // namespace

TJunctionRetractions retract_t_junction_lines(PlanGraph& graph, const std::vector<char>& supported,
                                              const TJunctionRetractionOptions& options) {
  TJunctionRetractions total;
  if (!(options.edge_length > 0)) return total;
  for (int r = 0; r < options.rounds; ++r) {
    Retractor retractor(graph, supported, options);
    const TJunctionRetractions counts = retractor.round();
    if (counts.retractions == 0) break;
    retractor.finish();
    total.retractions += counts.retractions;
    total.lines_removed += counts.lines_removed;
    total.edges_removed += counts.edges_removed;
    ++total.rounds;
  }
  return total;
}

}  // namespace voussoir
