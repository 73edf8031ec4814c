// CGAL translation unit 1 of 2 (the other: constrained_delaunay.cpp).
#include "core/power/regular_triangulation.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_2.h>
#include <CGAL/Regular_triangulation_face_base_2.h>
#include <CGAL/Regular_triangulation_vertex_base_2.h>
#include <CGAL/Triangulation_data_structure_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <chrono>
#include <utility>

namespace voussoir {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<int, Kernel, CGAL::Regular_triangulation_vertex_base_2<Kernel>>;
using FaceBase = CGAL::Triangulation_face_base_with_info_2<int, Kernel, CGAL::Regular_triangulation_face_base_2<Kernel>>;
using DataStructure = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
using RegularTriangulation = CGAL::Regular_triangulation_2<Kernel, DataStructure>;

}  // namespace

RegularTriangulationResult regular_triangulation(const Eigen::MatrixX2d& V, const Eigen::VectorXd& w,
                                                 const RegularTriangulationOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  RegularTriangulationResult result;
  const int n = static_cast<int>(V.rows());
  std::vector<bool> visible(static_cast<size_t>(n), false);
  {
    std::vector<std::pair<RegularTriangulation::Weighted_point, int>> points;
    points.reserve(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i)
      points.emplace_back(RegularTriangulation::Weighted_point(Kernel::Point_2(V(i, 0), V(i, 1)), w(i)), i);
    RegularTriangulation triangulation;
    triangulation.insert(points.begin(), points.end());  // spatially sorted insertion
    std::vector<std::pair<RegularTriangulation::Weighted_point, int>>().swap(points);

    if (triangulation.dimension() < 2) {
      result.message = "the visible weighted points are collinear or fewer than three: no triangle exists";
      return result;
    }
    int num_visible = 0;
    for (auto v = triangulation.finite_vertices_begin(); v != triangulation.finite_vertices_end(); ++v) {
      visible[static_cast<size_t>(v->info())] = true;
      result.spatial_order.push_back(v->info());
      ++num_visible;
    }
    result.cgal_hidden_count = static_cast<int>(triangulation.number_of_hidden_vertices());
    if (num_visible != static_cast<int>(triangulation.number_of_vertices())) {
      result.message = "vertex count check failed: CGAL reports " + std::to_string(triangulation.number_of_vertices()) +
                       " vertices, " + std::to_string(num_visible) + " were enumerated";
      return result;
    }
    result.triangles.resize(static_cast<Eigen::Index>(triangulation.number_of_faces()), 3);
    Eigen::Index f = 0;
    for (auto face = triangulation.finite_faces_begin(); face != triangulation.finite_faces_end(); ++face, ++f) {
      face->info() = static_cast<int>(f);
      for (int c = 0; c < 3; ++c) result.triangles(f, c) = face->vertex(c)->info();  // CGAL faces are CCW
    }
    if (f != result.triangles.rows()) result.triangles.conservativeResize(f, 3);
    // Hidden vertices are kept in the face that contains them.
    std::vector<int> containing(static_cast<size_t>(n), -1);
    if (triangulation.number_of_hidden_vertices() > 0)
      for (auto face = triangulation.finite_faces_begin(); face != triangulation.finite_faces_end(); ++face)
        for (auto hidden = face->vertex_list().begin(); hidden != face->vertex_list().end(); ++hidden)
          containing[static_cast<size_t>((*hidden)->info())] = face->info();
    for (int i = 0; i < n; ++i)
      if (!visible[static_cast<size_t>(i)]) {
        result.hidden_vertices.push_back(i);
        result.hidden_containing_triangles.push_back(containing[static_cast<size_t>(i)]);
      }
    if (options.build_topology) {
      TriangleEdgeTopology& topology = result.topology;
      Eigen::Index e = 0;
      // Euler on the triangulated convex hull (a disk): V - E + F = 1.
      const size_t count = triangulation.number_of_vertices() + static_cast<size_t>(f) - 1;
      topology.edges.resize(static_cast<Eigen::Index>(count), 2);
      topology.edge_triangles.resize(static_cast<Eigen::Index>(count), 2);
      topology.edge_opposite.resize(static_cast<Eigen::Index>(count), 2);
      topology.triangle_edges.resize(f, 3);
      // Numbered in order of first appearance over the faces' corners, as
      // triangle_edge_topology does: CGAL's own edge iterator orders by face
      // address, which would make the output depend on the memory layout.
      for (auto face = triangulation.finite_faces_begin(); face != triangulation.finite_faces_end(); ++face) {
        const int left = face->info();
        for (int corner = 0; corner < 3; ++corner) {
          const RegularTriangulation::Face_handle neighbor = face->neighbor(corner);
          const bool neighbor_finite = !triangulation.is_infinite(neighbor);
          if (neighbor_finite && neighbor->info() < left) continue;  // numbered from the neighbour
          if (e >= static_cast<Eigen::Index>(count)) {  // more edges than a disk has: failed below
            ++e;
            continue;
          }
          // `face` is left of a -> b, with a = vertex(ccw(corner)), b = vertex(cw(corner)).
          const int a = face->vertex(RegularTriangulation::ccw(corner))->info();
          const int b = face->vertex(RegularTriangulation::cw(corner))->info();
          const int neighbor_corner = neighbor_finite ? neighbor->index(face) : -1;
          const int right = neighbor_finite ? neighbor->info() : -1;
          const int left_apex = face->vertex(corner)->info();
          const int right_apex = neighbor_finite ? neighbor->vertex(neighbor_corner)->info() : -1;
          const bool forward = a < b;
          topology.edges.row(e) << std::min(a, b), std::max(a, b);
          topology.edge_triangles.row(e) << (forward ? left : right), (forward ? right : left);
          topology.edge_opposite.row(e) << (forward ? left_apex : right_apex), (forward ? right_apex : left_apex);
          topology.triangle_edges(left, corner) = static_cast<int>(e);
          if (neighbor_finite) topology.triangle_edges(right, neighbor_corner) = static_cast<int>(e);
          ++e;
        }
      }
      if (e != static_cast<Eigen::Index>(count)) {
        result.message = "edge count check failed: the triangulation is not a disk (V - E + F != 1)";
        return result;
      }
    }
  }  // the CGAL triangulation is freed here, before any factorisation
  result.success = true;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace voussoir
