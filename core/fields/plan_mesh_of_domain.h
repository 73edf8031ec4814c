#pragma once
// The dense mesh M of a plan domain on which the force-flow direction field
// is computed (Panozzo et al. 2013 Sec. 4.2: "We start by densely meshing
// Omega with a constrained Delaunay triangle mesh M ... and ask for at least
// 10K samples"). CGAL's Constrained_Delaunay_triangulation_2 (with
// Constrained_triangulation_plus_2 to follow the input polylines through the
// refinement) and Delaunay_mesher_2 stand in for the paper's Triangle.
//
// The boundary is split into chains at its corners and where it changes from
// supported to open (Panozzo Sec. 4.1 heuristic 1); sharp features and
// supported curves given as polylines are mesh edges and become chains too.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/bestfit/form_diagram_grid.h"
#include "core/bestfit/support_selection.h"
#include "core/fields/plan_mesh.h"

namespace voussoir {

struct PlanMeshConstraints {
  // Which boundary vertices are supported (as the bestfit block's
  // "supports": boundary all/outer/holes, segments); a boundary edge whose two
  // ends are supported is a supported edge, every other one an open edge.
  // Its interior_polylines (pillars) select supported vertices but make no chain.
  SupportSelection supports;
  // Polylines inside the domain (>= 2 points each) that must be chains of
  // mesh edges: sharp features of the target, supported curves. A polyline
  // whose last point equals its first is closed.
  std::vector<std::vector<Eigen::Vector2d>> features;
  std::vector<std::vector<Eigen::Vector2d>> supported_curves;
  // Origin named in InputErrors (e.g. the scene file).
  std::string source = "plan domain";
};

struct PlanMeshOptions {
  // At least this many vertices; the size bound on edges comes from the
  // domain's area, tightened until the count is reached.
  int min_samples = 10000;
  // Delaunay_mesh_size_criteria_2's shape bound, sin^2 of the smallest
  // angle: 0.125 keeps angles above about 20.7 degrees.
  double shape_bound = 0.125;
  // Seed the interior with a triangular lattice at the spacing that gives
  // min_samples, so the mesher only repairs triangles near the constraints;
  // false: the mesher refines from the boundary alone.
  bool lattice_seeds = true;
  // A boundary vertex turning by more than this starts a new chain.
  double corner_angle_degrees = 30;
};

struct PlanMeshResult {
  PlanTriangleMesh mesh;
  // Boundary chains first (outer loop's, then the holes'), then feature
  // chains, then supported curves.
  std::vector<ConstraintChain> chains;
  // Boundary loops of the mesh (vertex indices, CCW around the domain for the
  // outer loop, as boundary_loops()); the outer (longest) first.
  std::vector<std::vector<int>> boundary_loops;
  // Sorted supported vertices: from `supports` (boundary, pillars) and on
  // the supported curves.
  std::vector<int> supported;
  double size_bound = 0;  // edge-length bound used in the last pass
  int passes = 0;         // meshing passes until min_samples was reached
  double seconds = 0;
};

// Inputs:
//   domain       outer polygon (either orientation) and holes
//   constraints  supports, feature polylines, supported curves
//   options      sample count, angle bound, corner angle
// Outputs: M with CCW, positive-area triangles and its chains.
// Throws InputError when the domain has no interior (fewer than three points,
// zero area, or holes that cover it), when a polyline has fewer than two
// points or leaves the domain, or min_samples < 3; NumericalFailure when
// eight passes of tightening the size bound stay below min_samples.
PlanMeshResult plan_mesh_of_domain(const PlanDomain& domain, const PlanMeshConstraints& constraints = {},
                                   const PlanMeshOptions& options = {});

}  // namespace voussoir
