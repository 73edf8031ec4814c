// voussoir vertical IN.json -o OUT.json (--zmax H | --scale R): vertical
// equilibrium to a height, as RhinoVAULT / COMPAS TNA take it (docs/tna.md).

#include <iostream>
#include <memory>

#include "app/cli/commands.h"
#include "app/cli/option_checks.h"
#include "app/cli/self_weight_options.h"
#include "core/scene_io.h"
#include "core/tna/scene_vertical.h"

namespace voussoir::cli {

void add_vertical_command(CLI::App& app) {
  struct Arguments {
    std::string input, output, area = "voronoi";
    double zmax = 0, scale = 1;
    SelfWeightArguments self_weight;
  };
  auto args = std::make_shared<Arguments>();
  CLI::App* command = app.add_subcommand(
      "vertical", "Vertical equilibrium to a height: the scale of the force densities that puts the highest "
                  "vertex at zmax (or a given scale), with fixed loads or self-weight");
  command->footer(
      "Writes every z, loads (with --self-weight also self_weight_loads, their self-weight part), force_densities "
      "(scale x q) and report.vertical (scale), report.self_weight, "
      "report.max_relative_residual. See docs/tna.md.");
  command->add_option("input", args->input, "Scene with force_densities (voussoir horizontal) and supports")
      ->required()
      ->check(InputFile);
  command->add_option("-o,--output", args->output, "Output scene file (written atomically)")->required();
  auto* zmax = command->add_option("--zmax", args->zmax, "Height of the highest unsupported vertex")->check(FiniteNumber);
  auto* scale = command->add_option("--scale", args->scale, "Multiply the force densities by R (COMPAS's scale)")
                    ->check(FinitePositive)
                    ->excludes(zmax);
  add_self_weight_options(command, args->self_weight);
  command->add_option("--area", args->area, "Dual area of triangles for --self-weight (polygons: midpoint cells)")
      ->check(CLI::IsMember({"voronoi", "barycentric"}))
      ->capture_default_str();

  command->callback([args, zmax, scale] {
    if (!zmax->count() && !scale->count()) throw CLI::RequiredError("--zmax or --scale");
    Scene scene = read_scene(args->input);
    SceneVerticalOptions options;
    if (zmax->count()) options.zmax = args->zmax;
    options.scale = args->scale;
    if (args->self_weight.given())
      options.self_weight =
          args->self_weight.options(args->area == "barycentric" ? DualArea::Barycentric : DualArea::Voronoi);
    const SceneVerticalResult result = solve_scene_vertical(scene, args->input, options);
    write_scene(scene, args->output);
    std::cout << "vertical: scale " << result.scale << ", highest vertex " << result.highest_vertex << " at z "
              << result.highest_height << ", max relative residual " << result.equilibrium.max_relative_residual;
    if (args->self_weight.given())
      std::cout << ", self-weight " << result.self_weight.iterations << " solves, load residual "
                << result.self_weight.load_residual;
    std::cout << ", " << result.seconds << " s\n"
              << "wrote " << args->output << "\n";
  });
}

}  // namespace voussoir::cli
