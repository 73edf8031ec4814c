#include "core/remeshing/t_junction_lines.h"

#include "core/remeshing/planar_faces.h"
#include "core/remeshing/segment_crossings.h"

#include <cmath>
#include <cstdint>
#include <optional>
#include <set>
#include <unordered_map>

namespace voussoir {

namespace {

// A continued line: from the T-junction `start` through the split points
// to `end` (another T-junction, or a new point on a supported edge).
struct Line {
  int start = -1;
  struct Split {
    int a, b;                // the edge crossed
    Eigen::Vector2d point;   // where
  };
  std::vector<Split> splits;
  int end = -1;  // an existing vertex, or -1: the line ends at the last split (on the boundary)
};

class Continuer {
 public:
  Continuer(PlanGraph& g, const std::vector<char>& supported, const TJunctionOptions& o)
      : g_(g), supported_(supported), options_(o), straight_cos_(std::cos(o.straight_degrees * M_PI / 180)) {}

  // Makes one line; false when no T-junction has a line left to make.
  bool continue_one(TJunctionLines& out) {
    if (!faces_traced_) faces_ = trace_planar_faces(g_).faces;
    faces_traced_ = false;
    index();
    for (size_t f = 0; f < faces_.size(); ++f) {
      const auto& face = faces_[f];
      const int n = static_cast<int>(face.size());
      if (n != 5 && n != 6) continue;
      for (int i = 0; i < n; ++i) {
        if (tried_.count(face[i]) || !straight(face, i, {})) continue;
        tried_.insert(face[i]);
        const std::optional<Line> line = trace(static_cast<int>(f), i);
        if (line && apply(*line)) {
          ++out.lines;
          out.paired += line->end >= 0;
          out.vertices_added += static_cast<int>(line->splits.size());
          return true;
        }
      }
    }
    return false;
  }

 private:
  void index() {
    edge_of_.clear();
    edge_of_.reserve(g_.edges.size());
    for (size_t e = 0; e < g_.edges.size(); ++e)
      edge_of_[key(g_.edges[e][0], g_.edges[e][1])] = static_cast<int>(e);
    star_ = incident_edges(g_);
    face_of_.clear();
    face_of_.reserve(2 * g_.edges.size());
    for (size_t f = 0; f < faces_.size(); ++f)
      for (size_t k = 0; k < faces_[f].size(); ++k)
        face_of_[directed(faces_[f][k], faces_[f][(k + 1) % faces_[f].size()])] = static_cast<int>(f);
  }
  static std::uint64_t directed(int a, int b) {
    return static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32 | static_cast<std::uint32_t>(b);
  }
  static std::uint64_t key(int a, int b) { return directed(std::min(a, b), std::max(a, b)); }

  // Corner i of the face is straight, at a vertex off every chain. In a
  // face being crossed, vertex -1 is the point where the line enters it, at
  // `entry` (straight: it splits an edge).
  bool straight(const std::vector<int>& face, int i, const Eigen::Vector2d& entry) const {
    const int n = static_cast<int>(face.size());
    const int v = face[i];
    if (v < 0) return true;
    if (g_.corner[v]) return false;
    for (int e : star_[v])
      if (g_.edge_chain[e] >= 0) return false;
    auto at = [&](int k) { return face[k] < 0 ? entry : g_.points[face[k]]; };
    const Eigen::Vector2d u = (at((i + n - 1) % n) - g_.points[v]).normalized();
    const Eigen::Vector2d w = (at((i + 1) % n) - g_.points[v]).normalized();
    return u.dot(w) < -straight_cos_;
  }

