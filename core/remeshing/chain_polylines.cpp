#include "core/remeshing/chain_polylines.h"

#include "core/input_error.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>

namespace voussoir {

namespace {

using DirectedEdge = std::pair<int, int>;

// Sorted lists of directed mesh edges: the boundary ones (domain on the
// left) and the interior ones (both directions).
struct MeshEdges {
  std::vector<DirectedEdge> boundary, interior;
  bool is_boundary(int a, int b) const { return std::binary_search(boundary.begin(), boundary.end(), DirectedEdge{a, b}); }
  bool is_interior(int a, int b) const { return std::binary_search(interior.begin(), interior.end(), DirectedEdge{a, b}); }
  size_t boundary_index(int a, int b) const {
    return std::lower_bound(boundary.begin(), boundary.end(), DirectedEdge{a, b}) - boundary.begin();
  }
};

// The directed edges in sorted order, by a counting sort on the first vertex
// and a sort of each vertex's few heads (the order std::sort of all pairs
// gives), and each edge's reverse looked up among its head's out-edges.
MeshEdges mesh_edges(const PlanTriangleMesh& mesh) {
  const Eigen::Index nv = mesh.vertices.rows();
  std::vector<int> start(static_cast<size_t>(nv) + 1, 0);
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t)
    for (int k = 0; k < 3; ++k) ++start[mesh.triangles(t, k) + 1];
  for (size_t v = 1; v < start.size(); ++v) start[v] += start[v - 1];
  std::vector<int> head(start.back()), fill(start.begin(), start.end() - 1);
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t)
    for (int k = 0; k < 3; ++k) head[fill[mesh.triangles(t, k)]++] = mesh.triangles(t, (k + 1) % 3);
  for (Eigen::Index v = 0; v < nv; ++v) std::sort(head.begin() + start[v], head.begin() + start[v + 1]);
  MeshEdges out;
  for (Eigen::Index a = 0; a < nv; ++a)
    for (int k = start[a]; k < start[a + 1]; ++k) {
      const int b = head[k];
      const bool reverse = std::binary_search(head.begin() + start[b], head.begin() + start[b + 1], static_cast<int>(a));
      (reverse ? out.interior : out.boundary).emplace_back(static_cast<int>(a), b);
    }
  return out;
}

int count_boundary_loops(const std::vector<DirectedEdge>& boundary) {
  std::map<int, int> next;
  for (const auto& e : boundary) next[e.first] = e.second;
  std::set<int> seen;
  int loops = 0;
  for (const auto& [start, unused] : next) {
    if (seen.count(start)) continue;
    ++loops;
    for (int v = start; !seen.count(v) && next.count(v); v = next[v]) seen.insert(v);
  }
  return loops;
}

std::string chain_name(size_t c) { return "chains[" + std::to_string(c) + "]"; }

// Side of the domain along chain c (+1 left, -1 right, 0 for features).
int chain_side(const ConstraintChain& chain, size_t c, const MeshEdges& edges, std::vector<char>& covered) {
  const size_t n = chain.vertices.size(), segments = chain.closed ? n : n - 1;
  int side = 0;
  for (size_t k = 0; k < segments; ++k) {
    const int a = chain.vertices[k], b = chain.vertices[(k + 1) % n];
    const int here = edges.is_boundary(a, b) ? 1 : edges.is_boundary(b, a) ? -1 : 0;
    const std::string where = chain_name(c) + ".vertices[" + std::to_string(k) + "]";
    if (here == 0 && !edges.is_interior(a, b))
      throw InputError("constraint chains", where, "vertices " + std::to_string(a) + " and " + std::to_string(b) +
                       " are not joined by a mesh edge", "list chain vertices along mesh edges");
    if (chain.kind == ConstraintKind::Feature) {
      if (here != 0)
        throw InputError("constraint chains", where, "a feature chain runs along the boundary",
                         "mark boundary stretches as open or supported edges");
      continue;
    }
    if (here == 0 || (side != 0 && here != side))
      throw InputError("constraint chains", where, "an open or supported chain leaves the boundary",
                       "split boundary loops into chains of consecutive boundary edges");
    side = here;
    covered[here > 0 ? edges.boundary_index(a, b) : edges.boundary_index(b, a)] = 1;
  }
  return side;
}

void add_corners(const ConstraintChain& chain, const std::vector<Eigen::Vector2d>& points,
                 std::vector<Eigen::Vector2d>& corners) {
  if (!chain.closed) {
    corners.push_back(points.front());
    corners.push_back(points.back());
  }
  const size_t n = chain.vertices.size();
  for (size_t k = 0; k < n; ++k) {
    if (!chain.closed && (k == 0 || k + 1 == n)) continue;
    const Eigen::Vector2d a = points[(k + n - 1) % n], b = points[k], c = points[(k + 1) % n];
    const Eigen::Vector2d u = (b - a).normalized(), v = (c - b).normalized();
    if (u.dot(v) < std::cos(M_PI / 6)) corners.push_back(b);
  }
}

}  // namespace

ChainPolylines chain_polylines(const PlanTriangleMesh& mesh, const std::vector<ConstraintChain>& chains) {
  check_triangle_vertex_indices(mesh);  // mesh_edges indexes by vertex
  const MeshEdges edges = mesh_edges(mesh);
  ChainPolylines out;
  out.boundary_loops = count_boundary_loops(edges.boundary);
  std::vector<char> covered(edges.boundary.size(), 0);
  for (size_t c = 0; c < chains.size(); ++c) {
    const ConstraintChain& chain = chains[c];
    if (chain.vertices.size() < 2 || (chain.closed && chain.vertices.size() < 3))
      throw InputError("constraint chains", chain_name(c), "has too few vertices",
                       "give at least two vertices (three for a closed chain)");
    for (int v : chain.vertices)
      if (v < 0 || v >= mesh.vertices.rows())
        throw InputError("constraint chains", chain_name(c), "refers to vertex " + std::to_string(v) +
                         " out of range", "use vertex indices of the plan mesh");
    ArrangedPolyline line;
    line.chain = static_cast<int>(c);
    line.side = chain_side(chain, c, edges, covered);
    for (int v : chain.vertices) line.points.push_back(mesh.vertices.row(v).transpose());
    add_corners(chain, line.points, out.corners);
    if (chain.closed) line.points.push_back(line.points.front());
    out.polylines.push_back(std::move(line));
  }
  for (size_t b = 0; b < edges.boundary.size(); ++b) {
    const DirectedEdge& e = edges.boundary[b];
    out.perimeter += (mesh.vertices.row(e.first) - mesh.vertices.row(e.second)).norm();
    if (!covered[b])
      throw InputError("constraint chains", "boundary edge (" + std::to_string(e.first) + ", " +
                       std::to_string(e.second) + ")", "is on no open or supported chain",
                       "split every boundary loop into open-edge and supported chains that cover it");
  }
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    const Eigen::Vector2d a = mesh.vertices.row(mesh.triangles(t, 0));
    const Eigen::Vector2d b = mesh.vertices.row(mesh.triangles(t, 1));
    const Eigen::Vector2d c = mesh.vertices.row(mesh.triangles(t, 2));
    const double area = 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
    if (!(area > 0))
      throw InputError("plan mesh", "triangles[" + std::to_string(t) + "]", "is not counter-clockwise with positive area",
                       "orient every triangle counter-clockwise and drop degenerate ones");
    out.area += area;
  }
  return out;
}

}  // namespace voussoir
