// voussoir from-weights IN.json -o OUT.json: the self-supporting mesh of
// weighted points (Liu et al. 2013 Sec. 3.4, "Computing the 3D mesh").

#include <iostream>
#include <memory>

#include "app/cli/commands.h"
#include "app/cli/option_checks.h"
#include "core/power/scene_from_weights.h"
#include "core/scene_io.h"

namespace voussoir::cli {

void add_from_weights_command(CLI::App& app) {
  struct Arguments {
    std::string input, output;
    double load_density = 0;
    bool flip = false;
  };
  auto args = std::make_shared<Arguments>();
  CLI::App* command = app.add_subcommand(
      "from-weights",
      "Build the regular triangulation of the weighted points (power weights, |x-p|^2 - w), its power diagram, "
      "force densities (Hodge stars) and the heights of the self-supporting mesh. Writes faces, edges, "
      "force_densities, every z, force_diagram, segments and report.hidden_vertices, report.non_regular_edges, "
      "report.max_relative_residual, report.edge_flips, report.seconds. See docs/power-diagrams.md.");
  command->add_option("input", args->input, "Scene with vertices, weights, supports, loads (optional boundary, segments)")
      ->required()
      ->check(InputFile);
  command->add_option("-o,--output", args->output, "Output scene file (written atomically)")->required();
  command->add_option("--load-density", args->load_density,
                      "Loads are RHO x power-cell area instead of the file's \"loads\"")->check(FinitePositive);
  command->add_flag("--flip", args->flip,
                    "Use constrained Delaunay + edge flips (Liu Sec. 3.2) even on convex domains without holes");

  command->callback([args] {
    Scene scene = read_scene(args->input);
    SceneFromWeightsOptions options;
    options.load_density = args->load_density;
    options.always_flip = args->flip;
    const SceneFromWeightsResult solved = solve_scene_from_weights(scene, args->input, options);
    const MeshFromWeightsResult& result = solved.mesh;
    write_scene(scene, args->output);
    std::cout << "from-weights: " << result.triangles.rows() << " triangles ("
              << triangulation_method_name(result.triangulation_method) << ", " << result.edge_flips << " flips), "
              << result.hidden_vertices.size() << " hidden vertices, "
              << result.non_regular_edges.size() << " non-regular edges, " << result.segments.size()
              << " boundary segments, max relative residual " << result.max_relative_residual << ", "
              << result.seconds << " s\n"
              << "wrote " << args->output << std::endl;
    if (!solved.hidden_vertices_warning.empty()) std::cerr << solved.hidden_vertices_warning << "\n";
  });
}

}  // namespace voussoir::cli
