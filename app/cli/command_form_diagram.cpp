// voussoir form-diagram IN.json -o OUT.json: the initial form diagram Gamma_+
// (Panozzo et al. 2013 Sec. 4; core/remeshing/scene_form_diagram.h,
// docs/form-diagrams.md). `voussoir bestfit OUT.json` then fits on it.

#include <iostream>
#include <memory>

#include "app/cli/commands.h"
#include "app/cli/option_checks.h"
#include "core/remeshing/scene_form_diagram.h"
#include "core/scene_io.h"

namespace voussoir::cli {

void add_form_diagram_command(CLI::App& app) {
  struct Arguments {
    std::string input, output, pattern, heuristics;
    double edge_length = 0, supported_edge_weight = 0, anticlastic_threshold = 0, anticlastic_ratio = 0,
           anticlastic_part_ratio = 0;
    int target_vertices = 0, samples = 0;
  };
  auto args = std::make_shared<Arguments>();
  CLI::App* command = app.add_subcommand(
      "form-diagram",
      "Make the initial form diagram Gamma_+ from the scene's \"bestfit\" block (target, domain, supports): a quad "
      "pattern that follows the force flow (a cross field constrained by open edges, anticlastic parts and sharp "
      "features), or the Delaunay lattice. Writes its vertices, faces, supports, the \"field\" and report.form_diagram; "
      "`voussoir bestfit OUT.json` fits on it.");
  command->add_option("input", args->input, "Scene file with a \"bestfit\" block (docs/bestfit.md)")
      ->required()
      ->check(InputFile);
  command->add_option("-o,--output", args->output, "Output scene file (written atomically)")->required();
  auto* pattern = command->add_option("--pattern", args->pattern, "force-flow (default here) or lattice")
                      ->check(CLI::IsMember({"force-flow", "lattice"}));
  auto* heuristics = command->add_option("--heuristics", args->heuristics,
                                         "Constraints of the field: none, open-edges or all (default)")
                         ->check(CLI::IsMember({"none", "open-edges", "all"}));
  auto* supported_edge_weight =
      command->add_option("--supported-edge-weight", args->supported_edge_weight,
                          "With --heuristics all: soft weight of the field along supported boundary edges (1; 0: none)")
          ->check(CLI::NonNegativeNumber);
  auto* anticlastic_threshold =
      command->add_option("--anticlastic-threshold", args->anticlastic_threshold,
                          "With --heuristics all: triangles follow the minimal curvature where K < -T (largest "
                          "|k|)^2 (0.0001)")
          ->check(CLI::Range(0.0, 1.0));
  auto* anticlastic_ratio =
      command->add_option("--anticlastic-ratio", args->anticlastic_ratio,
                          "With --heuristics all: heuristic 2 only where also k_max > R |k_min|, so weakly "
                          "anticlastic parts stay free (0: every anticlastic triangle, the default)")
          ->check(CLI::Range(0.0, 1.0));
  auto* anticlastic_part_ratio =
      command->add_option("--anticlastic-part-ratio", args->anticlastic_part_ratio,
                          "With --heuristics all: heuristic 2 only in the anticlastic parts (connected) where "
                          "k_max > P |k_min| somewhere; a part below it everywhere stays free whole (" +
                              std::to_string(kFormDiagramAnticlasticPartRatio) + "; 0: every part)")
          ->check(CLI::Range(0.0, 1.0));
  auto* edge_length = command->add_option("--edge-length", args->edge_length, "Edge length h of Gamma_+")
                          ->check(CLI::PositiveNumber);
  auto* target_vertices = command->add_option("--target-vertices", args->target_vertices,
                                              "About how many vertices Gamma_+ gets when no edge length is given (500)")
                              ->check(CLI::Range(4, 1000000));
  auto* samples = command->add_option("--samples", args->samples, "Vertices of the dense plan mesh M (10000)")
                      ->check(CLI::Range(100, 10000000));
  command->callback([args, pattern, heuristics, supported_edge_weight, anticlastic_threshold, anticlastic_ratio,
                     anticlastic_part_ratio, edge_length, target_vertices, samples] {
    Scene scene = read_scene(args->input);
    SceneFormDiagramOverrides overrides;
    overrides.pattern = pattern->count() ? parse_form_diagram_pattern(args->pattern, "--pattern")
                                         : FormDiagramPattern::ForceFlow;
    if (heuristics->count()) overrides.heuristics = parse_field_heuristics(args->heuristics, "--heuristics");
    if (supported_edge_weight->count()) overrides.supported_edge_weight = args->supported_edge_weight;
    if (anticlastic_threshold->count()) overrides.anticlastic_threshold = args->anticlastic_threshold;
    if (anticlastic_ratio->count()) overrides.anticlastic_ratio = args->anticlastic_ratio;
    if (anticlastic_part_ratio->count()) overrides.anticlastic_part_ratio = args->anticlastic_part_ratio;
    if (edge_length->count()) overrides.edge_length = args->edge_length;
    if (target_vertices->count()) overrides.target_vertices = args->target_vertices;
    if (samples->count()) overrides.samples = args->samples;
    const SceneFormDiagramResult result = solve_scene_form_diagram(scene, args->input, overrides);
    write_scene(scene, args->output);
    std::cout << "form-diagram: " << to_string(result.spec.pattern) << ", " << result.vertices << " vertices, "
              << result.faces << " faces";
    if (result.spec.pattern == FormDiagramPattern::ForceFlow)
      std::cout << ", " << 100 * result.gamma_faces.quad_share << " % quads of the faces of Gamma ("
                << 100 * result.quality.quad_share << " % of the cells of Gamma_+, supported edges kept), "
                << 100 * result.quality.length_share_in_range << " % of the edges 0.6-1.5 h long, edge angle mean "
                << result.quality.angle_mean_degrees << " deg (p95 " << result.quality.angle_p95_degrees << "), "
                << result.field.report.singularities << " singularities";
    std::cout << ", " << result.seconds << " s\nwrote " << args->output << "\n";
  });
}

}  // namespace voussoir::cli
