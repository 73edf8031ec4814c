#pragma once
// Test domains for the remesher: constrained Delaunay meshes (CGAL
// Delaunay_mesher_2) of polygons with holes, about 10k vertices, CCW
// triangles, and the boundary loops split at the polygon corners into
// constraint chains of one kind.

#include "core/fields/plan_mesh.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <vector>

namespace voussoir::test_support {

struct PlanDomain {
  PlanTriangleMesh mesh;
  std::vector<ConstraintChain> chains;
  int holes = 0;
};

using Loop = std::vector<Eigen::Vector2d>;

namespace detail {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Tds = CGAL::Triangulation_data_structure_2<CGAL::Triangulation_vertex_base_2<K>, CGAL::Delaunay_mesh_face_base_2<K>>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds>;
using Criteria = CGAL::Delaunay_mesh_size_criteria_2<CDT>;

inline double loop_area(const Loop& loop) {
  double twice = 0;
  for (size_t k = 0; k < loop.size(); ++k) {
    const auto& a = loop[k];
    const auto& b = loop[(k + 1) % loop.size()];
    twice += a.x() * b.y() - a.y() * b.x();
  }
  return 0.5 * twice;
}

// Chains of the boundary loops of `mesh`, cut at the vertices in `corners`.
inline std::vector<ConstraintChain> boundary_chains(const PlanTriangleMesh& mesh, const std::set<int>& corners,
                                                   ConstraintKind kind) {
  std::set<std::pair<int, int>> directed;
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t)
    for (int k = 0; k < 3; ++k) directed.insert({mesh.triangles(t, k), mesh.triangles(t, (k + 1) % 3)});
  std::map<int, int> next;
  for (const auto& e : directed)
    if (!directed.count({e.second, e.first})) next[e.first] = e.second;
  std::set<int> seen;
  std::vector<ConstraintChain> chains;
  for (const auto& [start, unused] : next) {
    if (seen.count(start)) continue;
    std::vector<int> loop;
    for (int v = start; !seen.count(v); v = next[v]) seen.insert(v), loop.push_back(v);
    size_t first = 0;
    while (first < loop.size() && !corners.count(loop[first])) ++first;
    if (first == loop.size()) {
      chains.push_back({loop, kind, true});
      continue;
    }
    std::rotate(loop.begin(), loop.begin() + first, loop.end());
    loop.push_back(loop.front());
    ConstraintChain chain{{loop[0]}, kind, false};
    for (size_t k = 1; k < loop.size(); ++k) {
      chain.vertices.push_back(loop[k]);
      if (corners.count(loop[k])) {
        chains.push_back(chain);
        chain.vertices = {loop[k]};
      }
    }
  }
  return chains;
}
}  // namespace detail

