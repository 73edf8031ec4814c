#include "core/blocks/block_fields.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/bestfit/form_diagram_grid.h"
#include "core/bestfit/hausdorff_distance.h"
#include "core/bestfit/height_target.h"
#include "core/input_error.h"
#include "core/remeshing/field_aligned_quads.h"

namespace voussoir {
namespace {

std::vector<Eigen::Vector2d> loop_points(const Eigen::MatrixXd& plan, const std::vector<int>& loop) {
  std::vector<Eigen::Vector2d> points;
  for (int v : loop) points.emplace_back(plan(v, 0), plan(v, 1));
  return points;
}

// Maximal runs of boundary edges with both ends supported, as polylines
// (a wholly supported loop closes on itself).
std::vector<std::vector<Eigen::Vector2d>> supported_stretches(const Eigen::MatrixXd& plan,
                                                              const std::vector<std::vector<int>>& loops,
                                                              const std::vector<bool>& supported) {
  std::vector<std::vector<Eigen::Vector2d>> stretches;
  for (const auto& loop : loops) {
    const size_t n = loop.size();
    auto edge_supported = [&](size_t k) { return supported[loop[k]] && supported[loop[(k + 1) % n]]; };
    size_t start = 0;  // an edge that is not supported, so runs do not wrap
    while (start < n && edge_supported(start)) ++start;
    if (start == n) {
      std::vector<Eigen::Vector2d> closed = loop_points(plan, loop);
      closed.push_back(closed.front());
      stretches.push_back(closed);
      continue;
    }
    std::vector<Eigen::Vector2d> run;
    for (size_t step = 1; step <= n; ++step) {
      const size_t k = (start + step) % n;
      if (edge_supported(k)) {
        if (run.empty()) run.emplace_back(plan(loop[k], 0), plan(loop[k], 1));
        run.emplace_back(plan(loop[(k + 1) % n], 0), plan(loop[(k + 1) % n], 1));
      } else if (!run.empty()) {
        stretches.push_back(run);
        run.clear();
      }
    }
    if (!run.empty()) stretches.push_back(run);
  }
  return stretches;
}

// The fan triangles of S's faces with positive plan area. A face of a
// force-flow diagram may have a straight corner (a T-junction, Panozzo
// Sec. 4.3), whose fan triangle is flat in plan: it covers no point of the
// plan, so the height field is the same without it, and the mesh target
// refuses flat triangles.
TriangleMesh plan_covering_triangles(TriangleMesh mesh) {
  const Eigen::Vector2d lo = mesh.vertices.leftCols<2>().colwise().minCoeff().transpose();
  const Eigen::Vector2d hi = mesh.vertices.leftCols<2>().colwise().maxCoeff().transpose();
  const double extent = std::max((hi - lo).maxCoeff(), 1e-12);
  Eigen::Index kept = 0;
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    const Eigen::Vector2d a = mesh.vertices.row(mesh.triangles(t, 0)).head<2>().transpose();
    const Eigen::Vector2d b = mesh.vertices.row(mesh.triangles(t, 1)).head<2>().transpose();
    const Eigen::Vector2d c = mesh.vertices.row(mesh.triangles(t, 2)).head<2>().transpose();
    const double twice_area = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    if (std::abs(0.5 * twice_area) > 1e-14 * extent * extent) mesh.triangles.row(kept++) = mesh.triangles.row(t);
  }
  mesh.triangles.conservativeResize(kept, 3);
  return mesh;
}

}  // namespace

