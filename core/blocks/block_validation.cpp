#include "core/blocks/block_validation.h"

#include "core/blocks/polygon_triangulation.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "core/blocks/extrude_blocks.h"

namespace voussoir {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

Kernel::Point_3 point(const Eigen::MatrixX3d& points, int i) {
  return {points(i, 0), points(i, 1), points(i, 2)};
}

bool closed_oriented_manifold(const std::vector<std::vector<int>>& faces) {
  std::map<std::pair<int, int>, int> directed;
  for (const auto& face : faces)
    for (size_t k = 0; k < face.size(); ++k) ++directed[{face[k], face[(k + 1) % face.size()]}];
  for (const auto& [edge, count] : directed) {
    if (count != 1) return false;
    const auto reverse = directed.find({edge.second, edge.first});
    if (reverse == directed.end() || reverse->second != 1) return false;
  }
  return !directed.empty();
}

bool self_intersecting(const Eigen::MatrixX3d& points, const std::vector<std::vector<int>>& faces) {
  std::vector<std::array<int, 3>> triangles;
  for (const auto& face : faces)
    for (const auto& triangle : triangulate_polygon(points, face)) triangles.push_back(triangle);
  for (size_t i = 0; i < triangles.size(); ++i) {
    const auto& s = triangles[i];
    const Kernel::Triangle_3 ts(point(points, s[0]), point(points, s[1]), point(points, s[2]));
    if (ts.is_degenerate()) return true;
    for (size_t j = i + 1; j < triangles.size(); ++j) {
      const auto& t = triangles[j];
      std::vector<int> shared;
      for (int a : s)
        if (std::find(t.begin(), t.end(), a) != t.end()) shared.push_back(a);
      const Kernel::Triangle_3 tt(point(points, t[0]), point(points, t[1]), point(points, t[2]));
      if (shared.empty()) {
        if (CGAL::do_intersect(ts, tt)) return true;
      } else if (shared.size() == 1) {
        auto opposite = [&](const std::array<int, 3>& tri) {
          std::vector<int> rest;
          for (int a : tri)
            if (a != shared[0]) rest.push_back(a);
          return Kernel::Segment_3(point(points, rest[0]), point(points, rest[1]));
        };
        if (CGAL::do_intersect(opposite(s), tt) || CGAL::do_intersect(opposite(t), ts)) return true;
      }
    }
  }
  return false;
}

// A face as a canonical tuple: rotated to start at its smallest index.
std::vector<int> canonical(std::vector<int> face) {
  std::rotate(face.begin(), std::min_element(face.begin(), face.end()), face.end());
  return face;
}

// The faces of a block on an interface: side faces (intrados and extrados
// points) over one of the interface's edges of Q. `run_edges` holds those
// edges as sorted vertex pairs of Q; a side face of the same block over
// another edge between interface points (a small cell wrapped on two sides
// by one neighbour) is not part of this interface.
std::set<std::vector<int>> faces_on(const BlockAssembly::Block& block, const std::set<std::pair<int, int>>& run_edges,
                                    int num_vertices, bool reverse) {
  std::set<std::vector<int>> out;
  for (auto face : block.faces) {
    bool inner = false, outer = false;
    std::set<int> corners;
    for (int p : face) {
      inner = inner || p < num_vertices;
      outer = outer || p >= num_vertices;
      corners.insert(p % num_vertices);
    }
    if (!(inner && outer) || corners.size() != 2 || !run_edges.count({*corners.begin(), *corners.rbegin()})) continue;
    if (reverse) std::reverse(face.begin(), face.end());
    out.insert(canonical(face));
  }
  return out;
}

// The edges of Q along an interface polygon [in_0 .. in_m, out_m .. out_0].
std::set<std::pair<int, int>> interface_run_edges(const std::vector<int>& polygon, int num_vertices) {
  std::set<std::pair<int, int>> edges;
  for (size_t k = 0; k + 1 < polygon.size() / 2; ++k) {
    const int u = polygon[k] % num_vertices, v = polygon[k + 1] % num_vertices;
    edges.insert({std::min(u, v), std::max(u, v)});
  }
  return edges;
}

void note(BlockValidation& v, const std::string& problem) {
  if (v.first_problem.empty()) v.first_problem = problem;
}

}  // namespace

double shell_volume(const QuadSurfaceMesh& mesh, double thickness) {
  double area = 0;
  for (const auto& face : mesh.faces) area += triangulated_area(mesh.points, face);
  return thickness * area;
}

BlockValidation validate_blocks(const BlockAssembly& assembly, double shell, double volume_tolerance) {
  BlockValidation v;
  v.num_blocks = static_cast<int>(assembly.blocks.size());
  v.shell_volume = shell;
  v.min_volume = v.num_blocks ? INFINITY : 0;
  v.max_volume = v.num_blocks ? -INFINITY : 0;
  for (int b = 0; b < v.num_blocks; ++b) {
    const auto& block = assembly.blocks[b];
    double volume = 0;
    Eigen::Vector3d centroid;
    polyhedron_volume_centroid(assembly.points, block.faces, volume, centroid);
    v.min_volume = std::min(v.min_volume, volume);
    v.max_volume = std::max(v.max_volume, volume);
    v.total_volume += volume;
    v.total_mass += assembly.density * volume;
    if (!closed_oriented_manifold(block.faces)) {
      ++v.non_manifold_blocks;
      note(v, "block " + std::to_string(b) + " is not a closed, consistently oriented 2-manifold");
    }
    if (!(volume > 0)) {
      ++v.non_positive_volume_blocks;
      note(v, "block " + std::to_string(b) + " has volume " + std::to_string(volume) + " <= 0");
    }
    if (self_intersecting(assembly.points, block.faces)) {
      ++v.self_intersecting_blocks;
      note(v, "block " + std::to_string(b) + " intersects itself");
    }
  }
  const int num_vertices = static_cast<int>(assembly.points.rows() / 2);
  for (size_t k = 0; k < assembly.interfaces.size(); ++k) {
    const auto& interface = assembly.interfaces[k];
    v.max_interface_nonplanarity =
        std::max(v.max_interface_nonplanarity, polygon_nonplanarity(assembly.points, interface.polygon));
    const std::set<std::pair<int, int>> run = interface_run_edges(interface.polygon, num_vertices);
    const auto from_a = faces_on(assembly.blocks[interface.a], run, num_vertices, false);
    const auto from_b = faces_on(assembly.blocks[interface.b], run, num_vertices, true);
    if (from_a.empty() || from_a != from_b) {
      ++v.unmatched_interfaces;
      note(v, "interface " + std::to_string(k) + " between blocks " + std::to_string(interface.a) + " and " +
                  std::to_string(interface.b) + " is not bounded by the same faces on both");
    }
  }
  v.volume_ratio = shell > 0 ? v.total_volume / shell : 0;
  v.volume_matches_shell = std::abs(v.volume_ratio - 1) <= volume_tolerance;
  if (!v.volume_matches_shell)
    note(v, "the blocks' volumes add up to " + std::to_string(v.volume_ratio) + " x the shell volume");
  v.geometry_valid = v.non_manifold_blocks == 0 && v.non_positive_volume_blocks == 0 &&
                     v.self_intersecting_blocks == 0 && v.unmatched_interfaces == 0;
  v.valid = v.geometry_valid && v.volume_matches_shell;
  return v;
}

}  // namespace voussoir
