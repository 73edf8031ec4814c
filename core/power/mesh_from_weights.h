#pragma once
// The self-supporting 3D mesh of a set of weighted points (Liu et al. 2013,
// Sec. 3.4 "Computing the 3D mesh", steps 1-5): constrained Delaunay
// triangulation of the points and boundary polylines, edge flips to the
// (locally) regular triangulation with hidden-vertex removal (Liu Sec. 3.2),
// weighted circumcentres (the power diagram = the reciprocal diagram rotated
// by 90 degrees), force densities as Hodge stars (Liu Eq. 3-5), and heights from
// vertical equilibrium (Liu Eq. 2).
//
// Implementation notes (docs/power-diagrams.md): convex hole-free inputs
// without initial_triangles go straight to CGAL's regular triangulation
// (equal to the locally regular one there); other domains start from a
// constrained Delaunay triangulation (or initial_triangles) and flip.
// Boundary conditions: core/power/boundary_conditions.h.
//
// API contract shared by the CLI (`voussoir from-weights`), processing
// (smoothing, remeshing, editing) and the viewer's live weight editing.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/scene.h"
#include "core/vertical_equilibrium_cache.h"

namespace voussoir {

struct MeshFromWeightsWorkspace;

// How steps 1-2 built the triangulation.
enum class TriangulationMethod {
  CgalRegular,               // CGAL's regular triangulation (convex hole-free domain)
  ConstrainedDelaunayFlips,  // constrained Delaunay triangulation, then Sec. 3.2 flips
  InitialFlips,              // options.initial_triangles, then Sec. 3.2 flips
};
// "cgal_regular", "constrained_delaunay_flips", "initial_flips" (the report's triangulation_method).
const char* triangulation_method_name(TriangulationMethod method);

struct MeshFromWeightsOptions {
  // When > 0, loads are this density x power-cell area (replacing scene.loads).
  double load_density_over_power_cell_area = 0;
  // Keep the previous triangulation as the flip algorithm's start (editing):
  // leave empty to start from a constrained Delaunay triangulation.
  Eigen::MatrixX3i initial_triangles;
  // What initial_triangles are called in messages: "faces" when they are the
  // scene's own faces (smooth, remesh, edit), so an error points at the file's field.
  std::string initial_triangles_field = "initial_triangles";
  // Added: names the input in InputError messages (the CLI passes the file path).
  std::string source = "scene";
  // Added: an editing loop passes the same workspace on every call; the
  // symbolic factorisation is reused while edges and supports are unchanged.
  MeshFromWeightsWorkspace* workspace = nullptr;
  // Force the edge-flip path (constrained Delaunay + Liu Sec. 3.2 flips)
  // even on convex hole-free inputs, where CGAL's regular triangulation is used.
  bool always_flip = false;
};

// Added: state kept between calls of an editing loop.
struct MeshFromWeightsWorkspace {
  CachedVerticalEquilibriumSolver solver;
};

struct MeshFromWeightsResult {
  bool success = false;
  std::string message;                  // why it failed, when it failed
  Eigen::MatrixX3i triangles;           // #F by 3 CCW regular triangulation (hidden vertices excluded)
  Eigen::MatrixX2i edges;               // #E by 2
  Eigen::VectorXd force_densities;      // #E Hodge stars (Liu Eq. 5)
  Eigen::VectorXd heights;              // #V z (supports keep theirs; hidden vertices get their lifted-triangle height)
  Eigen::MatrixX2d power_vertices;      // weighted circumcentres, one per triangle, then segment points (a_k, b_k)
  Eigen::MatrixX2i power_edges;         // #E by 2 dual edge endpoints in power_vertices ([-1,-1]: none / unbounded)
  Eigen::VectorXd power_cell_areas;     // #V areas of closed cells (0 where not closed)
  std::vector<int> hidden_vertices;     // indices of vertices absent from the triangulation
  std::vector<int> non_regular_edges;   // edges with negative Hodge star
  int edge_flips = 0;
  double max_relative_residual = 0;
  double seconds = 0;
  // Added fields.
  Eigen::VectorXd loads;                  // #V loads used (given, or density x power-cell area)
  Eigen::VectorXd weights;                // #V weights used (segment tuples in the scene set some)
  std::vector<bool> closed_cells;         // #V power cell closed (interior or unsupported segment vertex)
  std::vector<BoundarySegment> segments;  // fitted boundary segment tuples (Liu Sec. 3.4), the scene's `segments`
  std::vector<int> concave_boundary_vertices;
  std::vector<int> convex_boundary_vertices;
  double max_segment_plane_misfit = 0;    // 0 when the weights satisfy the segment boundary conditions
  TriangulationMethod triangulation_method = TriangulationMethod::CgalRegular;
  bool reused_symbolic_factorisation = false;
  double triangulation_seconds = 0, solve_seconds = 0;
};

// scene: vertices (plan x, y; z read at supports), weights (#V), supports,
// loads (#V, unless options.load_density_over_power_cell_area > 0), optional
// `boundary` and `segments` (docs/power-diagrams.md).
MeshFromWeightsResult mesh_from_weights(const Scene& scene, const MeshFromWeightsOptions& options = {});

// Writes a result into a scene: faces, edges, force_densities, heights,
// `force_diagram` (power diagram rotated by +90 degrees), `segments` and report fields.
void store_mesh_from_weights(const MeshFromWeightsResult& result, Scene& scene);

}  // namespace voussoir
