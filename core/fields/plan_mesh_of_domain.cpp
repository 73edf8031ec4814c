#include "core/fields/plan_mesh_of_domain.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_plus_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include "core/input_error.h"

namespace voussoir {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<int, Kernel, CGAL::Delaunay_mesh_vertex_base_2<Kernel>>;
using FaceBase = CGAL::Delaunay_mesh_face_base_2<Kernel>;
using DataStructure = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
// Exact_predicates_tag: features may cross each other or end on the boundary.
using Delaunay = CGAL::Constrained_Delaunay_triangulation_2<Kernel, DataStructure, CGAL::Exact_predicates_tag>;
using Triangulation = CGAL::Constrained_triangulation_plus_2<Delaunay>;
using Criteria = CGAL::Delaunay_mesh_size_criteria_2<Triangulation>;
using Point = Kernel::Point_2;

double signed_area(const std::vector<Eigen::Vector2d>& polygon) {
  double area = 0;
  for (size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++)
    area += polygon[j].x() * polygon[i].y() - polygon[i].x() * polygon[j].y();
  return 0.5 * area;
}

bool inside_polygon(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p) {
  PlanDomain alone;
  alone.outer = polygon;
  return alone.contains(p);
}

double domain_area(const PlanDomain& domain, const std::string& source) {
  if (domain.outer.size() < 3)
    throw InputError(source, "domain.outer", "has " + std::to_string(domain.outer.size()) + " points, no interior",
                     "give a polygon of at least three points around an area");
  double area = std::abs(signed_area(domain.outer));
  for (size_t k = 0; k < domain.holes.size(); ++k) {
    if (domain.holes[k].size() < 3)
      throw InputError(source, "domain.holes[" + std::to_string(k) + "]", "has fewer than three points",
                       "give each hole as a polygon of at least three points");
    area -= std::abs(signed_area(domain.holes[k]));
  }
  const Eigen::Vector2d extent = [&] {
    Eigen::Vector2d lo = domain.outer[0], hi = domain.outer[0];
    for (const auto& p : domain.outer) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    return Eigen::Vector2d(hi - lo);
  }();
  if (!(area > 1e-12 * extent.squaredNorm()))
    throw InputError(source, "domain", "has no interior (area " + std::to_string(area) + ")",
                     "give an outer polygon that encloses an area larger than its holes");
  return area;
}

void check_polylines(const PlanDomain& domain, const std::vector<std::vector<Eigen::Vector2d>>& polylines,
                     const std::string& name, const std::string& source) {
  double scale = 0;
  for (const auto& p : domain.outer) scale = std::max(scale, (p - domain.outer[0]).norm());
  for (size_t k = 0; k < polylines.size(); ++k) {
    const std::string element = name + "[" + std::to_string(k) + "]";
    if (polylines[k].size() < 2)
      throw InputError(source, element, "has fewer than two points", "give a polyline of at least two points");
    for (size_t i = 0; i < polylines[k].size(); ++i)
      if (!domain.contains(polylines[k][i]) && domain.boundary_distance(polylines[k][i]) > 1e-9 * scale)
        throw InputError(source, element + "[" + std::to_string(i) + "]", "lies outside the domain",
                         "keep the polyline inside the domain or on its boundary");
  }
}

// One point inside each hole, telling the mesher not to mesh there.
std::vector<Point> hole_seeds(const Triangulation& triangulation, const PlanDomain& domain) {
  std::vector<Point> seeds;
  for (const auto& hole : domain.holes)
    for (auto face = triangulation.finite_faces_begin(); face != triangulation.finite_faces_end(); ++face) {
      const Point c = CGAL::centroid(face->vertex(0)->point(), face->vertex(1)->point(), face->vertex(2)->point());
      if (inside_polygon(hole, Eigen::Vector2d(c.x(), c.y()))) {
        seeds.push_back(c);
        break;
      }
    }
  return seeds;
}

double segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double s = std::clamp((p - a).dot(d) / std::max(d.squaredNorm(), 1e-300), 0.0, 1.0);
  return (p - a - s * d).norm();
}

