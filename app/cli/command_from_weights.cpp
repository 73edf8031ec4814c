// voussoir from-weights IN.json -o OUT.json: the self-supporting mesh of
// weighted points (Liu et al. 2013 Sec. 3.4, "Computing the 3D mesh").

#include <algorithm>
#include <iostream>
#include <memory>

#include "app/cli/commands.h"
#include "app/cli/option_checks.h"
#include "core/input_error.h"
#include "core/power/mesh_from_weights.h"
#include "core/scene_io.h"

namespace voussoir::cli {
namespace {

// Hidden vertices are legitimate (holes, Liu Sec. 3.2) but often mean a
// weight far too large for the plan: say how many, which, and the largest.
void warn_hidden_vertices(const std::string& input, const Scene& scene, const std::vector<int>& hidden) {
  Eigen::Index largest = 0;
  scene.weights.maxCoeff(&largest);
  const Eigen::Vector2d extent =
      scene.vertices.leftCols<2>().colwise().maxCoeff() - scene.vertices.leftCols<2>().colwise().minCoeff();
  std::cerr << "warning: " << input << ": " << hidden.size() << " of " << scene.num_vertices()
            << " vertices are hidden (empty power cells; they carry no force):";
  for (size_t k = 0; k < std::min<size_t>(hidden.size(), 8); ++k) std::cerr << " " << hidden[k];
  std::cerr << (hidden.size() > 8 ? " ... The largest" : ". The largest") << " weight is " << scene.weights[largest] << " at vertex " << largest
            << "; weights are areas in plan units squared (the plan's diagonal squared is " << extent.squaredNorm()
            << "): lower it if the holes are not intended.\n";
}

}  // namespace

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
      ->check(CLI::ExistingFile);
  command->add_option("-o,--output", args->output, "Output scene file (written atomically)")->required();
  command->add_option("--load-density", args->load_density,
                      "Loads are RHO x power-cell area instead of the file's \"loads\"")->check(FinitePositive);
  command->add_flag("--flip", args->flip,
                    "Use constrained Delaunay + edge flips (Sec. 3.2) even on convex domains without holes");

  command->callback([args] {
    Scene scene = read_scene(args->input);
    MeshFromWeightsOptions options;
    options.source = args->input;
    options.load_density_over_power_cell_area = args->load_density;
    options.always_flip = args->flip;
    if (scene.initial_triangles) options.initial_triangles = *scene.initial_triangles;
    const MeshFromWeightsResult result = mesh_from_weights(scene, options);
    if (!result.success) throw NumericalFailure(args->input + ": " + result.message);
    store_mesh_from_weights(result, scene);
    write_scene(scene, args->output);
    std::cout << "from-weights: " << result.triangles.rows() << " triangles (" << result.triangulation_method << ", "
              << result.edge_flips << " flips), " << result.hidden_vertices.size() << " hidden vertices, "
              << result.non_regular_edges.size() << " non-regular edges, " << result.segments.size()
              << " boundary segments, max relative residual " << result.max_relative_residual << ", "
              << result.seconds << " s\n"
              << "wrote " << args->output << std::endl;
    if (!result.hidden_vertices.empty()) warn_hidden_vertices(args->input, scene, result.hidden_vertices);
  });
}

}  // namespace voussoir::cli
