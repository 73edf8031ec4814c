// CGAL translation unit 2 of 2 (the other: regular_triangulation.cpp).
#include "core/power/constrained_delaunay.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/Spatial_sort_traits_adapter_2.h>
#include <CGAL/property_map.h>
#include <CGAL/spatial_sort.h>

#include <chrono>
#include <deque>

namespace voussoir {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<int, Kernel>;
using FaceBase = CGAL::Triangulation_face_base_with_info_2<int, Kernel, CGAL::Constrained_triangulation_face_base_2<Kernel>>;
using DataStructure = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
using Triangulation = CGAL::Constrained_Delaunay_triangulation_2<Kernel, DataStructure, CGAL::No_constraint_intersection_tag>;

// Nesting level of every face: the number of constraints crossed from the
// infinite face (the CGAL "mark domains" flood fill).
void mark_nesting_levels(Triangulation& triangulation) {
  for (auto face = triangulation.all_faces_begin(); face != triangulation.all_faces_end(); ++face) face->info() = -1;
  std::deque<Triangulation::Face_handle> frontier{triangulation.infinite_face()};
  int level = 0;
  std::deque<Triangulation::Face_handle> next_frontier;
  while (!frontier.empty()) {
    while (!frontier.empty()) {
      Triangulation::Face_handle face = frontier.front();
      frontier.pop_front();
      if (face->info() != -1) continue;
      // Flood this level; constrained edges lead to the next.
      std::deque<Triangulation::Face_handle> queue{face};
      while (!queue.empty()) {
        Triangulation::Face_handle current = queue.front();
        queue.pop_front();
        if (current->info() != -1) continue;
        current->info() = level;
        for (int i = 0; i < 3; ++i) {
          Triangulation::Face_handle neighbor = current->neighbor(i);
          if (neighbor->info() != -1) continue;
          if (triangulation.is_constrained(Triangulation::Edge(current, i))) next_frontier.push_back(neighbor);
          else queue.push_back(neighbor);
        }
      }
    }
    std::swap(frontier, next_frontier);
    ++level;
  }
}

}  // namespace

ConstrainedDelaunayResult constrained_delaunay(const Eigen::MatrixX2d& V, const std::vector<int>& outer,
                                               const std::vector<std::vector<int>>& holes) {
  const auto start = std::chrono::steady_clock::now();
  ConstrainedDelaunayResult result;
  const int n = static_cast<int>(V.rows());
  Triangulation triangulation;
  std::vector<Triangulation::Vertex_handle> handles(static_cast<size_t>(n));
  std::vector<std::size_t> order(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) order[static_cast<size_t>(i)] = static_cast<std::size_t>(i);
  {
    std::vector<Kernel::Point_2> points;
    points.reserve(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) points.emplace_back(V(i, 0), V(i, 1));
    // Spatial order for fast insertion (indices sorted by their points).
    using SortTraits = CGAL::Spatial_sort_traits_adapter_2<Kernel, CGAL::Pointer_property_map<Kernel::Point_2>::type>;
    CGAL::spatial_sort(order.begin(), order.end(), SortTraits(CGAL::make_property_map(points)));
    Triangulation::Face_handle hint;
    std::vector<bool> duplicate(static_cast<size_t>(n), false);
    for (const std::size_t index : order) {
      const int i = static_cast<int>(index);
      const size_t before = triangulation.number_of_vertices();
      handles[static_cast<size_t>(i)] = triangulation.insert(points[static_cast<size_t>(i)], hint);
      if (triangulation.number_of_vertices() == before) duplicate[static_cast<size_t>(i)] = true;
      else handles[static_cast<size_t>(i)]->info() = i;
      hint = handles[static_cast<size_t>(i)]->face();
    }
  }
  if (triangulation.dimension() < 2) {
    result.message = "the points are collinear or fewer than three: no triangle exists";
    return result;
  }
  try {
    auto constrain = [&](const std::vector<int>& loop) {
      for (size_t k = 0; k < loop.size(); ++k) {
        const auto a = handles[static_cast<size_t>(loop[k])], b = handles[static_cast<size_t>(loop[(k + 1) % loop.size()])];
        if (a != b) triangulation.insert_constraint(a, b);
      }
    };
    if (!outer.empty()) constrain(outer);
    for (const auto& hole : holes) constrain(hole);
  } catch (const std::exception&) {
    result.message = "boundary polylines cross each other or pass through a point (constraints intersect)";
    return result;
  }
  mark_nesting_levels(triangulation);
  const int inside_parity = outer.empty() ? 0 : 1;
  std::vector<Eigen::Vector3i> triangles;
  std::vector<bool> covered(static_cast<size_t>(n), false);
  for (auto face = triangulation.finite_faces_begin(); face != triangulation.finite_faces_end(); ++face) {
    if (face->info() < 0 || face->info() % 2 != inside_parity) continue;
    Eigen::Vector3i triangle;
    for (int c = 0; c < 3; ++c) {
      triangle(c) = face->vertex(c)->info();
      covered[static_cast<size_t>(triangle(c))] = true;
    }
    triangles.push_back(triangle);
  }
  result.triangles.resize(static_cast<Eigen::Index>(triangles.size()), 3);
  for (size_t f = 0; f < triangles.size(); ++f) result.triangles.row(static_cast<Eigen::Index>(f)) = triangles[f].transpose();
  for (int i = 0; i < n; ++i)
    if (!covered[static_cast<size_t>(i)] || handles[static_cast<size_t>(i)]->info() != i) result.uncovered_vertices.push_back(i);
  result.success = true;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace voussoir
