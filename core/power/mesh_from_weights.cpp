// Liu et al. 2013, Sec. 3.4 "Computing the 3D mesh", steps 1-5 (see the header).
#include "core/power/mesh_from_weights.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "core/cross2.h"
#include "core/edge_rows.h"
#include "core/input_error.h"
#include "core/power/boundary_conditions.h"
#include "core/power/constrained_delaunay.h"
#include "core/power/hidden_vertex_heights.h"
#include "core/power/hodge_star.h"
#include "core/power/locally_regular_triangulation.h"
#include "core/power/power_diagram.h"
#include "core/power/power_scene_fields.h"
#include "core/power/regular_triangulation.h"
#include "core/scene_triangles.h"

namespace voussoir {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// When `topology` has the same edge set as `reference` (an editing loop whose
// connectivity did not change), renumbers its edges into reference's order so
// that the symbolic factorisation built for reference still applies.
bool reorder_edges_like(TriangleEdgeTopology& topology, const Eigen::MatrixX2i& reference, int num_vertices) {
  if (reference.rows() != topology.edges.rows()) return false;
  if (reference == topology.edges) return true;
  const std::vector<int> new_index = edge_rows_in(topology.edges, reference, num_vertices);
  if (std::find(new_index.begin(), new_index.end(), -1) != new_index.end()) return false;
  TriangleEdgeTopology reordered = topology;
  for (Eigen::Index e = 0; e < topology.edges.rows(); ++e) {
    const int target = new_index[static_cast<size_t>(e)];
    reordered.edges.row(target) = topology.edges.row(e);
    reordered.edge_triangles.row(target) = topology.edge_triangles.row(e);
    reordered.edge_opposite.row(target) = topology.edge_opposite.row(e);
  }
  for (Eigen::Index f = 0; f < topology.triangle_edges.rows(); ++f)
    for (int c = 0; c < 3; ++c) reordered.triangle_edges(f, c) = new_index[static_cast<size_t>(topology.triangle_edges(f, c))];
  topology = std::move(reordered);
  return true;
}

// Throws InputError unless the scene has what Sec. 3.4 needs: weights and loads per vertex, supports.
void check_mesh_from_weights_input(const Scene& scene, const MeshFromWeightsOptions& options) {
  const std::string& source = options.source;
  const int n = scene.num_vertices();
  if (n < 3) throw InputError(source, "vertices", "at least three vertices are needed", "");
  if (scene.weights.size() != n)
    throw InputError(source, "weights", "expected " + std::to_string(n) + " weights (one per vertex), found " +
                     std::to_string(scene.weights.size()), "give \"weights\" [w_i...] aligned with \"vertices\"");
  const double load_density = options.load_density_over_power_cell_area;
  if (!std::isfinite(load_density) || load_density < 0)
    throw InputError(source, "load density", "must be a finite number >= 0 (0: use the file's loads)",
                     "pass a positive --load-density, or none");
  if (load_density == 0 && scene.loads.size() != n)
    throw InputError(source, "loads", "expected " + std::to_string(n) + " loads, found " + std::to_string(scene.loads.size()),
                     "give \"loads\", or a load density over the power-cell area (--load-density)");
  if (scene.supports.empty()) throw InputError(source, "supports", "no supported vertex", "support the boundary");
}

// Steps 1-2 leave these besides result.triangles and result.hidden_vertices.
struct Triangulation {
  TriangleEdgeTopology topology;        // empty unless CGAL built it
  std::vector<int> hidden_containing;   // CGAL path: the triangle holding each hidden vertex
  std::vector<int> spatial_order;       // CGAL path: visible vertices in CGAL's order
};

// Steps 1-2 on a convex hole-free domain: CGAL's regular triangulation (equal to the
// locally regular one there). False, with a message, when CGAL fails.
bool cgal_regular_triangulation(const Eigen::MatrixX2d& V, const Eigen::VectorXd& w, Triangulation& triangulation,
                                MeshFromWeightsResult& result) {
  RegularTriangulationOptions regular_options;
  regular_options.build_topology = true;
  RegularTriangulationResult regular = regular_triangulation(V, w, regular_options);
  if (!regular.success) {
    result.message = "regular triangulation: " + regular.message;
    return false;
  }
  result.triangles = std::move(regular.triangles);
  result.hidden_vertices = std::move(regular.hidden_vertices);
  triangulation.hidden_containing = std::move(regular.hidden_containing_triangles);
  triangulation.topology = std::move(regular.topology);
  triangulation.spatial_order = std::move(regular.spatial_order);
  result.triangulation_method = TriangulationMethod::CgalRegular;
  return true;
}

// Throws InputError naming the first vertex the domain leaves out, if any.
void check_vertices_covered(const std::vector<int>& uncovered, const std::string& source) {
  if (uncovered.empty()) return;
  const int v = uncovered.front();
  throw InputError(source, "vertices[" + std::to_string(v) + "]",
                   "vertex " + std::to_string(v) + " lies outside the domain (outside \"boundary.outer\" or inside a hole)" +
                       (uncovered.size() > 1 ? ", and " + std::to_string(uncovered.size() - 1) + " more" : std::string()),
                   "remove it or fix the boundary loops");
}

// Step 1 elsewhere: the constrained Delaunay triangulation of the points and boundary
// polylines. Throws InputError when the loops are broken or leave a vertex outside.
Eigen::MatrixX3i constrained_delaunay_start(const Eigen::MatrixX2d& V, const DomainLoops& domain,
                                            const std::string& source) {
  const ConstrainedDelaunayResult delaunay = constrained_delaunay(V, domain.outer, domain.holes);
  if (!delaunay.success) throw InputError(source, "boundary", delaunay.message, "fix the boundary polylines");
  check_vertices_covered(delaunay.uncovered_vertices, source);
  return delaunay.triangles;
}

// Throws InputError unless the given start triangles index V, are CCW and form a manifold.
void check_initial_triangles(const Eigen::MatrixX2d& V, const MeshFromWeightsOptions& options) {
  const Eigen::MatrixX3i& initial = options.initial_triangles;
  const int n = static_cast<int>(V.rows());
  const std::string& field = options.initial_triangles_field;
  if (initial.minCoeff() < 0 || initial.maxCoeff() >= n)
    throw InputError(options.source, field, "vertex index out of range", "use indices into \"vertices\"");
  for (Eigen::Index f = 0; f < initial.rows(); ++f) {
    const Eigen::Vector2d a = V.row(initial(f, 0)).transpose(), b = V.row(initial(f, 1)).transpose(),
                          c = V.row(initial(f, 2)).transpose();
    if (!(cross2(b - a, c - a) > 0))
      throw InputError(options.source, field + "[" + std::to_string(f) + "]",
                       "not counter-clockwise in plan (or degenerate)", "list its corners counter-clockwise");
  }
  try {
    triangle_edge_topology(initial, n);
  } catch (const std::invalid_argument& error) {
    throw InputError(options.source, field, error.what(), "give a manifold, consistently oriented triangulation");
  }
}

// Steps 1-2 with edge flips (Sec. 3.2, hidden-vertex removal) from the given triangles
// or a constrained Delaunay triangulation. False, with a message, when the flips fail.
bool flipped_regular_triangulation(const Eigen::MatrixX2d& V, const Eigen::VectorXd& w, const DomainLoops& domain,
                                   const MeshFromWeightsOptions& options, MeshFromWeightsResult& result) {
  Eigen::MatrixX3i initial = options.initial_triangles;
  result.triangulation_method = TriangulationMethod::InitialFlips;
  if (initial.rows() == 0) {
    initial = constrained_delaunay_start(V, domain, options.source);
    result.triangulation_method = TriangulationMethod::ConstrainedDelaunayFlips;
  } else {
    check_initial_triangles(V, options);
  }
  const LocallyRegularResult regular = locally_regular_triangulation(V, w, initial);
  if (!regular.success) {
    result.message = "edge flips: " + regular.message;
    return false;
  }
  result.triangles = regular.triangles;
  result.hidden_vertices = regular.hidden_vertices;
  result.edge_flips = static_cast<int>(regular.edge_flips);
  return true;
}

// Steps 3-4: weighted circumcentres, boundary segments and the power diagram; force
// densities as Hodge stars (Liu Eq. 5 inside; to (a_k, b_k) on segment edges); the loads
// (given, or density x power-cell area of closed cells; none on a hidden vertex).
void power_diagram_stage(const Scene& scene, const Eigen::MatrixX2d& V, const Eigen::VectorXd& w,
                         const TriangleEdgeTopology& topology, const MeshFromWeightsOptions& options,
                         MeshFromWeightsResult& result) {
  const int n = static_cast<int>(V.rows());
  const BoundaryConditions conditions = boundary_conditions(V, w, topology, scene.supported_mask(), options.source);
  const PowerDiagram diagram = power_diagram(V, w, result.triangles, topology, &conditions);
  result.edges = topology.edges;
  result.force_densities = hodge_star_cotan(V, result.triangles, w, topology);
  for (Eigen::Index e = 0; e < topology.edges.rows(); ++e)
    if (topology.is_boundary(e)) result.force_densities(e) = diagram.signed_dual_ratio(e);
  const double largest = result.force_densities.size() ? result.force_densities.cwiseAbs().maxCoeff() : 0.0;
  for (Eigen::Index e = 0; e < result.force_densities.size(); ++e)
    if (result.force_densities(e) < -1e-10 * largest) result.non_regular_edges.push_back(static_cast<int>(e));

  result.power_vertices = diagram.vertices;
  result.power_edges = diagram.edges;
  result.power_cell_areas = diagram.cell_areas;
  result.closed_cells = diagram.closed;
  result.segments = conditions.segments;
  result.max_segment_plane_misfit = conditions.max_plane_misfit;
  for (int v = 0; v < n; ++v) {
    if (conditions.kind[static_cast<size_t>(v)] == BoundaryVertexKind::Concave) result.concave_boundary_vertices.push_back(v);
    if (conditions.kind[static_cast<size_t>(v)] == BoundaryVertexKind::Convex) result.convex_boundary_vertices.push_back(v);
  }
  if (options.load_density_over_power_cell_area > 0)
    result.loads = options.load_density_over_power_cell_area * diagram.cell_areas;
  else
    result.loads = scene.loads;
  for (int v : result.hidden_vertices) result.loads(v) = 0;
}

// Step 5, one-shot solve of a large CGAL triangulation: the unknowns numbered in CGAL's
// spatial order (visible vertices first), which makes the fill-reducing ordering and the
// factorisation markedly more cache-friendly than the input's (often random) vertex order.
VerticalEquilibriumResult solve_in_spatial_order(const MeshFromWeightsResult& result, const std::vector<int>& spatial_order,
                                                 const std::vector<bool>& held, const Eigen::VectorXd& heights) {
  const int n = static_cast<int>(held.size());
  std::vector<int> renumbered(static_cast<size_t>(n));
  std::vector<int> original = spatial_order;
  original.insert(original.end(), result.hidden_vertices.begin(), result.hidden_vertices.end());
  for (int k = 0; k < n; ++k) renumbered[static_cast<size_t>(original[static_cast<size_t>(k)])] = k;
  Eigen::MatrixX2i edges(result.edges.rows(), 2);
  for (Eigen::Index e = 0; e < edges.rows(); ++e)
    edges.row(e) << renumbered[static_cast<size_t>(result.edges(e, 0))], renumbered[static_cast<size_t>(result.edges(e, 1))];
  std::vector<bool> held_renumbered(static_cast<size_t>(n));
  Eigen::VectorXd loads_renumbered(n), heights_renumbered(n);
  for (int k = 0; k < n; ++k) {
    const int v = original[static_cast<size_t>(k)];
    held_renumbered[static_cast<size_t>(k)] = held[static_cast<size_t>(v)];
    loads_renumbered(k) = result.loads(v);
    heights_renumbered(k) = heights(v);
  }
  VerticalEquilibriumSolver solver;
  solver.analyze(n, edges, held_renumbered);
  VerticalEquilibriumResult solved = solver.solve(result.force_densities, loads_renumbered, heights_renumbered);
  if (solved.success) {
    const Eigen::VectorXd permuted = solved.heights;
    for (int k = 0; k < n; ++k) solved.heights(original[static_cast<size_t>(k)]) = permuted(k);
  }
  return solved;
}

// Step 5: heights from vertical equilibrium (Liu Eq. 2). Hidden vertices have no edge: they
// are held like supports (and get their lifted-triangle height after).
VerticalEquilibriumResult solve_heights(const Scene& scene, const Triangulation& triangulation,
                                        const MeshFromWeightsOptions& options, MeshFromWeightsResult& result) {
  const int n = scene.num_vertices();
  std::vector<bool> held = scene.supported_mask();
  for (int v : result.hidden_vertices) held[static_cast<size_t>(v)] = true;
  const Eigen::VectorXd heights = scene.vertices.col(2);
  if (!options.workspace &&
      triangulation.spatial_order.size() + result.hidden_vertices.size() == static_cast<size_t>(n))
    return solve_in_spatial_order(result, triangulation.spatial_order, held, heights);
  MeshFromWeightsWorkspace local_workspace;
  MeshFromWeightsWorkspace& workspace = options.workspace ? *options.workspace : local_workspace;
  result.reused_symbolic_factorisation = workspace.solver.analyze_if_changed(n, result.edges, held);
  return workspace.solver.solve(result.force_densities, result.loads, heights);
}

}  // namespace

