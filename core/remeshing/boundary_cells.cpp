#include "core/remeshing/boundary_cells.h"

#include "core/remeshing/planar_faces.h"
#include "core/remeshing/segment_crossings.h"

#include <algorithm>
#include <map>
#include <utility>

namespace voussoir {

namespace {

// Vertices merged into others (keeping the other's position) and edges
// removed: every operation of the clean-up is one of these.
struct Operation {
  std::vector<std::pair<int, int>> merges;  // (vertex, into)
  std::vector<int> removed_edges;
  std::vector<int> touched;  // vertices whose faces the choice looked at
  int kind = 0;  // 0 collapse, 1 join, 2 dissolve
};

// What the faces and chains say about the graph, for choosing operations.
struct GraphView {
  explicit GraphView(const PlanGraph& g) : star(incident_edges(g)), boundary_chain(g.points.size(), -1),
                                           on_interior_chain(g.points.size(), 0) {
    for (size_t e = 0; e < g.edges.size(); ++e) {
      edge_of[key(g.edges[e][0], g.edges[e][1])] = static_cast<int>(e);
      for (int v : g.edges[e]) {
        if (g.edge_chain[e] < 0) continue;
        if (g.edge_side[e] == 0) on_interior_chain[v] = 1;
        else if (boundary_chain[v] == -1) boundary_chain[v] = g.edge_chain[e];
        else if (boundary_chain[v] != g.edge_chain[e]) boundary_chain[v] = -2;  // where two chains meet
      }
    }
    faces = trace_planar_faces(g).faces;
    for (size_t f = 0; f < faces.size(); ++f)
      for (size_t k = 0; k < faces[f].size(); ++k)
        face_of[{faces[f][k], faces[f][(k + 1) % faces[f].size()]}] = static_cast<int>(f);
  }
  static std::pair<int, int> key(int a, int b) { return {std::min(a, b), std::max(a, b)}; }
  int edge(int a, int b) const {
    const auto it = edge_of.find(key(a, b));
    return it == edge_of.end() ? -1 : it->second;
  }
  // The interior face on the left of a -> b, or -1.
  int face_left(int a, int b) const {
    const auto it = face_of.find({a, b});
    return it == face_of.end() ? -1 : it->second;
  }
  std::vector<std::vector<int>> star;
  std::vector<int> boundary_chain;  // the boundary chain through a vertex, -1 none, -2 two
  std::vector<char> on_interior_chain;
  std::vector<std::vector<int>> faces;
  std::map<std::pair<int, int>, int> edge_of, face_of;
};

// A boundary-chain vertex that may leave its chain: not a corner, on one
// boundary chain and no interior one, of degree `degree`.
bool removable_chain_vertex(const PlanGraph& g, const GraphView& view, int v, size_t degree) {
  return !g.corner[v] && view.boundary_chain[v] >= 0 && !view.on_interior_chain[v] && view.star[v].size() == degree;
}

// The chain neighbour of v other than `not_this`.
int other_chain_neighbour(const PlanGraph& g, const GraphView& view, int v, int not_this) {
  for (int e : view.star[v]) {
    const int w = g.edges[e][0] == v ? g.edges[e][1] : g.edges[e][0];
    if (g.edge_chain[e] >= 0 && w != not_this) return w;
  }
  return -1;
}

// The operation for boundary triangle `f`, if any (see the header).
bool triangle_operation(const PlanGraph& g, const GraphView& view, int f, double max_move, Operation& op,
                        std::vector<char>& used_face) {
  const std::vector<int>& t = view.faces[f];
  for (int k = 0; k < 3; ++k) {
    const int p = t[k], q = t[(k + 1) % 3], r = t[(k + 2) % 3];
    const int pq = view.edge(p, q), qr = view.edge(q, r), rp = view.edge(r, p);
    if (pq < 0 || g.edge_chain[pq] < 0 || g.edge_side[pq] == 0) continue;
    if (g.edge_chain[qr] >= 0 || g.edge_chain[rp] >= 0 || g.corner[r] || view.boundary_chain[r] != -1 ||
        view.on_interior_chain[r])
      return false;
    // Faces across r-p and q-r (the triangle runs p -> q -> r).
    const int a = view.face_left(p, r), b = view.face_left(r, q);
    if (a < 0 || b < 0 || used_face[a] || used_face[b]) return false;
    const size_t na = view.faces[a].size(), nb = view.faces[b].size();
    const bool p_leaves = removable_chain_vertex(g, view, p, 3), q_leaves = removable_chain_vertex(g, view, q, 3);
    const bool p_moves = !g.corner[p] && view.boundary_chain[p] >= 0 && !view.on_interior_chain[p];
    const bool q_moves = !g.corner[q] && view.boundary_chain[q] >= 0 && !view.on_interior_chain[q];
    // r onto `target` (p or q): the face across r-target loses r. The other
    // end keeps its corner in the other face if it has another interior
    // edge; if not, it goes onto `target` too (it would be a straight corner
    // there) and that face loses it.
    auto onto = [&](int target, int other, size_t loses_r, size_t loses_other, bool other_moves, int e_target) {
      if ((g.points[r] - g.points[target]).norm() > max_move || loses_r < 5) return false;
      if (view.star[other].size() >= 4) {
        op.merges = {{r, target}};
        op.removed_edges = {e_target};
      } else if (other_moves && loses_other >= 5) {
        op.merges = {{r, target}, {other, target}};
        op.removed_edges = {pq, qr, rp};
      } else {
        return false;
      }
      op.kind = 0;
      return true;
    };
    const bool p_first = (g.points[r] - g.points[p]).norm() <= (g.points[r] - g.points[q]).norm();
    const bool moved = p_first ? onto(p, q, na, nb, q_moves, rp) || onto(q, p, nb, na, p_moves, qr)
                               : onto(q, p, nb, na, p_moves, qr) || onto(p, q, na, nb, q_moves, rp);
    if (!moved && ((na == 4 && p_leaves) || (nb == 4 && q_leaves))) {
      // Joined to the quad, which stays a quad.
      const bool across_rp = na == 4 && p_leaves;
      op.merges = {{across_rp ? p : q, across_rp ? q : p}};
      op.removed_edges = {across_rp ? rp : qr};
      op.kind = 1;
    } else if (!moved) {
      return false;
    }
    op.touched = {p, q, r};
    used_face[f] = used_face[a] = used_face[b] = 1;
    return true;
  }
  return false;
}

// The operations of one round, on disjoint faces and vertices.
std::vector<Operation> choose_operations(const PlanGraph& g, const GraphView& view, double max_move) {
  std::vector<Operation> ops;
  std::vector<char> used_face(view.faces.size(), 0), used_vertex(g.points.size(), 0);
  auto vertices_free = [&](const Operation& op) {
    for (int v : op.touched)
      if (used_vertex[v]) return false;
    return true;
  };
  auto take = [&](Operation op) {
    for (int v : op.touched) used_vertex[v] = 1;
    ops.push_back(std::move(op));
  };
  for (size_t v = 0; v < g.points.size(); ++v) {
    const int u = static_cast<int>(v);
    if (!removable_chain_vertex(g, view, u, 2)) continue;
    const int e0 = view.star[v][0], e1 = view.star[v][1];
    if (g.edge_chain[e0] < 0 || g.edge_chain[e1] < 0 || g.edge_side[e0] == 0 || g.edge_side[e1] == 0) continue;
    const int w = g.edges[e0][0] == u ? g.edges[e0][1] : g.edges[e0][0];
    const int x = other_chain_neighbour(g, view, u, w);
    // The face v bends must stay a polygon of four or more corners.
    int f = view.face_left(w, u);
    if (f < 0) f = view.face_left(u, w);
    if (x < 0 || f < 0 || used_face[f] || view.faces[f].size() < 5) continue;
    Operation op;
    op.merges = {{u, w}};
    op.touched = {u, w, x};
    op.kind = 2;
    if (vertices_free(op)) {
      used_face[f] = 1;
      take(op);
    }
  }
  for (size_t f = 0; f < view.faces.size(); ++f) {
    if (view.faces[f].size() != 3 || used_face[f]) continue;
    Operation op;
    std::vector<char> faces_before = used_face;
    if (!triangle_operation(g, view, static_cast<int>(f), max_move, op, used_face)) continue;
    if (vertices_free(op)) take(op);
    else used_face = std::move(faces_before);
  }
  return ops;
}

// Applies the operations one by one on `g`, each undone if an edge it moved
// would cross, touch or overlap another; then drops the merged vertices.
void apply_operations(PlanGraph& g, const std::vector<Operation>& ops, BoundaryCellCounts& counts) {
  std::vector<char> alive(g.edges.size(), 1);
  std::vector<std::vector<int>> star = incident_edges(g);
  std::vector<int> into(g.points.size());
  for (size_t v = 0; v < into.size(); ++v) into[v] = static_cast<int>(v);
  for (const Operation& op : ops) {
    const std::vector<std::array<int, 2>> edges_before = g.edges;
    const std::vector<char> alive_before = alive;
    for (int e : op.removed_edges) alive[e] = 0;
    std::vector<int> moved;
    for (const auto& m : op.merges) {
      for (int e : star[m.first]) {
        if (!alive[e]) continue;
        for (int& end : g.edges[e])
          if (end == m.first) end = m.second;
        moved.push_back(e);
      }
    }
    // Loops go; of repeated edges the chain edge stays.
    std::map<std::pair<int, int>, int> seen;
    for (const auto& m : op.merges)
      for (int e : star[m.second]) moved.push_back(e);
    std::sort(moved.begin(), moved.end(), [&](int a, int b) { return g.edge_chain[a] > g.edge_chain[b] || (g.edge_chain[a] == g.edge_chain[b] && a < b); });
    moved.erase(std::unique(moved.begin(), moved.end()), moved.end());
    std::vector<int> affected;
    for (int e : moved) {
      if (!alive[e]) continue;
      const int a = g.edges[e][0], b = g.edges[e][1];
      if (a == b || !seen.emplace(std::make_pair(std::min(a, b), std::max(a, b)), e).second) {
        alive[e] = 0;
        continue;
      }
      affected.push_back(e);
    }
    std::vector<std::array<int, 2>> live;
    std::vector<int> index(g.edges.size(), -1), only;
    for (size_t e = 0; e < g.edges.size(); ++e)
      if (alive[e]) index[e] = static_cast<int>(live.size()), live.push_back(g.edges[e]);
    for (int e : affected) only.push_back(index[e]);
    if (!crossing_edge_pairs(g.points, live, only).empty()) {
      g.edges = edges_before;
      alive = alive_before;
      ++counts.refused;
      continue;
    }
    for (const auto& m : op.merges) {
      into[m.first] = m.second;
      for (int e : star[m.first]) star[m.second].push_back(e);
      star[m.first].clear();
    }
    (op.kind == 0 ? counts.triangles_collapsed : op.kind == 1 ? counts.triangles_joined : counts.vertices_dissolved)++;
  }
  // Compact: only vertices that kept their identity, only live edges.
  PlanGraph out;
  std::vector<int> renumber(g.points.size(), -1);
  for (size_t v = 0; v < g.points.size(); ++v)
    if (into[v] == static_cast<int>(v)) {
      renumber[v] = static_cast<int>(out.points.size());
      out.points.push_back(g.points[v]);
      out.corner.push_back(g.corner[v]);
    }
  for (size_t e = 0; e < g.edges.size(); ++e)
    if (alive[e]) {
      out.edges.push_back({renumber[g.edges[e][0]], renumber[g.edges[e][1]]});
      out.edge_chain.push_back(g.edge_chain[e]);
      out.edge_side.push_back(g.edge_side[e]);
    }
  g = std::move(out);
}

}  // namespace

BoundaryCellCounts clean_boundary_cells(PlanGraph& graph, double max_move) {
  BoundaryCellCounts counts;
  // Each round works on disjoint cells; a few rounds reach what the first
  // one's choices left next to each other.
  for (int round = 0; round < 6; ++round) {
    const GraphView view(graph);
    const std::vector<Operation> ops = choose_operations(graph, view, max_move);
    if (ops.empty()) break;
    const int before = counts.triangles_collapsed + counts.triangles_joined + counts.vertices_dissolved;
    apply_operations(graph, ops, counts);
    if (counts.triangles_collapsed + counts.triangles_joined + counts.vertices_dissolved == before) break;
  }
  return counts;
}

}  // namespace voussoir