  // The line from the T-junction at corner i of face f, or none.
  std::optional<Line> trace(int f, int i) const {
    Line line;
    line.start = faces_[f][i];
    std::vector<int> face = faces_[f];
    Eigen::Vector2d entry = g_.points[line.start];
    int at = i;  // the entry's corner in `face`
    for (int crossed = 0; crossed < options_.max_faces; ++crossed) {
      const int n = static_cast<int>(face.size());
      auto p = [&](int k) { return face[(at + k) % n]; };
      auto point = [&](int k) { return p(k) < 0 ? entry : g_.points[p(k)]; };
      int straights = 0;
      for (int k = 0; k < n; ++k) straights += straight(face, k, entry);
      if (n == 6 && straights == 2 && p(3) >= 0 && straight(face, (at + 3) % 6, entry)) {
        if ((point(3) - entry).norm() < options_.min_length) return std::nullopt;
        line.end = p(3);
        return line;  // meets the T-junction facing it
      }
      if (n != 5 || straights != 1) return std::nullopt;
      // The entry splits its side at fraction t; the line leaves through the
      // opposite side p(2) -> p(3) (reversed) at the same fraction.
      const double before = (entry - point(4)).norm(), after = (point(1) - entry).norm();
      const double t = after / (before + after);
      const Eigen::Vector2d exit = point(2) + t * (point(3) - point(2));
      if ((exit - point(2)).norm() < options_.min_length || (exit - point(3)).norm() < options_.min_length ||
          (exit - entry).norm() < options_.min_length)
        return std::nullopt;
      const int a = p(2), b = p(3);
      line.splits.push_back({a, b, exit});
      const int e = edge_of_.at(key(a, b));
      if (g_.edge_chain[e] >= 0) {
        if (!supported_[g_.edge_chain[e]]) return std::nullopt;
        return line;  // ends on a supported boundary
      }
      const auto next = face_of_.find(directed(b, a));
      if (next == face_of_.end()) return std::nullopt;
      // The next face, with the exit point (-1) between b and a.
      const std::vector<int>& old = faces_[next->second];
      face.clear();
      for (int v : old) {
        face.push_back(v);
        if (v == b) at = static_cast<int>(face.size()), face.push_back(-1);
      }
      entry = exit;
    }
    return std::nullopt;
  }

  // Adds the line if it keeps the graph planar with positive faces.
  bool apply(const Line& line) {
    const PlanGraph before = g_;
    std::vector<int> path = {line.start};
    std::vector<int> affected;
    for (const Line::Split& s : line.splits) {
      const int e = edge_of_.at(key(s.a, s.b));
      const int m = static_cast<int>(g_.points.size());
      g_.points.push_back(s.point);
      g_.corner.push_back(0);
      const auto old = g_.edges[e];
      g_.edges[e] = {old[0], m};
      g_.edges.push_back({m, old[1]});
      g_.edge_chain.push_back(g_.edge_chain[e]);
      g_.edge_side.push_back(g_.edge_side[e]);
      affected.push_back(e);
      affected.push_back(static_cast<int>(g_.edges.size()) - 1);
      path.push_back(m);
    }
    if (line.end >= 0) path.push_back(line.end);
    for (size_t k = 0; k + 1 < path.size(); ++k) {
      g_.edges.push_back({path[k], path[k + 1]});
      g_.edge_chain.push_back(-1);
      g_.edge_side.push_back(0);
      affected.push_back(static_cast<int>(g_.edges.size()) - 1);
    }
    const std::vector<char> alive(g_.edges.size(), 1);
    if (alive_edges_planar(g_.points, g_.edges, alive, affected)) {
      PlanarFaces faces = trace_planar_faces(g_);
      if (faces.nonpositive_faces == 0 && faces.nonsimple_faces == 0 && faces.components == 1) {
        faces_ = std::move(faces.faces);  // the next line starts from these
        faces_traced_ = true;
        return true;
      }
    }
    g_ = before;
    return false;
  }

  PlanGraph& g_;
  const std::vector<char>& supported_;
  TJunctionOptions options_;
  double straight_cos_;
  std::vector<std::vector<int>> faces_;
  bool faces_traced_ = false;  // faces_ already traced on g_ as it is (by the last apply)
  // Looked up by key only (rebuilt for every line: hashed, not sorted).
  std::unordered_map<std::uint64_t, int> edge_of_;  // undirected edge -> its index
  std::unordered_map<std::uint64_t, int> face_of_;  // directed edge -> the face it bounds CCW
  std::vector<std::vector<int>> star_;
  std::set<int> tried_;
};

}  // namespace

TJunctionLines continue_t_junction_lines(PlanGraph& graph, const std::vector<char>& supported,
                                         const TJunctionOptions& options) {
  TJunctionLines out;
  Continuer continuer(graph, supported, options);
  while (continuer.continue_one(out)) {
  }
  return out;
}

}  // namespace voussoir
