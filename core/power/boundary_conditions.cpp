#include "core/power/boundary_conditions.h"

#include <Eigen/Dense>
#include <cmath>

#include "core/cross2.h"
#include "core/input_error.h"

namespace voussoir {
namespace {

// Fits (a, b) to the bisector equations 2 c . (q - p) = |q|^2 - w_q - |p|^2 + w_p
// of consecutive vertices, then h and the misfit of the lifted points.
void fit_segment_plane(const Eigen::MatrixX2d& V, const Eigen::VectorXd& w, BoundarySegment& segment) {
  const std::vector<int>& s = segment.vertices;
  const size_t count = s.size();
  const size_t num_edges = segment.closed ? count : count - 1;
  Eigen::Matrix2d normal = Eigen::Matrix2d::Zero();
  Eigen::Vector2d rhs = Eigen::Vector2d::Zero();
  auto lifted = [&](int i) { return 0.5 * (V.row(i).squaredNorm() - w(i)); };
  for (size_t k = 0; k < num_edges; ++k) {
    const int p = s[k], q = s[(k + 1) % count];
    const Eigen::Vector2d row = (V.row(q) - V.row(p)).transpose();
    const double value = lifted(q) - lifted(p);  // c . (q - p) = lifted(q) - lifted(p)
    const double scale = 1.0 / row.squaredNorm();  // equations of equal weight per unit edge
    normal += scale * row * row.transpose();
    rhs += scale * row * value;
  }
  const Eigen::Vector2d c = normal.ldlt().solve(rhs);
  segment.a = c.x();
  segment.b = c.y();
  double offset_sum = 0;
  for (int i : s) offset_sum += lifted(i) - c.dot(V.row(i).transpose());
  segment.h = offset_sum / static_cast<double>(count);
  segment.plane_misfit = 0;
  for (int i : s)
    segment.plane_misfit =
        std::max(segment.plane_misfit, std::abs(lifted(i) - c.dot(V.row(i).transpose()) - segment.h));
}

}  // namespace

double weight_on_segment_plane(const Eigen::Vector2d& p, double a, double b, double h) {
  return p.squaredNorm() - 2 * (a * p.x() + b * p.y() + h);
}

std::vector<BoundaryLoop> boundary_loops(const Eigen::MatrixX2d& V, const TriangleEdgeTopology& topology) {
  // Outgoing boundary halfedges (domain on the left) per vertex.
  std::vector<std::vector<int>> outgoing(static_cast<size_t>(V.rows()));
  std::vector<int> head;  // per boundary halfedge: its end vertex
  std::vector<int> tail;
  for (Eigen::Index e = 0; e < topology.edges.rows(); ++e) {
    if (!topology.is_boundary(e)) continue;
    const int i = topology.edges(e, 0), j = topology.edges(e, 1);
    const bool left = topology.edge_triangles(e, 0) >= 0;  // triangle lists i then j: traverse i -> j
    const int from = left ? i : j, to = left ? j : i;
    outgoing[static_cast<size_t>(from)].push_back(static_cast<int>(head.size()));
    tail.push_back(from);
    head.push_back(to);
  }
  std::vector<bool> used(head.size(), false);
  std::vector<BoundaryLoop> loops;
  for (size_t start = 0; start < head.size(); ++start) {
    if (used[start]) continue;
    BoundaryLoop loop;
    int h = static_cast<int>(start);
    while (h >= 0 && !used[static_cast<size_t>(h)]) {
      used[static_cast<size_t>(h)] = true;
      loop.vertices.push_back(tail[static_cast<size_t>(h)]);
      int next = -1;
      for (int candidate : outgoing[static_cast<size_t>(head[static_cast<size_t>(h)])])
        if (!used[static_cast<size_t>(candidate)]) { next = candidate; break; }
      h = next;
    }
    double area = 0;
    for (size_t k = 0; k < loop.vertices.size(); ++k) {
      const Eigen::Vector2d p = V.row(loop.vertices[k]).transpose();
      const Eigen::Vector2d q = V.row(loop.vertices[(k + 1) % loop.vertices.size()]).transpose();
      area += 0.5 * cross2(p, q);
    }
    loop.outer = area > 0;
    loops.push_back(std::move(loop));
  }
  return loops;
}

BoundaryConditions boundary_conditions(const Eigen::MatrixX2d& V, const Eigen::VectorXd& w,
                                       const TriangleEdgeTopology& topology, const std::vector<bool>& supported,
                                       const std::string& source) {
  BoundaryConditions conditions;
  conditions.loops = boundary_loops(V, topology);
  conditions.kind.assign(static_cast<size_t>(V.rows()), BoundaryVertexKind::Interior);
  conditions.edge_segment.assign(static_cast<size_t>(topology.edges.rows()), -1);

  for (size_t l = 0; l < conditions.loops.size(); ++l) {
    const std::vector<int>& loop = conditions.loops[l].vertices;
    const size_t count = loop.size();
    for (size_t k = 0; k < count; ++k) {
      const int previous = loop[(k + count - 1) % count], vertex = loop[k], next = loop[(k + 1) % count];
      const Eigen::Vector2d in = (V.row(vertex) - V.row(previous)).transpose();
      const Eigen::Vector2d out = (V.row(next) - V.row(vertex)).transpose();
      // Left turn or straight (within round-off): outside angle >= pi, convex.
      const bool concave = cross2(in, out) < -1e-12 * in.norm() * out.norm();
      conditions.kind[static_cast<size_t>(vertex)] = concave ? BoundaryVertexKind::Concave : BoundaryVertexKind::Convex;
      if (!concave && !supported[static_cast<size_t>(vertex)])
        throw InputError(source, "vertices[" + std::to_string(vertex) + "]",
                         "unsupported convex boundary vertex " + std::to_string(vertex) + " (on the " +
                             (conditions.loops[l].outer ? std::string("outer boundary") : std::string("boundary of a hole")) +
                             "): the outside angle there is at least 180 degrees, so compression-only forces cannot "
                             "hold it in horizontal equilibrium (Liu et al. 2013 Sec. 3.4)",
                         "add " + std::to_string(vertex) +
                             " to \"supports\", or move it so that the boundary is concave (bends into the domain) there");
    }
    // Segments: runs of unsupported vertices between supported ones.
    std::vector<size_t> supported_positions;
    for (size_t k = 0; k < count; ++k)
      if (supported[static_cast<size_t>(loop[k])]) supported_positions.push_back(k);
    if (supported_positions.size() == count) continue;
    if (supported_positions.size() < 2) {
      BoundarySegment segment;
      segment.closed = true;
      segment.fitted = true;
      const size_t first = supported_positions.empty() ? 0 : supported_positions[0];
      for (size_t k = 0; k < count; ++k) segment.vertices.push_back(loop[(first + k) % count]);
      conditions.segments.push_back(std::move(segment));
    } else {
      for (size_t s = 0; s < supported_positions.size(); ++s) {
        const size_t begin = supported_positions[s];
        const size_t end = supported_positions[(s + 1) % supported_positions.size()];
        const size_t length = (end + count - begin) % count;  // edges from begin to end
        if (length < 2) continue;                            // adjacent supports: no unsupported vertex between
        BoundarySegment segment;
        segment.fitted = true;
        for (size_t k = 0; k <= length; ++k) segment.vertices.push_back(loop[(begin + k) % count]);
        conditions.segments.push_back(std::move(segment));
      }
    }
  }

  // Which boundary edges belong to which segment.
  std::vector<std::vector<std::pair<int, int>>> boundary_edges_of(static_cast<size_t>(V.rows()));
  for (Eigen::Index e = 0; e < topology.edges.rows(); ++e)
    if (topology.is_boundary(e)) {
      boundary_edges_of[static_cast<size_t>(topology.edges(e, 0))].emplace_back(topology.edges(e, 1), static_cast<int>(e));
    }
  auto find_edge = [&](int a, int b) {
    const int lo = std::min(a, b), hi = std::max(a, b);
    for (const auto& [other, e] : boundary_edges_of[static_cast<size_t>(lo)])
      if (other == hi) return e;
    return -1;
  };
  for (size_t k = 0; k < conditions.segments.size(); ++k) {
    BoundarySegment& segment = conditions.segments[k];
    fit_segment_plane(V, w, segment);
    conditions.max_plane_misfit = std::max(conditions.max_plane_misfit, segment.plane_misfit);
    const size_t count = segment.vertices.size();
    const size_t num_edges = segment.closed ? count : count - 1;
    for (size_t j = 0; j < num_edges; ++j) {
      const int e = find_edge(segment.vertices[j], segment.vertices[(j + 1) % count]);
      if (e >= 0) conditions.edge_segment[static_cast<size_t>(e)] = static_cast<int>(k);
    }
  }
  return conditions;
}

}  // namespace voussoir
