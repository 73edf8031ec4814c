#pragma once
// Families of self-supporting targets that best-fit must recover (issue 17
// item 1): random force densities (seeded) on a triangulated domain, the plan
// put in horizontal equilibrium for them (force density method,
// Panozzo Eq. 3: open edges and oculi sag inwards as they must), the heights
// in vertical equilibrium under their own weight (mixed Voronoi cells on the
// surface, rho = 1: best-fit's default load model, core/self_weight_
// equilibrium.h). Each target is therefore exactly reachable on its own plan
// with its own force densities. Shared by test_reachable_targets.cpp and
// tests/bench/bench_reachable_targets.cpp.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/bestfit/fit_objective.h"
#include "core/bestfit/form_diagram_grid.h"
#include "core/bestfit/hausdorff_distance.h"
#include "core/bestfit/height_target.h"
#include "core/network.h"
#include "core/self_weight_equilibrium.h"

namespace voussoir::test_support {

enum class ReachableKind {
  Oculus,    // disk supported on its outer ring, a free inner ring (parameter: oculus radius / outer radius)
  Corners,   // square on its four corners, four open edges (parameter: q of the open edges / interior q)
  Points,    // disk on five boundary points, open edges between (parameter: q of the open edges)
  OpenEdge,  // square supported on x = 0 and x = 1, open on y = 0 and y = 1 (parameter: q of the open edges)
  Creased,   // square supported all round, q raised along the diagonal y = x (parameter: that factor)
};

struct ReachableSpec {
  ReachableKind kind = ReachableKind::Oculus;
  double parameter = 0.3;
  double spacing = 0.2;      // of the triangulated domain (unit square, or disk of radius 1)
  unsigned seed = 1;
  double noise = 0.4;        // q_e = q0 (1 + noise f(midpoint)), f a smooth random field in [-1, 1]
  double rise = 0.35;        // highest z over the plan's larger extent (before the self-weight iteration)
};

struct ReachableTarget {
  std::string name;
  bool valid = false;
  std::string failure;                  // why not valid
  Eigen::MatrixX3d vertices;            // #V: plan in horizontal equilibrium, z under self-weight
  std::vector<std::vector<int>> faces;  // CCW triangles
  Eigen::MatrixX2i edges;               // #E by 2
  std::vector<int> supports;
  Eigen::VectorXd force_densities;      // #E (0 on supported edges)
  std::vector<std::vector<int>> boundary_loops;  // of the final plan, the outer first
};

inline std::string reachable_kind_name(ReachableKind kind) {
  switch (kind) {
    case ReachableKind::Oculus: return "oculus";
    case ReachableKind::Corners: return "corners";
    case ReachableKind::Points: return "points";
    case ReachableKind::OpenEdge: return "open_edge";
    case ReachableKind::Creased: return "creased";
  }
  return "?";
}

namespace detail {

inline double signed_area(const Eigen::MatrixX3d& v, const std::vector<int>& f) {
  const Eigen::Vector2d a = v.row(f[0]).head<2>(), b = v.row(f[1]).head<2>(), c = v.row(f[2]).head<2>();
  return 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
}

// The domain of a family and its supported vertices on the generated diagram.
inline FormDiagram reachable_domain(const ReachableSpec& spec, std::vector<bool>& supported) {
  const double pi = std::acos(-1.0);
  PlanDomain domain;
  DomainRefinement refinement;
  refinement.smoothing_passes = 1;
  const bool disk = spec.kind == ReachableKind::Oculus || spec.kind == ReachableKind::Points;
  if (disk) {
    domain.outer = circle_polygon({0, 0}, 1, std::max(12, static_cast<int>(std::ceil(2 * pi / spec.spacing))));
    if (spec.kind == ReachableKind::Oculus)
      domain.holes.push_back(circle_polygon(
          {0, 0}, spec.parameter, std::max(8, static_cast<int>(std::ceil(2 * pi * spec.parameter / spec.spacing)))));
  } else {
    domain.outer = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  }
  FormDiagram diagram = triangulate_domain(domain, spec.spacing, refinement);
  const Eigen::Index n = diagram.vertices.rows();
  supported.assign(static_cast<size_t>(n), false);
  std::vector<bool> on_boundary(static_cast<size_t>(n), false);
  for (const auto& loop : diagram.boundary_loops)
    for (int v : loop) on_boundary[v] = true;
  const double tol = 1e-9;
  for (Eigen::Index v = 0; v < n; ++v) {
    if (!on_boundary[v]) continue;
    const Eigen::Vector2d p = diagram.vertices.row(v).transpose();
    switch (spec.kind) {
      case ReachableKind::Oculus: supported[v] = p.norm() > 0.5 * (1 + spec.parameter); break;
      case ReachableKind::Corners:
        supported[v] = (std::abs(p.x()) < tol || std::abs(p.x() - 1) < tol) &&
                       (std::abs(p.y()) < tol || std::abs(p.y() - 1) < tol);
        break;
      case ReachableKind::OpenEdge: supported[v] = std::abs(p.x()) < tol || std::abs(p.x() - 1) < tol; break;
      case ReachableKind::Creased: supported[v] = true; break;
      case ReachableKind::Points: break;
    }
  }
  if (spec.kind == ReachableKind::Points)  // the boundary vertex nearest each of five points
    for (int k = 0; k < 5; ++k) {
      const Eigen::Vector2d point(std::cos(2 * pi * k / 5 + 0.3), std::sin(2 * pi * k / 5 + 0.3));
      Eigen::Index best = -1;
      for (Eigen::Index v = 0; v < n; ++v)
        if (on_boundary[v] && (best < 0 || (diagram.vertices.row(v).transpose() - point).norm() <
                                               (diagram.vertices.row(best).transpose() - point).norm()))
          best = v;
      supported[best] = true;
    }
  return diagram;
}

}  // namespace detail

// Builds one target. Never throws for a valid spec; `valid` false (with the
// reason) when the equilibrium plan folds a face or the loads do not settle.
inline ReachableTarget make_reachable_target(const ReachableSpec& spec) {
  ReachableTarget target;
  std::ostringstream name;
  name << reachable_kind_name(spec.kind) << "_" << spec.parameter << "_h" << spec.spacing << "_s" << spec.seed;
  if (spec.rise != ReachableSpec().rise) name << "_r" << spec.rise;
  target.name = name.str();
  std::vector<bool> supported;
  const FormDiagram diagram = detail::reachable_domain(spec, supported);
  const int n = static_cast<int>(diagram.vertices.rows());
  target.faces = diagram.faces;
  target.edges = edges_from_faces(diagram.faces);
  for (int v = 0; v < n; ++v)
    if (supported[v]) target.supports.push_back(v);
  std::vector<bool> on_boundary(static_cast<size_t>(n), false);
  for (const auto& loop : diagram.boundary_loops)
    for (int v : loop) on_boundary[v] = true;

  // Force densities: a smooth random field around 1 (two plane waves of random
  // direction, wavelength 0.7-1.2 and phase; per-edge noise would make the
  // surface rough at the edge scale, which no other diagram of that
  // resolution can follow), open edges (boundary, a free end) and the crease scaled.
  std::mt19937 random(spec.seed);
  std::uniform_real_distribution<double> unit(-1, 1);
  const double pi = std::acos(-1.0);
  Eigen::Vector2d wave[2];
  double phase[2];
  for (int k = 0; k < 2; ++k) {
    const double angle = pi * unit(random), wavelength = 0.95 + 0.25 * unit(random);
    wave[k] = 2 * pi / wavelength * Eigen::Vector2d(std::cos(angle), std::sin(angle));
    phase[k] = pi * unit(random);
  }
  auto field = [&](const Eigen::Vector2d& p) {
    return 0.5 * (std::sin(wave[0].dot(p) + phase[0]) + std::sin(wave[1].dot(p) + phase[1]));
  };
  const Eigen::Index m = target.edges.rows();
  Eigen::VectorXd q(m);
  for (Eigen::Index e = 0; e < m; ++e) {
    const int a = target.edges(e, 0), b = target.edges(e, 1);
    q(e) = 1 + spec.noise * field(0.5 * (diagram.vertices.row(a) + diagram.vertices.row(b)).transpose());
    if (supported[a] && supported[b]) q(e) = 0;
    const bool open = on_boundary[a] && on_boundary[b] && !(supported[a] && supported[b]);
    const bool boundary_edge = open && [&] {
      int faces_of_edge = 0;
      for (const auto& f : diagram.faces)
        for (size_t k = 0; k < 3; ++k)
          if ((f[k] == a && f[(k + 1) % 3] == b) || (f[k] == b && f[(k + 1) % 3] == a)) ++faces_of_edge;
      return faces_of_edge == 1;
    }();
    if (boundary_edge && spec.kind != ReachableKind::Oculus && spec.kind != ReachableKind::Creased)
      q(e) = spec.parameter * (1 + 0.1 * spec.noise * unit(random));  // open edges: a little per-edge noise
    if (spec.kind == ReachableKind::Creased) {
      const Eigen::Vector2d pa = diagram.vertices.row(a).transpose(), pb = diagram.vertices.row(b).transpose();
      const double along = std::abs((pa - pb).normalized().dot(Eigen::Vector2d(1, 1).normalized()));
      if (std::abs(pa.x() - pa.y()) < 0.6 * spec.spacing && std::abs(pb.x() - pb.y()) < 0.6 * spec.spacing &&
          along > 0.9)
        q(e) *= spec.parameter;
    }
  }

  // The plan in horizontal equilibrium for q (Panozzo Eq. 3), supports held.
  FitObjective objective(n, target.edges, supported);
  Eigen::MatrixX3d vertices = Eigen::MatrixX3d::Zero(n, 3);
  vertices.leftCols<2>() = diagram.vertices;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  for (int axis = 0; axis < 2; ++axis) {
    if (!objective.set_force_densities(q, zero, vertices.col(axis))) {
      target.failure = "the plan's equilibrium matrix is singular";
      return target;
    }
    vertices.col(axis) = objective.heights();
  }
  for (const auto& f : target.faces)
    if (!(detail::signed_area(vertices, f) > 0)) {
      target.failure = "a face folds in the equilibrium plan";
      return target;
    }

  // Rise: z is proportional to 1/q for fixed loads, so scale q to it, then let the self-weight settle.
  const Eigen::VectorXd plan_loads = area_loads(vertices, target.faces, 1, DualArea::Voronoi, AreaMeasure::Plan);
  if (!objective.set_force_densities(q, plan_loads, zero)) {
    target.failure = "the vertical equilibrium matrix is singular";
    return target;
  }
  const Eigen::Vector2d extent =
      (vertices.leftCols<2>().colwise().maxCoeff() - vertices.leftCols<2>().colwise().minCoeff()).transpose();
  q *= objective.heights().maxCoeff() / (spec.rise * extent.maxCoeff());
  if (!objective.set_force_densities(q, plan_loads, zero)) {
    target.failure = "the vertical equilibrium matrix is singular";
    return target;
  }
  vertices.col(2) = objective.heights();
  SelfWeightOptions weight;
  weight.tolerance = 1e-13;
  const SelfWeightResult settled = iterate_self_weight(
      vertices, target.faces, supported, zero, Eigen::VectorXd(),
      [&](const Eigen::VectorXd& loads) {
        objective.set_force_densities(q, loads, zero);
        return objective.heights();
      },
      weight);
  if (!settled.converged) {
    target.failure = "the self-weight does not settle: " + settled.message;
    return target;
  }
  vertices.col(2) = settled.heights;
  target.vertices = vertices;
  target.force_densities = q;
  target.boundary_loops = boundary_loops(vertices.leftCols<2>(), target.faces);
  target.valid = true;
  return target;
}

// The families of the tests (small) or of the benchmark (larger spacing
// divided by `refine`): oculi of two sizes, corner and point vaults with
// open edges of three sags, open-edge and creased vaults, each with `seeds` seeds.
inline std::vector<ReachableSpec> reachable_families(double refine, int seeds) {
  std::vector<ReachableSpec> specs;
  auto add = [&](ReachableKind kind, double parameter, double spacing) {
    for (int s = 1; s <= seeds; ++s) {
      ReachableSpec spec;
      spec.kind = kind;
      spec.parameter = parameter;
      spec.spacing = spacing / refine;
      spec.seed = static_cast<unsigned>(s);
      specs.push_back(spec);
    }
  };
  for (double r : {0.2, 0.3}) add(ReachableKind::Oculus, r, 0.2);
  for (double q : {1.5, 3.0, 6.0}) add(ReachableKind::Corners, q, 0.1);
  for (double q : {1.5, 4.0}) add(ReachableKind::Points, q, 0.2);
  for (double q : {1.5, 4.0}) add(ReachableKind::OpenEdge, q, 0.1);
  for (double f : {4.0, 10.0}) add(ReachableKind::Creased, f, 0.1);
  return specs;
}

// The target surface as an OBJ file (best-fit's mesh target; OpenMesh reads it
// in single precision, ~1e-7 relative).
inline void write_reachable_obj(const ReachableTarget& target, const std::string& path) {
  std::ofstream out(path);
  out.precision(17);
  for (Eigen::Index v = 0; v < target.vertices.rows(); ++v)
    out << "v " << target.vertices(v, 0) << " " << target.vertices(v, 1) << " " << target.vertices(v, 2) << "\n";
  for (const auto& f : target.faces) out << "f " << f[0] + 1 << " " << f[1] + 1 << " " << f[2] + 1 << "\n";
}

// (a) A best-fit scene on the target's own plan, faces, edges and supports,
// starting from its own force densities ("start": "force_densities") unless
// `own_start` is false.
inline nlohmann::json reachable_own_plan_scene(const ReachableTarget& target, const std::string& obj_name,
                                               bool own_start = true) {
  nlohmann::json scene;
  scene["vertices"] = nlohmann::json::array();
  for (Eigen::Index v = 0; v < target.vertices.rows(); ++v)
    scene["vertices"].push_back({target.vertices(v, 0), target.vertices(v, 1), target.vertices(v, 2)});
  scene["faces"] = target.faces;
  scene["edges"] = nlohmann::json::array();
  for (Eigen::Index e = 0; e < target.edges.rows(); ++e) scene["edges"].push_back({target.edges(e, 0), target.edges(e, 1)});
  scene["supports"] = target.supports;
  scene["force_densities"] = std::vector<double>(target.force_densities.data(),
                                                 target.force_densities.data() + target.force_densities.size());
  scene["bestfit"] = {{"target", {{"mesh", obj_name}}}};
  if (own_start) scene["bestfit"]["start"] = "force_densities";
  return scene;
}

// The spacing of a triangular lattice with as many vertices as the target
// over the target's plan area (a vertex per sqrt(3)/2 spacing^2): a generated
// diagram at the target's resolution. The target's mean edge length is no
// measure of it: its plan in equilibrium packs short edges in some places
// (0.014 to 0.265 on the four-corner vault at spacing 0.1).
inline double reachable_comparable_spacing(const ReachableTarget& target) {
  double area = 0;
  for (const auto& f : target.faces) area += detail::signed_area(target.vertices, f);
  return std::sqrt(area / (0.5 * std::sqrt(3.0) * static_cast<double>(target.vertices.rows())));
}

// (b) A best-fit scene on a generated diagram over the target's plan domain:
// its boundary loops as polygons whose corners are the only boundary samples
// ("boundary_samples": "corners": a sample inside a straight side of an open
// edge would be a straight open edge under load, which cannot stand), the
// lattice at reachable_comparable_spacing x spacing_factor. The supported
// sides of the target (both ends supported) and its supported vertices become
// `supports.segments`.
inline nlohmann::json reachable_generated_scene(const ReachableTarget& target, const std::string& obj_name,
                                                double spacing_factor = 1.0) {
  std::vector<bool> supported(static_cast<size_t>(target.vertices.rows()), false);
  for (int v : target.supports) supported[v] = true;
  auto point = [&](int v) { return nlohmann::json::array({target.vertices(v, 0), target.vertices(v, 1)}); };
  nlohmann::json outer = nlohmann::json::array(), holes = nlohmann::json::array(), segments = nlohmann::json::array();
  for (size_t l = 0; l < target.boundary_loops.size(); ++l) {
    const auto& loop = target.boundary_loops[l];
    nlohmann::json polygon = nlohmann::json::array();
    for (size_t k = 0; k < loop.size(); ++k) {
      const int a = loop[k], b = loop[(k + 1) % loop.size()];
      polygon.push_back(point(a));
      if (supported[a] && supported[b])
        segments.push_back(nlohmann::json::array({point(a), point(b)}));
      else if (supported[a])
        segments.push_back(nlohmann::json::array({point(a)}));
    }
    if (l == 0) outer = polygon;
    else holes.push_back(polygon);
  }
  nlohmann::json domain = {{"outer", outer},
                           {"spacing", spacing_factor * reachable_comparable_spacing(target)},
                           {"boundary_samples", "corners"}};
  if (!holes.empty()) domain["holes"] = holes;
  return {{"vertices", nlohmann::json::array()},
          {"bestfit",
           {{"target", {{"mesh", obj_name}}}, {"domain", domain}, {"supports", {{"segments", segments}}}}}};
}

// What any surface on a diagram can reach: d_H / diagonal between the target
// (vertices, triangles) and the diagram's plan lifted to the target's heights
// (its piecewise-linear interpolant, interpolant_surface), measured like the fit's d_H.
inline TriangleMesh interpolant_surface(const TriangleMesh& target, const Eigen::MatrixX3d& plan,
                                        const std::vector<std::vector<int>>& faces) {
  const std::unique_ptr<HeightTarget> lookup = make_mesh_target(target.vertices, target.triangles, "target");
  Eigen::MatrixX3d interpolant = plan;
  interpolant.col(2) = lookup->heights(interpolant);
  return triangle_mesh(interpolant, faces);
}

inline double interpolant_hausdorff(const Eigen::MatrixX3d& target_vertices, const Eigen::MatrixX3i& target_triangles,
                                    const Eigen::MatrixX3d& plan, const std::vector<std::vector<int>>& faces) {
  const TriangleMesh surface{target_vertices, target_triangles};
  return hausdorff_distance(interpolant_surface(surface, plan, faces), surface, 0) / bounding_box_diagonal(surface);
}

// The boundary loops of a plan (with its faces) as polygons, the outer first.
inline PlanDomain boundary_polygons(const Eigen::MatrixX3d& plan, const std::vector<std::vector<int>>& faces) {
  PlanDomain polygons;
  for (const auto& loop : boundary_loops(plan.leftCols<2>(), faces)) {
    std::vector<Eigen::Vector2d> polygon;
    for (int v : loop) polygon.push_back(plan.row(v).head<2>().transpose());
    (polygons.outer.empty() ? polygons.outer : polygons.holes.emplace_back()) = polygon;
  }
  return polygons;
}

// Largest plan distance from a boundary vertex of the plan `from` (with its
// faces) to the boundary polygons of the plan `to`: how far a fit's boundary
// left the target's (a target strip outside the fit's plan is uncovered, so
// d_H is at least about this, whatever the diagram's resolution).
inline double boundary_gap(const Eigen::MatrixX3d& from, const std::vector<std::vector<int>>& from_faces,
                           const Eigen::MatrixX3d& to, const std::vector<std::vector<int>>& to_faces) {
  const PlanDomain polygons = boundary_polygons(to, to_faces);
  double gap = 0;
  for (const auto& loop : boundary_loops(from.leftCols<2>(), from_faces))
    for (int v : loop) gap = std::max(gap, polygons.boundary_distance(from.row(v).head<2>().transpose()));
  return gap;
}

}  // namespace voussoir::test_support