// Whether p is closer than `margin` to a segment of the domain's boundary:
// domain.boundary_distance(p) < margin, the segments whose bounding box
// (grown by a little more than margin) misses p skipped, as their distance
// cannot come out below margin.
bool near_boundary(const PlanDomain& domain, const Eigen::Vector2d& p, double margin) {
  const double reach = margin * (1 + 1e-6);
  auto near_loop = [&](const std::vector<Eigen::Vector2d>& loop) {
    for (size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++) {
      const Eigen::Vector2d& a = loop[j];
      const Eigen::Vector2d& b = loop[i];
      if (p.x() < std::min(a.x(), b.x()) - reach || p.x() > std::max(a.x(), b.x()) + reach ||
          p.y() < std::min(a.y(), b.y()) - reach || p.y() > std::max(a.y(), b.y()) + reach)
        continue;
      if (segment_distance(p, a, b) < margin) return true;
    }
    return false;
  };
  if (near_loop(domain.outer)) return true;
  for (const auto& hole : domain.holes)
    if (near_loop(hole)) return true;
  return false;
}

// Interior points on a triangular lattice of the given spacing, kept 0.6
// spacing away from the boundary and from the polylines, so that its
// (equilateral) triangles already meet the criteria and the mesher only
// works near the constraints.
std::vector<Point> lattice_points(const PlanDomain& domain, const PlanMeshConstraints& constraints, double spacing) {
  Eigen::Vector2d lo = domain.outer[0], hi = domain.outer[0];
  for (const auto& p : domain.outer) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const double row = spacing * std::sqrt(3.0) / 2, margin = 0.6 * spacing;
  std::vector<Point> points;
  for (int j = 0; lo.y() + j * row <= hi.y(); ++j)
    for (int i = 0; lo.x() + (i + 0.5 * (j % 2)) * spacing <= hi.x(); ++i) {
      const Eigen::Vector2d p(lo.x() + (i + 0.5 * (j % 2)) * spacing, lo.y() + j * row);
      if (!domain.contains(p) || near_boundary(domain, p, margin)) continue;
      bool clear = true;
      for (const auto* polylines : {&constraints.features, &constraints.supported_curves})
        for (const auto& polyline : *polylines)
          for (size_t k = 0; clear && k + 1 < polyline.size(); ++k)
            clear = segment_distance(p, polyline[k], polyline[k + 1]) >= margin;
      if (clear) points.emplace_back(p.x(), p.y());
    }
  return points;
}

struct Meshed {
  Triangulation triangulation;
  std::vector<Triangulation::Constraint_id> features, curves;
};

void mesh_once(const PlanDomain& domain, const PlanMeshConstraints& constraints, double size, double shape_bound,
               double lattice_spacing, Meshed& meshed) {
  auto to_points = [](const std::vector<Eigen::Vector2d>& polyline) {
    std::vector<Point> points;
    for (const auto& p : polyline) points.emplace_back(p.x(), p.y());
    return points;
  };
  Triangulation& t = meshed.triangulation;
  {
    const auto outer = to_points(domain.outer);
    t.insert_constraint(outer.begin(), outer.end(), true);
  }
  for (const auto& hole : domain.holes) {
    const auto points = to_points(hole);
    t.insert_constraint(points.begin(), points.end(), true);
  }
  for (const auto& polyline : constraints.features) {
    const auto points = to_points(polyline);
    meshed.features.push_back(t.insert_constraint(points.begin(), points.end()));
  }
  for (const auto& polyline : constraints.supported_curves) {
    const auto points = to_points(polyline);
    meshed.curves.push_back(t.insert_constraint(points.begin(), points.end()));
  }
  const std::vector<Point> seeds = hole_seeds(t, domain);
  if (lattice_spacing > 0) {
    const std::vector<Point> lattice = lattice_points(domain, constraints, lattice_spacing);
    t.insert(lattice.begin(), lattice.end());
  }
  CGAL::refine_Delaunay_mesh_2(t, seeds.begin(), seeds.end(), Criteria(shape_bound, size), false);
}

