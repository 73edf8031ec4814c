#include "core/remeshing/path_straightening.h"

#include "core/remeshing/segment_crossings.h"

#include <algorithm>
#include <cstdint>
#include <unordered_map>

namespace voussoir {

namespace {

struct Path {
  std::vector<int> vertices;
  std::vector<char> kept;  // ends always kept
  int chain = -1, side = 0;  // side relative to the path's direction
};

// Paths between key vertices (degree other than 2, corners, change of chain).
std::vector<Path> split_into_paths(const PlanGraph& g) {
  const auto star = incident_edges(g);
  std::vector<char> key(g.points.size(), 0), visited(g.edges.size(), 0);
  for (size_t v = 0; v < star.size(); ++v)
    key[v] = g.corner[v] || star[v].size() != 2 ||
             g.edge_chain[star[v][0]] != g.edge_chain[star[v][1]];
  std::vector<Path> paths;
  auto walk = [&](int start, int first_edge) {
    Path path;
    path.vertices.push_back(start);
    path.chain = g.edge_chain[first_edge];
    path.side = g.edges[first_edge][0] == start ? g.edge_side[first_edge] : -g.edge_side[first_edge];
    for (int v = start, e = first_edge;;) {
      visited[e] = 1;
      v = g.edges[e][0] == v ? g.edges[e][1] : g.edges[e][0];
      path.vertices.push_back(v);
      if (key[v]) break;
      e = star[v][0] == e ? star[v][1] : star[v][0];
    }
    path.kept.assign(path.vertices.size(), 0);
    path.kept.front() = path.kept.back() = 1;
    paths.push_back(std::move(path));
  };
  for (size_t v = 0; v < star.size(); ++v)
    if (key[v])
      for (int e : star[v])
        if (!visited[e]) walk(static_cast<int>(v), e);
  for (size_t e = 0; e < g.edges.size(); ++e)  // closed loops with no key vertex
    if (!visited[e]) {
      key[g.edges[e][0]] = 1;
      walk(g.edges[e][0], static_cast<int>(e));
    }
  return paths;
}

// Keeps the middle vertex between kept vertices i < j; false if adjacent.
bool split(Path& path, size_t i, size_t j) {
  if (j <= i + 1) return false;
  path.kept[(i + j) / 2] = 1;
  return true;
}

void keep_loops_and_repeats_apart(std::vector<Path>& paths) {
  // Paths per pair of ends (looked up only).
  auto ends = [](const Path& p) {
    const auto [a, b] = std::minmax(p.vertices.front(), p.vertices.back());
    return static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32 | static_cast<std::uint32_t>(b);
  };
  std::unordered_map<std::uint64_t, int> count;
  count.reserve(paths.size());
  for (const Path& p : paths) ++count[ends(p)];
  for (Path& p : paths) {
    const size_t n = p.vertices.size() - 1;
    if (p.vertices.front() == p.vertices.back()) {
      if (n >= 3) p.kept[n / 3] = p.kept[(2 * n) / 3] = 1;
    } else if (count[ends(p)] > 1) {
      split(p, 0, n);
    }
  }
}

struct Chords {
  std::vector<std::array<int, 2>> edges;
  std::vector<std::array<size_t, 3>> origin;  // path, first and last kept position
};

Chords chords(const std::vector<Path>& paths) {
  Chords out;
  for (size_t p = 0; p < paths.size(); ++p) {
    size_t i = 0;
    for (size_t j = 1; j < paths[p].vertices.size(); ++j)
      if (paths[p].kept[j]) {
        out.edges.push_back({paths[p].vertices[i], paths[p].vertices[j]});
        out.origin.push_back({p, i, j});
        i = j;
      }
  }
  return out;
}

}  // namespace

PlanGraph straighten_paths(const PlanGraph& g, int& kept) {
  std::vector<Path> paths = split_into_paths(g);
  keep_loops_and_repeats_apart(paths);
  Chords c = chords(paths);
  for (int round = 0; round < 64; ++round) {
    const auto pairs = crossing_edge_pairs(g.points, c.edges);
    if (pairs.empty()) break;
    bool changed = false;
    for (const auto& pair : pairs)
      for (int e : pair) {
        const auto& o = c.origin[e];
        changed = split(paths[o[0]], o[1], o[2]) || changed;
      }
    if (!changed) break;  // left to the final check
    c = chords(paths);
  }
  PlanGraph out;
  out.points = g.points;
  out.corner = g.corner;
  out.edges = c.edges;
  kept = 0;
  for (size_t e = 0; e < c.edges.size(); ++e) {
    const Path& p = paths[c.origin[e][0]];
    out.edge_chain.push_back(p.chain);
    out.edge_side.push_back(p.side);
    if (c.origin[e][1] != 0) ++kept;
  }
  // Vertices no longer used stay as isolated points; drop them.
  std::vector<int> index(out.points.size(), -1);
  PlanGraph compacted;
  for (auto& e : out.edges)
    for (int& v : e) {
      if (index[v] < 0) {
        index[v] = static_cast<int>(compacted.points.size());
        compacted.points.push_back(out.points[v]);
        compacted.corner.push_back(out.corner[v]);
      }
      v = index[v];
    }
  compacted.edges = std::move(out.edges);
  compacted.edge_chain = std::move(out.edge_chain);
  compacted.edge_side = std::move(out.edge_side);
  return compacted;
}

}  // namespace voussoir