// Meshes the region inside loops[0] (CCW) and outside loops[1..] with about
// `vertices` vertices; `hole_seeds` one point inside each hole. The loop
// vertices flagged in `corner` split the boundary into chains.
inline PlanDomain mesh_domain(const std::vector<Loop>& loops, const std::vector<Eigen::Vector2d>& hole_seeds,
                              bool split_at_loop_vertices, ConstraintKind kind, int vertices = 10000,
                              const std::vector<Loop>& features = {}) {
  double area = detail::loop_area(loops[0]);
  for (size_t l = 1; l < loops.size(); ++l) area -= std::abs(detail::loop_area(loops[l]));
  const double s = std::sqrt(4 * area / (std::sqrt(3.0) * 2 * vertices));
  detail::CDT cdt;
  std::vector<detail::CDT::Vertex_handle> corner_handles;
  for (const Loop& loop : loops)
    for (size_t k = 0; k < loop.size(); ++k) {
      const Eigen::Vector2d a = loop[k], b = loop[(k + 1) % loop.size()];
      const int pieces = std::max(1, static_cast<int>(std::round((b - a).norm() / s)));
      auto previous = cdt.insert(detail::K::Point_2(a.x(), a.y()));
      if (split_at_loop_vertices) corner_handles.push_back(previous);
      for (int p = 1; p <= pieces; ++p) {
        const Eigen::Vector2d q = p == pieces ? b : Eigen::Vector2d(a + (b - a) * (double(p) / pieces));
        auto current = cdt.insert(detail::K::Point_2(q.x(), q.y()));
        cdt.insert_constraint(previous, current);
        previous = current;
      }
    }
  for (const Loop& feature : features)
    for (size_t k = 0; k + 1 < feature.size(); ++k) {
      const Eigen::Vector2d a = feature[k], b = feature[k + 1];
      const int pieces = std::max(1, static_cast<int>(std::round((b - a).norm() / s)));
      auto previous = cdt.insert(detail::K::Point_2(a.x(), a.y()));
      for (int p = 1; p <= pieces; ++p) {
        const Eigen::Vector2d q = p == pieces ? b : Eigen::Vector2d(a + (b - a) * (double(p) / pieces));
        auto current = cdt.insert(detail::K::Point_2(q.x(), q.y()));
        cdt.insert_constraint(previous, current);
        previous = current;
      }
    }
  std::vector<detail::K::Point_2> seeds;
  for (const auto& p : hole_seeds) seeds.emplace_back(p.x(), p.y());
  CGAL::refine_Delaunay_mesh_2(cdt, seeds.begin(), seeds.end(), detail::Criteria(0.125, 1.45 * s));
  std::map<detail::CDT::Vertex_handle, int> index;
  std::vector<Eigen::Vector3i> triangles;
  std::vector<Eigen::Vector2d> points;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!f->is_in_domain()) continue;
    Eigen::Vector3i t;
    for (int k = 0; k < 3; ++k) {
      auto v = f->vertex(k);
      if (!index.count(v)) {
        index[v] = static_cast<int>(points.size());
        points.emplace_back(v->point().x(), v->point().y());
      }
      t[k] = index[v];
    }
    triangles.push_back(t);
  }
  PlanDomain domain;
  domain.mesh.vertices.resize(static_cast<Eigen::Index>(points.size()), 2);
  for (size_t v = 0; v < points.size(); ++v) domain.mesh.vertices.row(static_cast<Eigen::Index>(v)) = points[v].transpose();
  domain.mesh.triangles.resize(static_cast<Eigen::Index>(triangles.size()), 3);
  for (size_t t = 0; t < triangles.size(); ++t) domain.mesh.triangles.row(static_cast<Eigen::Index>(t)) = triangles[t].transpose();
  std::set<int> corners;
  for (auto v : corner_handles)
    if (index.count(v)) corners.insert(index[v]);
  domain.chains = detail::boundary_chains(domain.mesh, corners, kind);
  domain.holes = static_cast<int>(loops.size()) - 1;
  // Each feature polyline: the mesh vertices on it, in order (constrained, so joined by mesh edges).
  for (const Loop& feature : features) {
    ConstraintChain chain{{}, ConstraintKind::Feature, false};
    for (size_t k = 0; k + 1 < feature.size(); ++k) {
      const Eigen::Vector2d a = feature[k], d = feature[k + 1] - a;
      std::vector<std::pair<double, int>> on;
      for (size_t v = 0; v < points.size(); ++v) {
        const Eigen::Vector2d r = points[v] - a;
        const double t = r.dot(d) / d.squaredNorm();
        if (std::abs(d.x() * r.y() - d.y() * r.x()) <= 1e-12 * d.squaredNorm() && t >= 0 && t <= 1)
          on.emplace_back(t, static_cast<int>(v));
      }
      std::sort(on.begin(), on.end());
      for (const auto& [t, v] : on)
        if (chain.vertices.empty() || chain.vertices.back() != v) chain.vertices.push_back(v);
    }
    domain.chains.push_back(chain);
  }
  return domain;
}

inline PlanDomain rectangle(double width, double height, ConstraintKind kind) {
  return mesh_domain({{{0, 0}, {width, 0}, {width, height}, {0, height}}}, {}, true, kind);
}

inline PlanDomain disk(double radius, int sides, ConstraintKind kind) {
  Loop circle;
  for (int k = 0; k < sides; ++k)
    circle.emplace_back(radius * std::cos(2 * M_PI * k / sides), radius * std::sin(2 * M_PI * k / sides));
  return mesh_domain({circle}, {}, false, kind);
}

inline PlanDomain l_shape(ConstraintKind kind) {
  return mesh_domain({{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}}, {}, true, kind);
}

inline PlanDomain square_with_hole(ConstraintKind kind) {
  return mesh_domain({{{0, 0}, {3, 0}, {3, 3}, {0, 3}}, {{1, 1}, {1, 2}, {2, 2}, {2, 1}}}, {{1.5, 1.5}}, true, kind);
}

// One angle per triangle from a function of the centroid.
inline Eigen::VectorXd field_angles(const PlanTriangleMesh& mesh, const std::function<double(Eigen::Vector2d)>& f) {
  Eigen::VectorXd angles(mesh.triangles.rows());
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    for (int k = 0; k < 3; ++k) c += mesh.vertices.row(mesh.triangles(t, k)).transpose() / 3;
    angles[t] = f(c);
  }
  return angles;
}

}  // namespace voussoir::test_support
