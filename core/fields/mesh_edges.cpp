#include "core/fields/mesh_edges.h"

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "core/input_error.h"

namespace voussoir {

MeshEdges mesh_edges(const Eigen::MatrixX3i& triangles, Eigen::Index vertex_count) {
  const Eigen::Index T = triangles.rows();
  // key: (min vertex, max vertex), value: 3 t + k, the half-edge opposite corner k.
  std::vector<std::pair<std::uint64_t, std::int64_t>> half_edges;
  half_edges.reserve(3 * T);
  for (Eigen::Index t = 0; t < T; ++t)
    for (int k = 0; k < 3; ++k) {
      const std::uint64_t a = triangles(t, (k + 1) % 3), b = triangles(t, (k + 2) % 3);
      half_edges.emplace_back((std::min(a, b) << 32) | std::max(a, b), 3 * t + k);
    }
  std::sort(half_edges.begin(), half_edges.end());

  MeshEdges edges;
  edges.triangle_edges.resize(T, 3);
  edges.boundary_vertex = Eigen::Array<bool, Eigen::Dynamic, 1>::Constant(vertex_count, false);
  std::vector<Eigen::Vector2i> vertices, faces;
  for (size_t i = 0; i < half_edges.size();) {
    size_t j = i;
    while (j < half_edges.size() && half_edges[j].first == half_edges[i].first) ++j;
    const int a = static_cast<int>(half_edges[i].first >> 32), b = static_cast<int>(half_edges[i].first & 0xffffffffu);
    if (j - i > 2)
      throw InputError("plan mesh", "edge (" + std::to_string(a) + ", " + std::to_string(b) + ")",
                       "is shared by " + std::to_string(j - i) + " triangles", "give a manifold triangle mesh");
    Eigen::Vector2i sides(-1, -1);
    for (size_t h = i; h < j; ++h) {
      const Eigen::Index t = half_edges[h].second / 3;
      const int k = static_cast<int>(half_edges[h].second % 3);
      const bool forward = triangles(t, (k + 1) % 3) == a;  // a -> b counter-clockwise in t: t is on the left
      int& side = sides[forward ? 0 : 1];
      if (side >= 0)
        throw InputError("plan mesh", "edge (" + std::to_string(a) + ", " + std::to_string(b) + ")",
                         "is run the same way by two triangles", "orient every triangle counter-clockwise");
      side = static_cast<int>(t);
      edges.triangle_edges(t, k) = static_cast<int>(vertices.size());
    }
    if (sides[0] < 0 || sides[1] < 0) edges.boundary_vertex[a] = edges.boundary_vertex[b] = true;
    vertices.emplace_back(a, b);
    faces.push_back(sides);
    i = j;
  }
  edges.vertices.resize(static_cast<Eigen::Index>(vertices.size()), 2);
  edges.faces.resize(static_cast<Eigen::Index>(faces.size()), 2);
  for (size_t e = 0; e < vertices.size(); ++e) {
    edges.vertices.row(static_cast<Eigen::Index>(e)) = vertices[e].transpose();
    edges.faces.row(static_cast<Eigen::Index>(e)) = faces[e].transpose();
  }
  return edges;
}

int find_edge(const MeshEdges& edges, int a, int b) {
  if (a > b) std::swap(a, b);
  Eigen::Index lo = 0, hi = edges.vertices.rows();
  while (lo < hi) {
    const Eigen::Index mid = (lo + hi) / 2;
    const int x = edges.vertices(mid, 0), y = edges.vertices(mid, 1);
    if (x < a || (x == a && y < b)) lo = mid + 1;
    else hi = mid;
  }
  return lo < edges.vertices.rows() && edges.vertices(lo, 0) == a && edges.vertices(lo, 1) == b ? static_cast<int>(lo) : -1;
}

}  // namespace voussoir