// Boundary loops of the meshed domain from the in-domain faces' outer edges,
// each oriented like its faces; the longest (in plan) first.
std::vector<std::vector<int>> mesh_boundary_loops(const Eigen::MatrixX2d& vertices,
                                                  const std::vector<std::pair<int, int>>& boundary_edges) {
  std::vector<int> next(vertices.rows(), -1);
  for (const auto& [a, b] : boundary_edges) next[a] = b;
  std::vector<std::vector<int>> loops;
  std::vector<double> lengths;
  for (const auto& edge : boundary_edges) {
    if (next[edge.first] < 0) continue;
    std::vector<int> loop;
    double length = 0;
    for (int v = edge.first; next[v] >= 0;) {
      loop.push_back(v);
      const int w = next[v];
      next[v] = -1;
      length += (vertices.row(w) - vertices.row(v)).norm();
      v = w;
    }
    loops.push_back(std::move(loop));
    lengths.push_back(length);
  }
  std::vector<size_t> order(loops.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return lengths[a] > lengths[b]; });
  std::vector<std::vector<int>> sorted;
  for (size_t k : order) sorted.push_back(std::move(loops[k]));
  return sorted;
}

// Splits a boundary loop into chains at corners and where the edge kind
// changes; a loop of one kind without corners stays one closed chain.
void split_loop(const Eigen::MatrixX2d& V, const std::vector<int>& loop, const std::vector<char>& supported,
                double corner_angle, std::vector<ConstraintChain>& chains) {
  const int n = static_cast<int>(loop.size());
  auto kind = [&](int k) {  // of the edge loop[k] -> loop[k + 1]
    return supported[loop[k]] && supported[loop[(k + 1) % n]] ? ConstraintKind::SupportedEdge : ConstraintKind::OpenEdge;
  };
  auto breaks_at = [&](int k) {  // a chain starts at loop[k]
    if (kind(k) != kind((k + n - 1) % n)) return true;
    const Eigen::Vector2d in = V.row(loop[k]) - V.row(loop[(k + n - 1) % n]);
    const Eigen::Vector2d out = V.row(loop[(k + 1) % n]) - V.row(loop[k]);
    return std::abs(std::atan2(in.x() * out.y() - in.y() * out.x(), in.dot(out))) > corner_angle;
  };
  int start = -1;
  for (int k = 0; k < n && start < 0; ++k)
    if (breaks_at(k)) start = k;
  if (start < 0) {
    ConstraintChain chain;
    chain.vertices = loop;
    chain.kind = kind(0);
    chain.closed = true;
    chains.push_back(std::move(chain));
    return;
  }
  ConstraintChain chain;
  chain.kind = kind(start);
  chain.vertices.push_back(loop[start]);
  for (int step = 1; step <= n; ++step) {
    const int k = (start + step) % n;
    chain.vertices.push_back(loop[k]);
    if (step == n || breaks_at(k)) {
      chains.push_back(chain);
      chain.vertices = {loop[k]};
      chain.kind = kind(k);
    }
  }
}

ConstraintChain polyline_chain(const Triangulation& t, Triangulation::Constraint_id id, ConstraintKind kind) {
  ConstraintChain chain;
  chain.kind = kind;
  chain.boundary = false;
  for (auto v = t.vertices_in_constraint_begin(id); v != t.vertices_in_constraint_end(id); ++v)
    chain.vertices.push_back((*v)->info());
  if (chain.vertices.size() > 2 && chain.vertices.front() == chain.vertices.back()) {
    chain.vertices.pop_back();
    chain.closed = true;
  }
  return chain;
}

}  // namespace

