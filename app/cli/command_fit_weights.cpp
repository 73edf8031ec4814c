// voussoir fit-weights IN.json -o OUT.json: power weights that fit a
// self-supporting mesh (Liu et al. 2013 Sec. 3.4, the QP of Eq. 15).

#include <algorithm>
#include <iostream>
#include <memory>

#include "app/cli/commands.h"
#include "app/cli/option_checks.h"
#include "core/power/scene_fit_weights.h"
#include "core/scene_io.h"

namespace voussoir::cli {

void add_fit_weights_command(CLI::App& app) {
  struct Arguments {
    std::string input, output;
    int fixed_vertex = 0;
    bool from_zero = false, verbose = false;
  };
  auto args = std::make_shared<Arguments>();
  CLI::App* command = app.add_subcommand(
      "fit-weights",
      "Fit power weights to a self-supporting triangle mesh: minimise the vertical disequilibrium "
      "sum_i (sum_j star_ij (z_i - z_j) - F_i)^2 over the unsupported vertices subject to a non-negative Hodge "
      "star on every interior edge (the triangulation is kept). Writes weights, force_densities (the fitted "
      "Hodge stars; 0 on boundary edges, which join supports) and report.objective, report.constraint_violation, "
      "report.min_hodge_star, report.outer_iterations, report.seconds. Vertices are not changed. See "
      "docs/power-diagrams.md.");
  command->add_option("input", args->input, "Scene with vertices (x, y, z), triangle faces, supports, loads")
      ->required()
      ->check(InputFile);
  command->add_option("-o,--output", args->output, "Output scene file (written atomically)")->required();
  command->add_option("--fixed-vertex", args->fixed_vertex, "Vertex whose weight is fixed (shift invariance)")
      ->capture_default_str();
  command->add_flag("--from-zero", args->from_zero, "Start from zero weights even if the file has \"weights\"");
  command->add_flag("--verbose", args->verbose, "Print the augmented-Lagrangian updates");

  command->callback([args] {
    Scene scene = read_scene(args->input);
    SceneFitWeightsOptions options;
    options.fixed_vertex = args->fixed_vertex;
    options.from_zero = args->from_zero;
    options.verbose = args->verbose;
    const SceneFitWeightsResult fitted = fit_scene_weights(scene, args->input, options);
    const WeightsFromMeshResult& result = fitted.fit;
    const double height_difference = fitted.reproduced_max_height_difference, diagonal = fitted.diagonal;
    write_scene(scene, args->output);
    std::cout << "fit-weights: " << scene.num_vertices() << " vertices, " << result.edges.rows() << " edges, objective "
              << result.objective << " (relative " << result.relative_objective << "), min Hodge star "
              << result.min_hodge_star << ", " << result.num_active_edges << " edges at the bound, "
              << result.outer_iterations << " updates, " << result.seconds << " s";
    if (height_difference >= 0)
      std::cout << "; the weights' mesh differs from the input by " << height_difference / diagonal
                << " of the diagonal, " << height_difference / std::max(fitted.height_range, 1e-300)
                << " of the height range";
    std::cout << "\nfit-weights: " << result.message << "\nwrote " << args->output << "\n";
  });
}

}  // namespace voussoir::cli
