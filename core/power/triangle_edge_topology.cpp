#include "core/power/triangle_edge_topology.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

namespace voussoir {

TriangleEdgeTopology triangle_edge_topology(const Eigen::MatrixX3i& F, int num_vertices) {
  // Edges are found in per-vertex buckets of their higher endpoint (no
  // hashing, three allocations): live weight edits rebuild this after flips.
  // Numbered in order of first appearance over the triangles' corners.
  TriangleEdgeTopology topology;
  const Eigen::Index corners = F.rows() * 3;
  std::vector<int> bucket_start(static_cast<size_t>(num_vertices) + 1, 0);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int c = 0; c < 3; ++c) {
      const int a = F(f, (c + 1) % 3), b = F(f, (c + 2) % 3);
      if (a < 0 || b < 0 || a >= num_vertices || b >= num_vertices)
        throw std::invalid_argument("triangle " + std::to_string(f) + " has a vertex index outside 0.." +
                                    std::to_string(num_vertices - 1));
      ++bucket_start[static_cast<size_t>(std::min(a, b)) + 1];
    }
  for (int v = 0; v < num_vertices; ++v) bucket_start[v + 1] += bucket_start[v];
  std::vector<int> bucket_end(bucket_start.begin(), bucket_start.end() - 1);
  std::vector<int> bucket_other(static_cast<size_t>(corners)), bucket_edge(static_cast<size_t>(corners));
  // At most 3F edges; trimmed below.
  topology.edges.resize(corners, 2);
  topology.edge_triangles.setConstant(corners, 2, -1);
  topology.edge_opposite.setConstant(corners, 2, -1);
  topology.triangle_edges.resize(F.rows(), 3);
  Eigen::Index count = 0;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    for (int c = 0; c < 3; ++c) {
      const int a = F(f, (c + 1) % 3), b = F(f, (c + 2) % 3), apex = F(f, c);
      const int lo = std::min(a, b), hi = std::max(a, b);
      int e = -1;
      for (int k = bucket_start[lo]; k < bucket_end[lo]; ++k)
        if (bucket_other[k] == hi) { e = bucket_edge[k]; break; }
      if (e < 0) {
        e = static_cast<int>(count++);
        topology.edges.row(e) << lo, hi;
        bucket_other[bucket_end[lo]] = hi;
        bucket_edge[bucket_end[lo]++] = e;
      }
      const int side = (a == lo) ? 0 : 1;  // a->b is CCW in f: f is left of lo->hi iff a == lo
      if (topology.edge_triangles(e, side) >= 0)
        throw std::invalid_argument("edge (" + std::to_string(lo) + ", " + std::to_string(hi) +
                                    ") has two triangles on one side: the mesh is non-manifold or not "
                                    "consistently counter-clockwise");
      topology.edge_triangles(e, side) = static_cast<int>(f);
      topology.edge_opposite(e, side) = apex;
      topology.triangle_edges(f, c) = e;
    }
  }
  topology.edges.conservativeResize(count, 2);
  topology.edge_triangles.conservativeResize(count, 2);
  topology.edge_opposite.conservativeResize(count, 2);
  return topology;
}

}  // namespace voussoir
