// voussoir equilibrium IN.json -o OUT.json: vertical equilibrium of a scene.

#include <iostream>
#include <memory>

#include "app/cli/commands.h"
#include "app/cli/option_checks.h"
#include "app/cli/self_weight_options.h"
#include "core/scene_equilibrium.h"
#include "core/scene_io.h"

namespace voussoir::cli {

void add_equilibrium_command(CLI::App& app) {
  struct Arguments {
    std::string input, output, area = "voronoi", measure = "plan";
    double load_density = 0, uniform_force_density = 0;
    SelfWeightArguments self_weight;
  };
  auto args = std::make_shared<Arguments>();
  CLI::App* command =
      app.add_subcommand("equilibrium", "Solve the heights of a thrust network with given force densities");
  command->footer(
      "Solves sum_j q_ij (z_i - z_j) = F_i at every unsupported vertex, z fixed at supports (loads positive "
      "downward). Writes the scene with every z (with --self-weight also loads and self_weight_loads, their "
      "self-weight part) and report.max_residual, report.max_relative_residual, report.seconds. See docs/cli.md.");
  command->add_option("input", args->input, "Scene file (docs/scene-format.md)")->required()->check(InputFile);
  command->add_option("-o,--output", args->output, "Output scene file (written atomically)")->required();
  auto* density = command->add_option("--load-density", args->load_density,
                                      "Compute loads as RHO x vertex dual area instead of reading \"loads\"")->check(FinitePositive);
  command->add_option("--area", args->area, "Dual area of triangles for --load-density and --self-weight (polygons: midpoint cells)")
      ->check(CLI::IsMember({"voronoi", "barycentric"}))
      ->capture_default_str();
  command->add_option("--measure", args->measure, "Measure areas in plan or on the surface")
      ->check(CLI::IsMember({"plan", "surface"}))
      ->capture_default_str();
  add_self_weight_options(command, args->self_weight)->excludes(density);
  auto* uniform = command->add_option("--uniform-force-density", args->uniform_force_density,
                                      "Give every edge this force density instead of reading \"force_densities\"")->check(FinitePositive);

  command->callback([args, density, uniform] {
    Scene scene = read_scene(args->input);
    SceneEquilibriumOptions options;
    if (density->count()) options.load_density = args->load_density;
    if (uniform->count()) options.uniform_force_density = args->uniform_force_density;
    options.area_kind = args->area == "barycentric" ? DualArea::Barycentric : DualArea::Voronoi;
    options.area_measure = args->measure == "surface" ? AreaMeasure::Surface : AreaMeasure::Plan;
    if (args->self_weight.given()) options.self_weight = args->self_weight.options(options.area_kind);
    const VerticalEquilibriumResult result = solve_scene_equilibrium(scene, args->input, options);
    write_scene(scene, args->output);
    std::cout << "equilibrium: " << result.num_unsupported << " unsupported vertices, " << scene.num_edges()
              << " edges, max relative residual " << result.max_relative_residual << ", "
              << scene.report["seconds"].get<double>() << " s\n";
    if (args->self_weight.given())
      std::cout << "self-weight: " << scene.report["self_weight"]["iterations"].get<int>()
                << " solves, load residual " << scene.report["self_weight"]["load_residual"].get<double>() << "\n";
    std::cout << "wrote " << args->output << "\n";
  });
}

}  // namespace voussoir::cli