PlanMeshResult plan_mesh_of_domain(const PlanDomain& domain, const PlanMeshConstraints& constraints,
                                   const PlanMeshOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const std::string& source = constraints.source;
  const double area = domain_area(domain, source);
  if (options.min_samples < 3)
    throw InputError(source, "min_samples", "is " + std::to_string(options.min_samples), "ask for at least 3 samples");
  check_polylines(domain, constraints.features, "features", source);
  check_polylines(domain, constraints.supported_curves, "supported_curves", source);

  PlanMeshResult result;
  // An equilateral mesh of edge s has sqrt(3)/2 s^2 of area per vertex. From
  // the boundary alone the mesher's edges come out about 0.7 of its bound,
  // hence the factor, which lands about 10% above min_samples.
  const double equilateral = std::sqrt(2 * area / (std::sqrt(3.0) * options.min_samples));
  double spacing = options.lattice_seeds ? 0.97 * equilateral : 0;
  double size = options.lattice_seeds ? 1.25 * spacing : 1.35 * equilateral;
  std::unique_ptr<Meshed> meshed;
  int vertex_count = 0;
  for (result.passes = 1;; ++result.passes) {
    meshed = std::make_unique<Meshed>();
    mesh_once(domain, constraints, size, options.shape_bound, spacing, *meshed);
    vertex_count = 0;
    for (auto v = meshed->triangulation.finite_vertices_begin(); v != meshed->triangulation.finite_vertices_end(); ++v)
      v->info() = -1;
    for (auto f = meshed->triangulation.finite_faces_begin(); f != meshed->triangulation.finite_faces_end(); ++f)
      if (f->is_in_domain())
        for (int i = 0; i < 3; ++i)
          if (f->vertex(i)->info() < 0) f->vertex(i)->info() = vertex_count++;
    if (vertex_count >= options.min_samples) break;
    if (result.passes == 8)
      throw NumericalFailure("plan_mesh_of_domain: " + std::to_string(vertex_count) + " vertices after 8 passes (size bound " +
                             std::to_string(size) + "), fewer than the " + std::to_string(options.min_samples) + " asked for");
    const double shrink = 0.97 * std::sqrt(static_cast<double>(std::max(vertex_count, 1)) / options.min_samples);
    size *= shrink;
    spacing *= shrink;
  }
  result.size_bound = size;
  const Triangulation& t = meshed->triangulation;
  if (vertex_count == 0)
    throw InputError(source, "domain", "has no interior after meshing", "give an outer polygon around an area");

  PlanTriangleMesh& mesh = result.mesh;
  mesh.vertices.resize(vertex_count, 2);
  for (auto v = t.finite_vertices_begin(); v != t.finite_vertices_end(); ++v)
    if (v->info() >= 0) mesh.vertices.row(v->info()) << v->point().x(), v->point().y();
  std::vector<Eigen::Vector3i> triangles;
  std::vector<std::pair<int, int>> boundary_edges;
  for (auto f = t.finite_faces_begin(); f != t.finite_faces_end(); ++f) {
    if (!f->is_in_domain()) continue;
    triangles.emplace_back(f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info());
    for (int i = 0; i < 3; ++i) {
      const auto neighbor = f->neighbor(i);
      if (t.is_infinite(neighbor) || !neighbor->is_in_domain())
        boundary_edges.emplace_back(f->vertex(Triangulation::ccw(i))->info(), f->vertex(Triangulation::cw(i))->info());
    }
  }
  mesh.triangles.resize(static_cast<Eigen::Index>(triangles.size()), 3);
  for (size_t k = 0; k < triangles.size(); ++k) mesh.triangles.row(static_cast<Eigen::Index>(k)) = triangles[k].transpose();

  result.boundary_loops = mesh_boundary_loops(mesh.vertices, boundary_edges);
  result.supported = select_supports(Eigen::MatrixXd(mesh.vertices), result.boundary_loops, constraints.supports);
  std::vector<char> supported(vertex_count, 0);
  for (int v : result.supported) supported[v] = 1;
  const double corner = options.corner_angle_degrees * M_PI / 180;
  for (const auto& loop : result.boundary_loops) split_loop(mesh.vertices, loop, supported, corner, result.chains);
  for (auto id : meshed->features) result.chains.push_back(polyline_chain(t, id, ConstraintKind::Feature));
  for (auto id : meshed->curves) {
    result.chains.push_back(polyline_chain(t, id, ConstraintKind::SupportedEdge));
    result.supported.insert(result.supported.end(), result.chains.back().vertices.begin(),
                            result.chains.back().vertices.end());
  }
  std::sort(result.supported.begin(), result.supported.end());
  result.supported.erase(std::unique(result.supported.begin(), result.supported.end()), result.supported.end());
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace voussoir
