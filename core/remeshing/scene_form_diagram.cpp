#include "core/remeshing/scene_form_diagram.h"

#include <chrono>
#include <cmath>

#include "core/bestfit/scene_bestfit.h"
#include "core/bestfit/support_selection.h"
#include "core/input_error.h"
#include "core/network.h"

namespace voussoir {
namespace {

using json = nlohmann::json;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Domain area from the outer loop and holes (shoelace), for the size check.
double domain_area(const PlanDomain& domain) {
  auto area = [](const std::vector<Eigen::Vector2d>& loop) {
    double twice = 0;
    for (size_t k = 0; k < loop.size(); ++k) {
      const Eigen::Vector2d& a = loop[k];
      const Eigen::Vector2d& b = loop[(k + 1) % loop.size()];
      twice += a.x() * b.y() - a.y() * b.x();
    }
    return std::abs(twice) / 2;
  };
  double total = area(domain.outer);
  for (const auto& hole : domain.holes) total -= area(hole);
  return total;
}

// Refuses an edge length whose quad-dominant Gamma_+ would exceed the size
// best-fit accepts (about area / h^2 vertices).
void check_form_diagram_size(const PlanDomain& domain, double edge_length, const std::string& source) {
  if (edge_length <= 0) return;
  const double estimated = domain_area(domain) / (edge_length * edge_length);
  if (estimated <= kMaxGeneratedVertices) return;
  const double smallest = 1.001 * edge_length * std::sqrt(estimated / kMaxGeneratedVertices);
  throw InputError(source, "bestfit.domain.edge_length",
                   "= " + std::to_string(edge_length) + " would make about " +
                       std::to_string(static_cast<long long>(estimated)) + " form-diagram vertices (at most " +
                       std::to_string(static_cast<long long>(kMaxGeneratedVertices)) + " are supported)",
                   "use an edge length of at least " + std::to_string(smallest));
}

json form_diagram_report(const SceneFormDiagramResult& result) {
  json report = {{"pattern", to_string(result.spec.pattern)},
                 {"vertices", result.vertices},
                 {"faces", result.faces},
                 {"seconds", result.seconds}};
  if (result.spec.pattern == FormDiagramPattern::Lattice) return report;
  const FormDiagramField::Report& field = result.field.report;
  const QuadMeshQuality& quality = result.quality;
  report["heuristics"] = to_string(result.spec.heuristics);
  report["edge_length"] = result.quads.edge_length;
  report["plan_mesh_vertices"] = field.vertices;
  report["plan_mesh_triangles"] = field.triangles;
  report["hard_constrained_triangles"] = field.hard;
  report["soft_constrained_triangles"] = field.soft;
  report["supported_edge_triangles"] = field.supported_edge_triangles;
  report["field_energy"] = field.energy;
  report["singularities"] = field.singularities;
  report["singularity_index_sum"] = static_cast<double>(field.index_sum_numerator) / result.field.field.symmetry;
  report["angle_mean_deg"] = quality.angle_mean_degrees;
  report["angle_p95_deg"] = quality.angle_p95_degrees;
  // The headline share is over the faces of Gamma (Panozzo Sec. 4.2 removes the supported edges).
  report["gamma_quad_share"] = result.gamma_faces.quad_share;
  report["gamma_faces"] = result.gamma_faces.faces;
  report["cell_quad_share"] = quality.quad_share;
  report["anticlastic_threshold"] = result.spec.anticlastic_threshold;
  report["anticlastic_ratio"] = result.spec.anticlastic_ratio;
  report["anticlastic_part_ratio"] = result.spec.anticlastic_part_ratio;
  report["anticlastic_parts"] = field.anticlastic_parts;
  report["anticlastic_parts_left_free"] = field.anticlastic_parts_left_free;
  report["valence4_share"] = quality.valence4_share;
  report["edge_length_share_in_range"] = quality.length_share_in_range;
  report["chain_distance"] = quality.chain_distance;
  report["crossing_edges"] = quality.crossing_edges;
  report["field_seconds"] = field.seconds;
  report["t_junction_lines"] = result.quads.t_junction_lines;
  report["short_edge_collapses"] = result.quads.short_edge_collapses;
  report["t_junction_retractions"] = result.quads.t_junction_retractions;
  report["t_junction_lines_removed"] = result.quads.t_junction_lines_removed;
  report["streamline_spacing"] = result.quads.spacing;
  report["remeshing_passes"] = result.quads.passes;
  report["remeshing_seconds"] = result.quads.seconds;
  // Wall clock of each stage of `seconds` (T_Gamma+), so that speed is measured stage by stage.
  const double stages = field.seconds + result.quads.seconds + result.quality_seconds;
  report["stage_seconds"] = {{"plan_mesh", field.mesh_seconds},
                             {"plan_mesh_passes", field.mesh_passes},
                             {"mesh_edges", field.edges_seconds},
                             {"curvature", field.curvature_seconds},
                             {"other_constraints", field.constraint_seconds - field.edges_seconds - field.curvature_seconds},
                             {"field_solve", field.field_seconds},
                             {"remeshing_setup", result.quads.setup_seconds},
                             {"remeshing_passes", result.quads.pass_seconds},
                             {"remeshing_pass_kept", result.quads.pass_kept},
                             {"kept_pass_tracing", result.quads.streamline_seconds},
                             {"kept_pass_arrangement", result.quads.arrangement_seconds},
                             {"retraction", result.quads.retraction_seconds},
                             {"quality", result.quality_seconds},
                             {"rest", result.seconds - stages}};
  return report;
}

// Gamma_+ by the cross field and the field-aligned remesher.
void force_flow_form_diagram(const PlanDomain& domain, const HeightTarget& target, const SupportsSpec& supports,
                             const std::string& source, SceneFormDiagramResult& result) {
  PlanMeshConstraints constraints;
  constraints.supports = supports.selection;
  constraints.supported_curves = supports.curves;
  constraints.source = source;
  FormDiagramFieldOptions options;
  options.mesh.min_samples = result.spec.samples;
  options.heuristics.heuristics = result.spec.heuristics;
  options.heuristics.supported_edge_weight = result.spec.supported_edge_weight;
  options.heuristics.anticlastic_threshold = result.spec.anticlastic_threshold;
  options.heuristics.anticlastic_ratio = result.spec.anticlastic_ratio;
  options.heuristics.anticlastic_part_ratio = result.spec.anticlastic_part_ratio;
  options.heuristics.source = source;
  // Supported curves inside the domain must be chains of Gamma_+ as
  // features are: the remesher keeps them as lines.
  auto remesher_chains = [](const FormDiagramField& field) {
    std::vector<ConstraintChain> chains = field.chains;
    for (ConstraintChain& chain : chains)
      if (chain.kind == ConstraintKind::SupportedEdge && !chain.boundary) chain.kind = ConstraintKind::Feature;
    chains.insert(chains.end(), field.detected_features.begin(), field.detected_features.end());
    return chains;
  };
  // What the remesher reads of M alone is made while the field is solved,
  // and a copy of its point location for the quality figures (rebuilding it
  // there was most of their time).
  std::optional<FieldAlignedQuadsMeshData> made;
  std::optional<CrossFieldSamplerMesh> quality_mesh;
  result.field = compute_form_diagram_field(domain, target, constraints, options, [&](const FormDiagramField& field) {
    made = field_aligned_quads_mesh_data(field.mesh, remesher_chains(field));
    if (made) quality_mesh = made->sampler;
  });
  const std::vector<ConstraintChain> chains = remesher_chains(result.field);
  FieldAlignedQuadsOptions remesh;
  remesh.edge_length = result.spec.edge_length;
  remesh.target_vertices = result.spec.target_vertices;
  std::vector<SingularPoint> singular;
  for (const auto& singularity : result.field.field.singularities)
    singular.push_back({singularity.position, singularity.index_numerator});
  result.quads = field_aligned_quads(result.field.mesh, chains, result.field.field.angles, remesh, singular, std::move(made));
  if (result.quads.status != QuadMeshStatus::Valid)
    throw NumericalFailure(source + ": form-diagram: the field-aligned remeshing failed its own check: " +
                           result.quads.message + " (" + std::to_string(result.quads.vertices.rows()) +
                           " vertices, " + std::to_string(result.quads.faces.size()) + " faces; nothing was written)");
  const auto measuring = std::chrono::steady_clock::now();
  std::vector<Eigen::Vector2d> singular_points;
  for (const auto& singularity : singular) singular_points.push_back(singularity.position);
  result.quality = quad_mesh_quality(result.quads, result.field.mesh, chains, result.field.field.angles, singular_points,
                                     {}, std::move(quality_mesh));
  result.quality_seconds = seconds_since(measuring);
}

}  // namespace

FormDiagramPattern parse_form_diagram_pattern(const std::string& text, const std::string& source,
                                              const std::string& element) {
  if (text == "lattice") return FormDiagramPattern::Lattice;
  if (text == "force-flow") return FormDiagramPattern::ForceFlow;
  throw InputError(source, element, "is \"" + text + "\"", "write \"force-flow\" or \"lattice\"");
}

const char* to_string(FormDiagramPattern pattern) {
  return pattern == FormDiagramPattern::ForceFlow ? "force-flow" : "lattice";
}

FormDiagramSpec read_form_diagram_spec(const json& block, const std::string& source,
                                       const SceneFormDiagramOverrides& overrides) {
  FormDiagramSpec spec;
  const json empty = json::object();
  const json& domain = block.contains("domain") && block["domain"].is_object() ? block["domain"] : empty;
  auto text = [&](const char* key) {
    if (!domain[key].is_string())
      throw InputError(source, std::string("bestfit.domain.") + key, "must be a string", "see docs/form-diagrams.md");
    return domain[key].get<std::string>();
  };
  auto number = [&](const char* key) {
    if (!domain[key].is_number())
      throw InputError(source, std::string("bestfit.domain.") + key, "must be a number", "see docs/form-diagrams.md");
    return domain[key].get<double>();
  };
  if (domain.contains("pattern")) spec.pattern = parse_form_diagram_pattern(text("pattern"), source);
  if (domain.contains("heuristics"))
    spec.heuristics = parse_field_heuristics(text("heuristics"), source, "bestfit.domain.heuristics");
  if (domain.contains("supported_edge_weight")) spec.supported_edge_weight = number("supported_edge_weight");
  if (domain.contains("anticlastic_threshold")) spec.anticlastic_threshold = number("anticlastic_threshold");
  if (domain.contains("anticlastic_ratio")) spec.anticlastic_ratio = number("anticlastic_ratio");
  if (domain.contains("anticlastic_part_ratio")) spec.anticlastic_part_ratio = number("anticlastic_part_ratio");
  if (domain.contains("edge_length")) spec.edge_length = number("edge_length");
  if (domain.contains("target_vertices")) spec.target_vertices = static_cast<int>(std::min(number("target_vertices"), 1e9));
  if (domain.contains("samples")) spec.samples = static_cast<int>(std::min(number("samples"), 1e9));
  if (overrides.pattern) spec.pattern = *overrides.pattern;
  if (overrides.heuristics) spec.heuristics = *overrides.heuristics;
  if (overrides.supported_edge_weight) spec.supported_edge_weight = *overrides.supported_edge_weight;
  if (overrides.anticlastic_threshold) spec.anticlastic_threshold = *overrides.anticlastic_threshold;
  if (overrides.anticlastic_ratio) spec.anticlastic_ratio = *overrides.anticlastic_ratio;
  if (overrides.anticlastic_part_ratio) spec.anticlastic_part_ratio = *overrides.anticlastic_part_ratio;
  if (overrides.edge_length) spec.edge_length = *overrides.edge_length;
  if (overrides.target_vertices) spec.target_vertices = *overrides.target_vertices;
  if (overrides.samples) spec.samples = *overrides.samples;
  if (!(spec.supported_edge_weight >= 0) || !std::isfinite(spec.supported_edge_weight))
    throw InputError(source, "bestfit.domain.supported_edge_weight", "must be a finite weight >= 0",
                     "give the soft weight of the field along supported edges (0: none; docs/fields.md)");
  if (!(spec.anticlastic_threshold >= 0 && spec.anticlastic_threshold <= 1))
    throw InputError(source, "bestfit.domain.anticlastic_threshold", "must be from 0 to 1",
                     "give the share of the largest squared curvature that -K must exceed for heuristic 2 (default "
                     "0.0001; docs/fields.md)");
  if (!(spec.anticlastic_ratio >= 0 && spec.anticlastic_ratio <= 1))
    throw InputError(source, "bestfit.domain.anticlastic_ratio", "must be from 0 to 1",
                     "give the share of |k_min| that k_max must exceed for heuristic 2 (default 0: every "
                     "anticlastic triangle; docs/fields.md)");
  if (!(spec.anticlastic_part_ratio >= 0 && spec.anticlastic_part_ratio <= 1))
    throw InputError(source, "bestfit.domain.anticlastic_part_ratio", "must be from 0 to 1",
                     "give the share of |k_min| that k_max must exceed somewhere in an anticlastic part for "
                     "heuristic 2 to constrain it (0: every part; docs/fields.md)");
  if (!(spec.edge_length >= 0) || !std::isfinite(spec.edge_length))
    throw InputError(source, "bestfit.domain.edge_length", "must be a finite length > 0", "give h in scene units");
  if (spec.target_vertices < 4 || spec.target_vertices > kMaxGeneratedVertices)
    throw InputError(source, "bestfit.domain.target_vertices", "must be from 4 to 1000000",
                     "give about how many vertices Gamma_+ should have (the paper: 500)");
  if (spec.samples < 100 || spec.samples > 10000000)
    throw InputError(source, "bestfit.domain.samples", "must be from 100 to 10000000",
                     "give the number of samples of the dense plan mesh (the paper: 10000)");
  return spec;
}

SceneFormDiagramResult solve_scene_form_diagram(Scene& scene, const std::string& source,
                                                const SceneFormDiagramOverrides& overrides) {
  const auto start = std::chrono::steady_clock::now();
  const json& block = bestfit_block(scene, source);
  SceneFormDiagramResult result;
  result.spec = read_form_diagram_spec(block, source, overrides);
  const TargetSpec target = read_target_spec(block, source);
  const SupportsSpec supports = read_supports_spec(block, source);

  Eigen::MatrixX2d plan;
  std::vector<std::vector<int>> faces;
  if (result.spec.pattern == FormDiagramPattern::ForceFlow) {
    const PlanDomain domain = read_domain_shape(block, source);
    check_form_diagram_size(domain, result.spec.edge_length, source);
    force_flow_form_diagram(domain, *target.target, supports, source, result);
    plan = result.quads.vertices;
    faces = result.quads.faces;
    scene.field = direction_field_samples(result.field.mesh, result.field.field);
  } else {
    FormDiagram lattice = build_lattice_form_diagram(read_domain_spec(block, source, supports));
    plan = lattice.vertices;
    faces = lattice.faces;
    scene.field.reset();
  }
  const Eigen::VectorXd heights = target.target->heights(plan);
  scene.vertices.resize(plan.rows(), 3);
  scene.vertices << plan, heights;
  scene.faces = faces;
  scene.edges = edges_from_faces(scene.faces);
  scene.edges_from_file = false;
  scene.supports = select_supports(plan, boundary_loops(plan, faces), supports.selection);
  if (result.spec.pattern == FormDiagramPattern::ForceFlow) result.gamma_faces = gamma_face_quads(faces, scene.supports);
  scene.loads.resize(0);
  scene.self_weight_loads.resize(0);
  scene.thickness.resize(0);
  scene.force_densities.resize(0);
  scene.weights.resize(0);
  // Fields of an earlier network would index vertices and edges that are gone.
  scene.force_diagram.reset();
  scene.boundary.reset();
  scene.segments.reset();
  scene.initial_triangles.reset();
  scene.target_heights.resize(0);
  result.vertices = scene.num_vertices();
  result.faces = static_cast<int>(faces.size());
  result.seconds = seconds_since(start);
  scene.report = json::object();
  scene.report["solved"] = "form-diagram";
  scene.report["form_diagram"] = form_diagram_report(result);
  return result;
}

BestFitResult solve_scene_bestfit_with_form_diagram(Scene& scene, const std::string& source,
                                                    const SceneBestFitOverrides& overrides,
                                                    SceneFormDiagramResult* form_diagram) {
  json form_report;
  if (scene.num_vertices() == 0 &&
      read_form_diagram_spec(bestfit_block(scene, source), source).pattern == FormDiagramPattern::ForceFlow) {
    SceneFormDiagramResult result = solve_scene_form_diagram(scene, source);
    form_report = scene.report["form_diagram"];
    if (form_diagram) *form_diagram = std::move(result);
  }
  BestFitResult result = solve_scene_bestfit(scene, source, overrides);
  if (!form_report.is_null()) scene.report["form_diagram"] = form_report;
  return result;
}

}  // namespace voussoir
