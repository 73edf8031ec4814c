#pragma once
// The `voussoir form-diagram` job: the initial form diagram Gamma_+ of
// Panozzo et al. 2013 Sec. 4 from the scene's "bestfit" block (target,
// domain, supports; docs/form-diagrams.md). With `pattern: force-flow` the
// plan is meshed densely, the heuristics of Panozzo Sec. 4.1 constrain a
// cross field (Panozzo Eq. 8-10, core/fields/form_diagram_field.h) and the
// field-aligned quad-dominant remesher extracts Gamma_+
// (core/remeshing/field_aligned_quads.h); with `pattern: lattice` it is the
// Delaunay lattice best-fit has always generated. The scene then holds
// Gamma_+ (vertices with z = H, faces, supports), the field and the quality
// figures, so that `voussoir bestfit` fits on it.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "core/bestfit/bestfit_spec.h"
#include "core/fields/form_diagram_field.h"
#include "core/remeshing/field_aligned_quads.h"
#include "core/remeshing/quad_mesh_quality.h"
#include "core/scene.h"

namespace voussoir {

enum class FormDiagramPattern { Lattice, ForceFlow };

// `bestfit.domain.pattern`, `heuristics`, `supported_edge_weight`, `anticlastic_threshold`,
// `anticlastic_ratio`, `anticlastic_part_ratio`, `edge_length`, `target_vertices`, `samples`.
// Gamma_+'s default part ratio P (form-diagram, and bestfit with `pattern:
// force-flow`; the CLI's help prints it). ForceFlowOptions keeps the paper's
// 0 (every anticlastic triangle), which `blocks`' Q sets explicitly as
// measured. A part weakly anticlastic everywhere arches on any cross and is
// left free: at the defaults that frees the Stairs' ends, Tristar's and
// Spiral's parts (largest R <= 0.50) and keeps every other example's (R about
// 0.98 or more); docs/form-diagrams.md, The Stairs: anticlastic parts.
constexpr double kFormDiagramAnticlasticPartRatio = 2.0 / 3;

struct FormDiagramSpec {
  FormDiagramPattern pattern = FormDiagramPattern::Lattice;
  FieldHeuristics heuristics = FieldHeuristics::All;
  double edge_length = 0;     // h of Gamma_+; 0: chosen for target_vertices
  int target_vertices = 500;  // the paper's resolution (Panozzo Sec. 4.2)
  int samples = 10000;        // at least this many vertices in M (Panozzo Sec. 4.2)
  double supported_edge_weight = ForceFlowOptions().supported_edge_weight;  // with `all` (core/fields/force_flow_constraints.h)
  // With `all`: heuristic 2 constrains triangles with K < -threshold (largest |k|)^2 (docs/fields.md).
  double anticlastic_threshold = ForceFlowOptions().anticlastic_threshold;
  // ... and k_max > ratio |k_min| when the ratio is > 0 (core/fields/force_flow_constraints.h).
  double anticlastic_ratio = ForceFlowOptions().anticlastic_ratio;
  // ... and only in the anticlastic parts with k_max > part ratio |k_min| somewhere
  // (core/fields/anticlastic_parts.h), kFormDiagramAnticlasticPartRatio.
  double anticlastic_part_ratio = kFormDiagramAnticlasticPartRatio;
};

// What the command line may set over the block.
struct SceneFormDiagramOverrides {
  std::optional<FormDiagramPattern> pattern;
  std::optional<FieldHeuristics> heuristics;
  std::optional<double> edge_length;
  std::optional<int> target_vertices;
  std::optional<int> samples;
  std::optional<double> supported_edge_weight;
  std::optional<double> anticlastic_threshold;
  std::optional<double> anticlastic_ratio;
  std::optional<double> anticlastic_part_ratio;
};

// "lattice" or "force-flow"; anything else is an InputError naming `element`.
FormDiagramPattern parse_form_diagram_pattern(const std::string& text, const std::string& source,
                                              const std::string& element = "bestfit.domain.pattern");
const char* to_string(FormDiagramPattern pattern);

// Throws InputError naming the element for a malformed option.
FormDiagramSpec read_form_diagram_spec(const nlohmann::json& block, const std::string& source,
                                       const SceneFormDiagramOverrides& overrides = {});

struct SceneFormDiagramResult {
  FormDiagramSpec spec;
  FormDiagramField field;   // M, its chains and the cross field (force-flow only)
  FieldAlignedQuads quads;  // Gamma_+ with its counters (force-flow only)
  QuadMeshQuality quality;  // against the field (force-flow only)
  GammaFaceQuads gamma_faces;  // the quad share without the cells on supported edges (force-flow only)
  int vertices = 0, faces = 0;
  double seconds = 0;       // T_Gamma+ of Panozzo Table 1
  double quality_seconds = 0;  // of which the quality figures (force-flow only)
};

// Inputs: a scene with a "bestfit" block and no form diagram yet.
// Output: the scene holds Gamma_+ and report.form_diagram; the result its figures.
// Throws InputError (bad block, a domain with no interior, contradicting
// constraints, a Gamma_+ beyond kMaxGeneratedVertices) or NumericalFailure
// (a remeshing that fails its own planarity check), the scene unchanged.
SceneFormDiagramResult solve_scene_form_diagram(Scene& scene, const std::string& source,
                                                const SceneFormDiagramOverrides& overrides = {});

// `voussoir bestfit`: when the scene has no form diagram and its domain asks
// for `pattern: force-flow`, Gamma_+ is made first (its report kept as
// report.form_diagram); then solve_scene_bestfit (core/bestfit/scene_bestfit.h).
BestFitResult solve_scene_bestfit_with_form_diagram(Scene& scene, const std::string& source,
                                                    const SceneBestFitOverrides& overrides = {},
                                                    SceneFormDiagramResult* form_diagram = nullptr);

}  // namespace voussoir