const char* triangulation_method_name(TriangulationMethod method) {
  static const char* const names[] = {"cgal_regular", "constrained_delaunay_flips", "initial_flips"};  // enum order
  return names[static_cast<int>(method)];
}

MeshFromWeightsResult mesh_from_weights(const Scene& scene, const MeshFromWeightsOptions& options) {
  const auto start = Clock::now();
  check_mesh_from_weights_input(scene, options);
  MeshFromWeightsResult result;
  const int n = scene.num_vertices();
  const Eigen::MatrixX2d V = scene.vertices.leftCols<2>();
  Eigen::VectorXd w = scene.weights;
  if (scene.segments) apply_segment_tuples(*scene.segments, V, w, options.source);
  if (!w.allFinite()) throw InputError(options.source, "weights", "weights must be finite numbers", "");
  const DomainLoops domain = scene.boundary.value_or(DomainLoops{});

  // Steps 1-2: the (locally) regular triangulation.
  const auto triangulation_start = Clock::now();
  Triangulation triangulation;
  const bool convex_hole_free = domain.holes.empty() && (domain.outer.empty() || loop_is_convex(V, domain.outer));
  const bool cgal_path = options.initial_triangles.rows() == 0 && convex_hole_free && !options.always_flip;
  if (cgal_path && !domain.outer.empty())
    check_vertices_covered(vertices_outside_convex_loop(V, domain.outer), options.source);
  const bool triangulated = cgal_path ? cgal_regular_triangulation(V, w, triangulation, result)
                                      : flipped_regular_triangulation(V, w, domain, options, result);
  if (!triangulated) return result;
  result.triangulation_seconds = seconds_since(triangulation_start);

  TriangleEdgeTopology& topology = triangulation.topology;
  try {
    if (topology.edges.rows() == 0) topology = triangle_edge_topology(result.triangles, n);
  } catch (const std::invalid_argument& error) {
    result.message = std::string("triangulation: ") + error.what();
    return result;
  }
  if (options.workspace && options.workspace->solver.analyzed())
    reorder_edges_like(topology, options.workspace->solver.edges(), n);
  power_diagram_stage(scene, V, w, topology, options, result);

  const auto solve_start = Clock::now();
  const VerticalEquilibriumResult solved = solve_heights(scene, triangulation, options, result);
  result.solve_seconds = seconds_since(solve_start);
  if (!solved.success) {
    result.message = "vertical equilibrium: " + solved.message +
                     (result.non_regular_edges.empty() ? std::string()
                                                      : " (" + std::to_string(result.non_regular_edges.size()) +
                                                            " edges have a negative Hodge star)");
    result.seconds = seconds_since(start);
    return result;
  }
  result.heights = solved.heights;
  result.max_relative_residual = solved.max_relative_residual;
  // Hidden vertices CGAL did not place (duplicates), or all of them on the flip path, are located.
  set_hidden_vertex_heights(V, result.triangles, result.hidden_vertices, triangulation.hidden_containing,
                            scene.supported_mask(), result.heights);
  result.weights = w;
  result.success = true;
  result.seconds = seconds_since(start);
  return result;
}

