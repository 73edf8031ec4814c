#pragma once
// Lattice form diagrams Gamma_+ over a plan domain (Panozzo Sec. 3: "a planar
// domain Omega"), the default of best-fit beside the force-flow diagrams of
// Panozzo Sec. 4 (core/remeshing/scene_form_diagram.h):
//   - rectangle_grid: a structured grid of nx by ny squares, each split into
//     two triangles along alternating diagonals;
//   - triangulate_domain: a triangular lattice of the requested spacing kept
//     0.6 spacing away from the boundary, plus boundary samples at the same
//     spacing, constrained-Delaunay-triangulated with the boundary samples as
//     constraints (CGAL, exact predicates: core/power/constrained_delaunay.h),
//     the triangles outside the domain or in a hole removed; with a
//     DomainRefinement, vertices at given points (point supports) and graded
//     rings around them; one Laplacian smoothing pass of the lattice vertices
//     (then Delaunay again) by default.
// Both return CCW triangles and the boundary loops of the result.

#include <Eigen/Core>
#include <vector>


namespace voussoir {

struct PlanDomain {
  std::vector<Eigen::Vector2d> outer;               // polygon, either orientation
  std::vector<std::vector<Eigen::Vector2d>> holes;  // polygons inside `outer`
  bool contains(const Eigen::Vector2d& point) const;
  // Distance from `point` to the nearest boundary segment (outer or hole).
  double boundary_distance(const Eigen::Vector2d& point) const;
};

struct FormDiagram {
  Eigen::MatrixX2d vertices;               // #V by 2 plan positions
  std::vector<std::vector<int>> faces;     // CCW triangles
  std::vector<std::vector<int>> boundary_loops;  // vertex loops; the longest first (outer)
};

FormDiagram rectangle_grid(double x0, double y0, double x1, double y1, int nx, int ny);

// Form-diagram vertices at given points (point supports: pillars), with the
// lattice locally refined around them. Each point becomes a vertex (the
// lattice points within 0.7 spacing of it are dropped), so a pillar stands
// where it was asked for instead of at the nearest lattice vertex, up to
// half a spacing away. With finest_ratio < 1 the lattice around it is
// replaced by concentric rings whose spacing grows linearly from
// finest_ratio x spacing at the point to spacing at radius x spacing, so the
// form diagram follows the radial force flow into the pillar.
struct DomainRefinement {
  std::vector<Eigen::Vector2d> points;
  double finest_ratio = 1;    // edge length next to a point / spacing; >= 1: the point alone, no rings
  double radius = 2;          // in spacings: where the grading reaches spacing
  // Laplacian smoothing passes over the lattice vertices (each followed by a
  // new Delaunay triangulation; boundary samples, points and rings stay);
  // 0: the lattice as it is.
  int smoothing_passes = 1;
  // true: each polygon side longer than spacing is split into equal pieces;
  // false: the polygons' corners are the only boundary samples. For a
  // boundary that is already sampled, e.g. a target's open edges, which are
  // funicular polygons: a sample inside one of their straight sides would be
  // a straight open edge under load, which cannot stand (straight_open_edges.h).
  bool split_boundary_sides = true;
};

// spacing > 0: target edge length. Throws InputError when the domain is
// degenerate (crossing or touching boundary polygons) or the result would
// have no triangle.
FormDiagram triangulate_domain(const PlanDomain& domain, double spacing, const DomainRefinement& refinement = {});

// Boundary loops of a triangle mesh (edges used by exactly one face), each
// oriented like its faces; the longest (in plan) first.
std::vector<std::vector<int>> boundary_loops(const Eigen::MatrixX2d& vertices,
                                             const std::vector<std::vector<int>>& faces);

// Simple polygon helpers for domains.
std::vector<Eigen::Vector2d> circle_polygon(const Eigen::Vector2d& center, double radius, int sides);

}  // namespace voussoir
