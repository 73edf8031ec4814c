#include "core/remeshing/field_aligned_quads.h"

#include "core/input_error.h"
#include "core/parallel_jobs.h"
#include "core/power/power_diagram.h"
#include "core/remeshing/boundary_snapping.h"
#include "core/remeshing/chain_polylines.h"
#include "core/remeshing/cross_field_sampler.h"
#include "core/remeshing/evenly_spaced_streamlines.h"
#include "core/remeshing/path_straightening.h"
#include "core/remeshing/plan_graph_cleanup.h"
#include "core/remeshing/planar_faces.h"
#include "core/remeshing/polyline_arrangement.h"
#include "core/remeshing/segment_crossings.h"
#include "core/remeshing/short_edge_collapse.h"
#include "core/remeshing/t_junction_lines.h"
#include "core/remeshing/t_junction_retraction.h"
#include "core/remeshing/vertex_merging.h"

#include <chrono>
#include <cmath>
#include <map>
#include <optional>

namespace voussoir {

namespace {

void check_options(const FieldAlignedQuadsOptions& o) {
  if (!(std::isfinite(o.edge_length) && o.edge_length >= 0))
    throw InputError("remeshing options", "edge_length", "must be a finite h >= 0", "give h > 0, or 0 for target_vertices");
  if (o.edge_length == 0 && o.target_vertices < 4)
    throw InputError("remeshing options", "target_vertices", "must be at least 4", "ask for about 500 vertices");
  if (!(o.merge_ratio >= 0 && o.merge_ratio < 0.5))
    throw InputError("remeshing options", "merge_ratio", "must be in [0, 0.5)", "use about 0.3");
  if (!(o.test_ratio > 0.1 && o.test_ratio < 1))
    throw InputError("remeshing options", "test_ratio", "must be in (0.1, 1)", "use the default, 0.6");
  if (!(o.seed_ratio > o.test_ratio && o.seed_ratio <= 1))
    throw InputError("remeshing options", "seed_ratio", "must be in (test_ratio, 1]", "use the default, 0.75");
  if (!(o.step_ratio > 0.01 && o.step_ratio <= o.test_ratio))
    throw InputError("remeshing options", "step_ratio", "must be in (0.01, test_ratio]", "use about 0.2");
  if (!(o.t_junction_length_ratio >= 0 && o.t_junction_length_ratio < 1))
    throw InputError("remeshing options", "t_junction_length_ratio", "must be in [0, 1)", "use the default, 0.4");
  if (o.match_face_count && !(o.face_count_tolerance > 0 && o.face_count_tolerance < 1))
    throw InputError("remeshing options", "face_count_tolerance", "must be in (0, 1)", "use about 0.05");
  if (o.match_face_count && o.max_passes < 1)
    throw InputError("remeshing options", "max_passes", "must be at least 1", "use about 4");
  if (!(o.short_edge_ratio >= 0 && o.short_edge_ratio < 1))
    throw InputError("remeshing options", "short_edge_ratio", "must be in [0, 1)", "use the default, 0.6");
  if (!(o.snap_ratio >= 0 && o.snap_ratio < 1))
    throw InputError("remeshing options", "snap_ratio", "must be in [0, 1)", "use about 0.3");
}

// h for about N vertices of a square grid: N = A / h^2 + P / (2 h).
double choose_edge_length(const FieldAlignedQuadsOptions& o, double area, double perimeter) {
  if (o.edge_length > 0) return o.edge_length;
  const double n = o.target_vertices, p = 0.5 * perimeter;
  return (p + std::sqrt(p * p + 4 * n * area)) / (2 * n);
}

void mark_corners(PlanGraph& g, const std::vector<Eigen::Vector2d>& corners) {
  std::map<std::pair<double, double>, int> at;
  for (size_t v = 0; v < g.points.size(); ++v) at[{g.points[v].x(), g.points[v].y()}] = static_cast<int>(v);
  for (const auto& c : corners) {
    const auto it = at.find({c.x(), c.y()});
    if (it != at.end()) g.corner[it->second] = 1;
  }
}

// Empty when the graph is a valid Gamma_+; otherwise what is wrong.
std::string check(const PlanGraph& g, const PlanarFaces& f, int holes) {
  const auto crossings = crossing_edge_pairs(g.points, g.edges);
  const long euler = static_cast<long>(g.points.size()) - static_cast<long>(g.edges.size()) +
                     static_cast<long>(f.faces.size());
  std::string problem;
  if (!crossings.empty()) problem += std::to_string(crossings.size()) + " crossing edge pairs; ";
  if (f.nonpositive_faces) problem += std::to_string(f.nonpositive_faces) + " faces of area <= 0; ";
  if (f.nonsimple_faces) problem += std::to_string(f.nonsimple_faces) + " faces visiting a vertex twice; ";
  if (f.components != 1) problem += std::to_string(f.components) + " connected components; ";
  if (euler != 1 - holes) problem += "V - E + F = " + std::to_string(euler) + ", domain " + std::to_string(1 - holes) + "; ";
  for (const auto& p : g.points)
    if (!p.allFinite()) return problem + "a vertex is not finite";
  return problem;
}

void fill_mesh(const PlanGraph& g, const PlanarFaces& f, const std::vector<ConstraintChain>& chains,
               FieldAlignedQuads& out) {
  out.vertices.resize(static_cast<Eigen::Index>(g.points.size()), 2);
  for (size_t v = 0; v < g.points.size(); ++v) out.vertices.row(static_cast<Eigen::Index>(v)) = g.points[v].transpose();
  out.faces = f.faces;
  out.edges.resize(static_cast<Eigen::Index>(g.edges.size()), 2);
  out.vertex_flags.assign(g.points.size(), {});
  for (size_t v = 0; v < g.points.size(); ++v) out.vertex_flags[v].corner = g.corner[v];
  for (size_t e = 0; e < g.edges.size(); ++e) {
    out.edges.row(static_cast<Eigen::Index>(e)) << g.edges[e][0], g.edges[e][1];
    const int c = g.edge_chain[e];
    out.edge_chains.push_back(c);
    EdgeKind kind = EdgeKind::Interior;
    if (c >= 0) {
      kind = chains[c].kind == ConstraintKind::OpenEdge        ? EdgeKind::OpenEdge
             : chains[c].kind == ConstraintKind::SupportedEdge ? EdgeKind::SupportedEdge
                                                              : EdgeKind::Feature;
    }
    out.edge_kinds.push_back(kind);
    for (int v : g.edges[e]) {
      VertexFlags& flags = out.vertex_flags[v];
      flags.open_edge = flags.open_edge || kind == EdgeKind::OpenEdge;
      flags.supported_edge = flags.supported_edge || kind == EdgeKind::SupportedEdge;
      flags.feature = flags.feature || kind == EdgeKind::Feature;
    }
  }
}

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// What every remeshing pass reads.
struct RemeshInput {
  const CrossFieldSampler& field;
  const ChainPolylines& lines;
  const std::vector<ConstraintChain>& chains;
  const std::vector<SingularPoint>& singular_points;
  const FieldAlignedQuadsOptions& options;
};

// The separatrices of the singular points at spacing h (options.separatrices).
std::vector<PointLine> separatrices_at(const RemeshInput& in, double h, FieldAlignedQuads& out) {
  std::vector<PointLine> separatrices;
  if (!in.options.separatrices) return separatrices;
  for (const auto& singular : in.singular_points) {
    const auto directions =
        separatrix_directions(in.field, singular.position, singular.index_numerator, in.options.step_ratio * h);
    if (directions.empty()) continue;
    ++out.separatrix_points;
    for (const auto& d : directions) separatrices.push_back({singular.position, d});
  }
  out.separatrix_lines = static_cast<int>(separatrices.size());
  return separatrices;
}

// Streamlines at spacing h and their arrangement, cleaned up: the planar
// graph before and after merging close crossings.
void trace_and_arrange(const RemeshInput& in, double h, PlanGraph& unmerged, PlanGraph& merged,
                       FieldAlignedQuads& out) {
  const CrossFieldSampler& field = in.field;
  const ChainPolylines& lines = in.lines;
  const std::vector<ConstraintChain>& chains = in.chains;
  const FieldAlignedQuadsOptions& options = in.options;
  StreamlineOptions streamline_options;
  streamline_options.spacing = h;
  streamline_options.test_ratio = options.test_ratio;
  streamline_options.step_ratio = options.step_ratio;
  streamline_options.seed_ratio = options.seed_ratio;
  streamline_options.run_on_only_to_meet = options.run_on_only_to_meet;
  std::vector<GuideLine> guides;
  for (size_t c = 0; c < chains.size(); ++c) guides.push_back({lines.polylines[c].points, !chains[c].closed});
  const auto tracing = std::chrono::steady_clock::now();
  Streamlines streamlines =
      trace_evenly_spaced_streamlines(field, guides, streamline_options, separatrices_at(in, h, out));
  out.streamline_seconds = seconds_since(tracing);
  out.streamlines = static_cast<int>(streamlines.lines.size());
  out.seeds_tried = streamlines.seeds_tried;

  std::vector<ArrangedPolyline> polylines = lines.polylines;
  for (auto& points : streamlines.lines) polylines.push_back({std::move(points), -1, 0});
  const auto arranging = std::chrono::steady_clock::now();
  PlanGraph graph = arrange_polylines(polylines);
  out.arrangement_seconds = seconds_since(arranging);
  out.arrangement_vertices = static_cast<int>(graph.points.size());
  mark_corners(graph, lines.corners);
  out.outside_edges_removed = remove_outside_edges(graph, field);
  out.dangling_edges_removed = prune_dangling_edges(graph);
  int kept = 0;
  unmerged = straighten_paths(graph, kept);
  merged = unmerged;
  out.merges = merge_close_vertices(merged, options.merge_ratio * h);
  out.dangling_edges_removed += prune_dangling_edges(merged);
  merged = straighten_paths(merged, out.path_vertices_kept);
}

std::vector<char> supported_chains(const std::vector<ConstraintChain>& chains) {
  std::vector<char> supported(chains.size(), 0);
  for (size_t c = 0; c < chains.size(); ++c) supported[c] = chains[c].kind == ConstraintKind::SupportedEdge;
  return supported;
}

// `changed` replaces `graph` and its faces if it passes the check too.
bool replace_if_valid(PlanGraph& changed, int holes, PlanGraph& graph, PlanarFaces& faces) {
  PlanarFaces changed_faces = trace_planar_faces(changed);
  if (!check(changed, changed_faces, holes).empty()) return false;
  graph = std::move(changed);
  faces = std::move(changed_faces);
  return true;
}

void snap_onto_supported_boundaries(const std::vector<ConstraintChain>& chains, double h,
                                    const FieldAlignedQuadsOptions& options, PlanGraph& graph, PlanarFaces& faces,
                                    FieldAlignedQuads& out) {
  PlanGraph snapped = graph;
  BoundarySnapOptions snap;
  snap.max_distance = options.snap_ratio * h;
  const int snaps = snap_boundary_crossings(snapped, supported_chains(chains), snap);
  if (snaps > 0 && replace_if_valid(snapped, out.holes, graph, faces)) out.boundary_snaps = snaps;
}

void continue_lines_at_t_junctions(const std::vector<ConstraintChain>& chains, double h,
                                   const FieldAlignedQuadsOptions& options, PlanGraph& graph, PlanarFaces& faces,
                                   FieldAlignedQuads& out) {
  TJunctionOptions t_junctions;
  t_junctions.min_length = options.t_junction_length_ratio * h;
  PlanGraph continued = graph;
  const TJunctionLines lines = continue_t_junction_lines(continued, supported_chains(chains), t_junctions);
  if (lines.lines == 0 || !replace_if_valid(continued, out.holes, graph, faces)) return;
  out.t_junction_lines = lines.lines;
  out.t_junction_pairs = lines.paired;
}

void collapse_short(const CrossFieldSampler& field, double h, const FieldAlignedQuadsOptions& options,
                    PlanGraph& graph, PlanarFaces& faces, FieldAlignedQuads& out) {
  PlanGraph collapsed = graph;
  ShortEdgeCollapseOptions collapse;
  collapse.min_length = options.short_edge_ratio * h;
  collapse.field = &field;
  collapse.relax_onto_field = options.relax_collapses_onto_field;
  const ShortEdgeCollapses counts = collapse_short_edges(collapsed, faces.faces, collapse);
  if (counts.collapses > 0 && replace_if_valid(collapsed, out.holes, graph, faces))
    out.short_edge_collapses = counts.collapses;
}

// On the graph of the pass kept: the result is filled again if it changed.
void retract_lines_at_t_junctions(const CrossFieldSampler& field, const std::vector<ConstraintChain>& chains,
                                  PlanGraph& graph, FieldAlignedQuads& out) {
  TJunctionRetractionOptions retraction;
  retraction.edge_length = out.edge_length;
  retraction.field = &field;
  PlanGraph retracted = graph;
  const TJunctionRetractions counts = retract_t_junction_lines(retracted, supported_chains(chains), retraction);
  PlanarFaces faces;
  if (counts.retractions == 0 || !replace_if_valid(retracted, out.holes, graph, faces)) return;
  out.t_junction_retractions = counts.retractions;
  out.t_junction_lines_removed = counts.lines_removed;
  out.edge_chains.clear();
  out.edge_kinds.clear();
  fill_mesh(graph, faces, chains, out);
}

// Gamma_+ at spacing h for edge length `target`: the merged graph if it
// passes the check, else the unmerged one; throws NumericalFailure if
// neither does. `final_graph`, if given, receives the graph returned.
FieldAlignedQuads remesh_at(const RemeshInput& in, double h, double target, PlanGraph* final_graph = nullptr) {
  const auto start = std::chrono::steady_clock::now();
  const CrossFieldSampler& field = in.field;
  const std::vector<ConstraintChain>& chains = in.chains;
  const FieldAlignedQuadsOptions& options = in.options;
  FieldAlignedQuads out;
  out.holes = in.lines.boundary_loops - 1;
  out.edge_length = h;
  out.spacing = h;
  PlanGraph unmerged, graph;
  trace_and_arrange(in, h, unmerged, graph, out);
  PlanarFaces faces = trace_planar_faces(graph);
  const std::string problem = check(graph, faces, out.holes);
  out.status = QuadMeshStatus::Valid;
  out.message = "valid planar quad-dominant mesh";
  if (problem.empty() && options.continue_t_junctions) continue_lines_at_t_junctions(chains, h, options, graph, faces, out);
  if (problem.empty() && options.snap_boundary_crossings) snap_onto_supported_boundaries(chains, h, options, graph, faces, out);
  if (problem.empty() && options.collapse_short_edges) collapse_short(field, target, options, graph, faces, out);
  if (!problem.empty()) {
    graph = std::move(unmerged);
    faces = trace_planar_faces(graph);
    const std::string unmerged_problem = check(graph, faces, out.holes);
    if (!unmerged_problem.empty())
      throw NumericalFailure("field-aligned remeshing: no valid form diagram at h = " + std::to_string(h) + " (" +
                             std::to_string(out.streamlines) + " streamlines); merged graph: " + problem +
                             "unmerged graph: " + unmerged_problem);
    out.status = QuadMeshStatus::MergesUndone;
    out.message = "merging close crossings broke the check (" + problem + "), the graph before merging is returned";
    out.merges = 0;
  }
  fill_mesh(graph, faces, chains, out);
  if (final_graph) *final_graph = std::move(graph);
  out.pass_seconds = {seconds_since(start)};
  return out;
}

// Spacing h, then (when V misses N by more than 15 %) h sqrt(V / N): the
// closer of the two to N vertices.
FieldAlignedQuads remesh_for_vertex_count(const RemeshInput& in, double h, PlanGraph& graph) {
  const FieldAlignedQuadsOptions& options = in.options;
  FieldAlignedQuads out = remesh_at(in, h, h, &graph);
  // Curved fields need more lines than a grid.
  const double ratio = static_cast<double>(out.vertices.rows()) / options.target_vertices;
  if (options.edge_length == 0 && std::abs(ratio - 1) > 0.15) {
    const double spacing = h * std::sqrt(ratio);
    PlanGraph again_graph;
    FieldAlignedQuads again = remesh_at(in, spacing, spacing, &again_graph);
    again.passes = 2;
    const std::vector<double> both = {out.pass_seconds.front(), again.pass_seconds.front()};
    again.pass_seconds = out.pass_seconds = both;
    if (std::abs(again.vertices.rows() - options.target_vertices) < std::abs(out.vertices.rows() - options.target_vertices)) {
      again.pass_kept = 2;
      out = std::move(again);
      graph = std::move(again_graph);
    } else
      out.passes = 2;
  }
  return out;
}

// The first pass of the search: spacing h, or 3 % wider each time the
// graph fails the check even unmerged (seen once, on a constant field
// parallel to an interior feature: crossing edges in the straightened
// arrangement; cause not found), within the passes allowed; rethrows the
// last failure.
FieldAlignedQuads first_valid_pass(const RemeshInput& in, double h, double& spacing, int& passes, PlanGraph& graph) {
  spacing = h;
  for (passes = 1;; ++passes, spacing *= 1.03) {
    try {
      return remesh_at(in, spacing, h, &graph);
    } catch (const NumericalFailure&) {
      if (passes >= in.options.max_passes) throw;
    }
  }
}

// Fixed-point steps on the spacing, F going as 1 / spacing^2, until F is within
// the tolerance of A / h^2; the pass closest to it is returned with edge
// length h. A retry that fails its check ends the search.
FieldAlignedQuads remesh_for_face_count(const RemeshInput& in, double h, PlanGraph& graph) {
  const FieldAlignedQuadsOptions& options = in.options;
  double spacing = h;
  int passes = 1;
  FieldAlignedQuads best = first_valid_pass(in, h, spacing, passes, graph);
  best.pass_kept = passes;
  std::vector<double> pass_seconds = best.pass_seconds;
  const double goal = polygons_area(best.vertices, best.faces) / (h * h);
  auto miss = [goal](size_t faces) { return std::abs(static_cast<double>(faces) / goal - 1); };
  size_t faces = best.faces.size();
  while (goal > 0 && best.status == QuadMeshStatus::Valid && passes < options.max_passes &&
         miss(faces) > options.face_count_tolerance && faces > 0) {
    spacing *= std::sqrt(static_cast<double>(faces) / goal);
    FieldAlignedQuads again;
    PlanGraph again_graph;
    try {
      again = remesh_at(in, spacing, h, &again_graph);
    } catch (const NumericalFailure&) {
      break;
    }
    pass_seconds.push_back(again.pass_seconds.front());
    if (again.status != QuadMeshStatus::Valid) break;
    ++passes;
    faces = again.faces.size();
    if (miss(faces) < miss(best.faces.size())) {
      again.pass_kept = passes;
      best = std::move(again);
      graph = std::move(again_graph);
    }
  }
  best.passes = passes;
  best.pass_seconds = std::move(pass_seconds);
  best.edge_length = h;
  return best;
}

}  // namespace

std::optional<FieldAlignedQuadsMeshData> field_aligned_quads_mesh_data(const PlanTriangleMesh& mesh,
                                                                       const std::vector<ConstraintChain>& chains) {
  // The sampler's checks of M first: the grid and corners index its
  // vertices, which chain_polylines, made first, checks.
  if (mesh.triangles.rows() == 0 || mesh.vertices.rows() < 3 || !mesh.vertices.allFinite()) return std::nullopt;
  try {
    return FieldAlignedQuadsMeshData{chain_polylines(mesh, chains), cross_field_sampler_mesh(mesh)};
  } catch (const InputError&) {
    return std::nullopt;  // thrown again, in order, when field_aligned_quads makes them
  }
}

FieldAlignedQuads field_aligned_quads(const PlanTriangleMesh& mesh, const std::vector<ConstraintChain>& chains,
                                      const Eigen::VectorXd& angles, const FieldAlignedQuadsOptions& options,
                                      const std::vector<SingularPoint>& singular_points,
                                      std::optional<FieldAlignedQuadsMeshData> made) {
  const auto start = std::chrono::steady_clock::now();
  check_options(options);
  // The sampler (grid and vertex crosses) and the chains' polylines read the
  // mesh only: made already, or two independent jobs, one each on two
  // threads (3-4 % of form-diagram's CPU time each on the Table 1 rows). An
  // error is the sampler's first, as when they ran in turn.
  std::optional<CrossFieldSampler> sampler;
  ChainPolylines lines;
  if (made) {
    sampler.emplace(mesh, angles, std::move(made->sampler));
    lines = std::move(made->lines);
  } else {
    const double mesh_cost = static_cast<double>(mesh.triangles.rows());
    run_parallel_jobs({[&] { sampler.emplace(mesh, angles); }, [&] { lines = chain_polylines(mesh, chains); }},
                      {mesh_cost, mesh_cost}, {/*min_cost_for_thread=*/4096});
  }
  const CrossFieldSampler& field = *sampler;
  const double setup_seconds = seconds_since(start);
  const double h = choose_edge_length(options, lines.area, lines.perimeter);
  const RemeshInput in{field, lines, chains, singular_points, options};
  PlanGraph graph;
  FieldAlignedQuads out =
      options.match_face_count ? remesh_for_face_count(in, h, graph) : remesh_for_vertex_count(in, h, graph);
  // After the search, so that the pass it keeps does not change.
  const auto retracting = std::chrono::steady_clock::now();
  if (options.retract_t_junction_lines) retract_lines_at_t_junctions(field, chains, graph, out);
  out.retraction_seconds = seconds_since(retracting);
  out.setup_seconds = setup_seconds;
  out.seconds = seconds_since(start);
  return out;
}

}  // namespace voussoir