BlockFields block_fields(const Scene& scene, const std::string& source, int samples) {
  const auto start = std::chrono::steady_clock::now();
  if (scene.faces.empty())
    throw InputError(source, "faces", "are missing: there is no surface to cut into blocks",
                     "run `voussoir bestfit` or `voussoir from-weights` first");
  const Eigen::MatrixXd plan = scene.vertices.leftCols<2>();
  const std::vector<std::vector<int>> loops = boundary_loops(plan, scene.faces);
  PlanDomain domain;
  domain.outer = loop_points(plan, loops.front());
  for (size_t k = 1; k < loops.size(); ++k) domain.holes.push_back(loop_points(plan, loops[k]));

  const std::vector<bool> supported = scene.supported_mask();
  std::vector<bool> on_boundary(supported.size(), false);
  for (const auto& loop : loops)
    for (int v : loop) on_boundary[v] = true;
  BlockFields fields;
  for (int v = 0; v < scene.num_vertices(); ++v)
    if (supported[v] && !on_boundary[v]) fields.pillars.emplace_back(plan(v, 0), plan(v, 1));

  PlanMeshConstraints constraints;
  constraints.supports.boundary_polylines = supported_stretches(plan, loops, supported);
  const double diagonal = (plan.colwise().maxCoeff() - plan.colwise().minCoeff()).norm();
  constraints.supports.tolerance = 1e-9 * diagonal;
  constraints.source = source;
  const TriangleMesh surface = plan_covering_triangles(triangle_mesh(scene.vertices, scene.faces));
  const std::unique_ptr<HeightTarget> height = make_mesh_target(surface.vertices, surface.triangles, source);

  FormDiagramFieldOptions options;
  options.mesh.min_samples = samples;
  options.heuristics.heuristics = FieldHeuristics::All;
  options.heuristics.detect_features = false;
  options.heuristics.supported_edge_weight = 0;  // Q as before: heuristic 4 was measured on Gamma_+ only
  options.heuristics.anticlastic_part_ratio = 0;  // Q as before: every anticlastic part constrained
  options.heuristics.source = source;
  auto cross = std::make_shared<FormDiagramField>(compute_form_diagram_field(domain, *height, constraints, options));

  ForceFlowOptions line_constraints;
  line_constraints.heuristics = FieldHeuristics::OpenEdges;
  line_constraints.symmetry = 2;
  line_constraints.source = source;
  NRosyOptions line_options;
  line_options.symmetry = 2;
  const ForceFlowConstraints open_edges =
      force_flow_constraints(cross->mesh, cross->edges, cross->chains, *height, line_constraints);
  fields.line = std::make_shared<DirectionField>(
      solve_nrosy_field(cross->mesh, cross->edges, open_edges.constraints, line_options));
  fields.locator = std::make_shared<CrossFieldSampler>(cross->mesh, fields.line->angles);
  fields.cross = std::move(cross);
  fields.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return fields;
}

namespace {

FieldAlignedQuads remesh_blocks(const BlockFields& fields, double block_size, const std::string& source) {
  FieldAlignedQuadsOptions options;
  options.edge_length = block_size;
  options.match_face_count = block_size > 0;  // block size 0: about 500 vertices
  // Measured on Gamma_+ only (docs/form-diagrams.md): Q keeps the spacing
  // rules it was measured with.
  options.continue_t_junctions = false;
  options.collapse_short_edges = false;
  options.retract_t_junction_lines = false;
  options.test_ratio = 0.5;
  options.seed_ratio = 0.8;
  FieldAlignedQuads quads =
      field_aligned_quads(fields.cross->mesh, fields.cross->chains, fields.cross->field.angles, options);
  if (quads.status != QuadMeshStatus::Valid)
    throw NumericalFailure(source + ": blocks: the quad mesh Q failed its own check: " + quads.message + " (" +
                           std::to_string(quads.vertices.rows()) + " vertices; nothing was written)");
  return quads;
}

}  // namespace

BlockQuads field_aligned_block_quads(const BlockFields& fields, double block_size, const std::string& source) {
  BlockQuads out;
  const FieldAlignedQuads quads = remesh_blocks(fields, block_size, source);
  out.passes = quads.passes;
  out.spacing = quads.spacing;
  PlanPolygonMesh& mesh = out.mesh;
  mesh.points = quads.vertices;
  mesh.faces = quads.faces;
  mesh.supported.resize(static_cast<size_t>(quads.vertices.rows()));
  for (Eigen::Index v = 0; v < quads.vertices.rows(); ++v) mesh.supported[v] = quads.vertex_flags[v].supported_edge;
  for (const Eigen::Vector2d& pillar : fields.pillars) {
    Eigen::Index nearest = 0;
    (quads.vertices.rowwise() - pillar.transpose()).rowwise().squaredNorm().minCoeff(&nearest);
    mesh.supported[nearest] = true;
  }
  return out;
}

PlanDirectionField block_orientation_field(const BlockFields& fields) {
  // The locator refers to the mesh held by `cross`: keep both alive.
  return [cross = fields.cross, locator = fields.locator, line = fields.line](const Eigen::Vector2d& p) -> Eigen::Vector2d {
    const int t = locator->locate(p);
    if (t < 0) return Eigen::Vector2d::UnitX();
    const double angle = line->angles(t);
    return {std::cos(angle), std::sin(angle)};
  };
}

}  // namespace voussoir
