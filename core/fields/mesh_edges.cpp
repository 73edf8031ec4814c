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
  // In the order std::sort of the pairs would give, made by a counting sort
  // on the smaller vertex, then a sort of each vertex's few pairs: cheaper
  // than sorting all 65k half-edges of M.
  std::vector<std::pair<std::uint64_t, std::int64_t>> half_edges(3 * static_cast<size_t>(T));
  const Eigen::Index bins = std::max<Eigen::Index>(vertex_count, triangles.size() ? triangles.maxCoeff() + 1 : 0);
  std::vector<size_t> start(static_cast<size_t>(bins) + 2, 0);
  auto smaller = [&](Eigen::Index t, int k) {
    return static_cast<size_t>(std::min(triangles(t, (k + 1) % 3), triangles(t, (k + 2) % 3)));
  };
  const bool countable = triangles.size() == 0 || triangles.minCoeff() >= 0;
  if (countable) {
    for (Eigen::Index t = 0; t < T; ++t)
      for (int k = 0; k < 3; ++k) ++start[smaller(t, k) + 1];
    for (size_t v = 1; v < start.size(); ++v) start[v] += start[v - 1];
  }
  std::vector<size_t> fill(start.begin(), start.end() - 1);
  for (Eigen::Index t = 0, h = 0; t < T; ++t)
    for (int k = 0; k < 3; ++k, ++h) {
      const std::uint64_t a = triangles(t, (k + 1) % 3), b = triangles(t, (k + 2) % 3);
      const auto pair = std::make_pair((std::min(a, b) << 32) | std::max(a, b), static_cast<std::int64_t>(3 * t + k));
      half_edges[countable ? fill[smaller(t, k)]++ : static_cast<size_t>(h)] = pair;
    }
  if (countable)
    for (size_t v = 0; v + 1 < start.size(); ++v) std::sort(half_edges.begin() + start[v], half_edges.begin() + start[v + 1]);
  else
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