void store_mesh_from_weights(const MeshFromWeightsResult& result, Scene& scene) {
  set_scene_triangles(result.triangles, scene);
  scene.edges = result.edges;
  scene.edges_from_file = true;  // written, so that force_densities stay aligned
  scene.force_densities = result.force_densities.cwiseMax(0.0);
  if (result.heights.size() == scene.num_vertices()) scene.vertices.col(2) = result.heights;
  if (result.loads.size() == scene.num_vertices()) {
    if (scene.loads.size() != result.loads.size() || scene.loads != result.loads) scene.self_weight_loads.resize(0);
    scene.loads = result.loads;
  }
  if (result.weights.size() == scene.num_vertices()) scene.weights = result.weights;

  ForceDiagram diagram;  // the power diagram rotated by +90 degrees: (x, y) -> (-y, x)
  diagram.vertices.resize(result.power_vertices.rows(), 2);
  diagram.vertices << -result.power_vertices.col(1), result.power_vertices.col(0);
  diagram.edges = result.power_edges;
  scene.force_diagram = std::move(diagram);
  scene.segments = result.segments;

  nlohmann::json& report = scene.report;
  report["command"] = "from-weights";
  report["hidden_vertices"] = result.hidden_vertices;
  report["non_regular_edges"] = result.non_regular_edges;
  report["max_relative_residual"] = result.max_relative_residual;
  report["edge_flips"] = result.edge_flips;
  report["seconds"] = result.seconds;
  report["triangulation_method"] = triangulation_method_name(result.triangulation_method);
  report["triangulation_seconds"] = result.triangulation_seconds;
  report["solve_seconds"] = result.solve_seconds;
  report["max_segment_plane_misfit"] = result.max_segment_plane_misfit;
  report["concave_boundary_vertices"] = result.concave_boundary_vertices;
  report["num_triangles"] = result.triangles.rows();
  report["num_edges"] = result.edges.rows();
}

}  // namespace voussoir
