// voussoir horizontal IN.json -o OUT.json: the force diagram of a form
// diagram, horizontal equilibrium as RhinoVAULT / COMPAS TNA take it (docs/tna.md).

#include <iostream>
#include <memory>

#include "app/cli/commands.h"
#include "app/cli/option_checks.h"
#include "app/cli/terminal_progress.h"
#include "core/scene_io.h"
#include "core/tna/scene_horizontal.h"

namespace voussoir::cli {

void add_horizontal_command(CLI::App& app) {
  struct Arguments {
    std::string input, output;
    SceneHorizontalOptions options;
    double sag = 0;
    std::string start = "scene";
  };
  auto args = std::make_shared<Arguments>();
  CLI::App* command = app.add_subcommand(
      "horizontal", "Horizontal equilibrium: the force diagram of the form diagram by least-squares parallelisation");
  command->footer(
      "Writes the plan, force_densities (|e*|/|e|), \"force_diagram\" and report.horizontal (max_angle_deg, "
      "iterations, seconds). Exit 3, nothing written, when it does not converge. See docs/tna.md.");
  command->add_option("input", args->input, "Scene with the form diagram: vertices, faces, supports")
      ->required()
      ->check(InputFile);
  command->add_option("-o,--output", args->output, "Output scene file (written atomically)")->required();
  command->add_option("--alpha", args->options.horizontal.alpha,
                      "0-100 as COMPAS's horizontal_nodal: 100 keeps the form diagram's directions (it barely "
                      "moves), 0 takes the force diagram's")
      ->check(FiniteNumber)
      ->capture_default_str();
  command->add_option("--tolerance-deg", args->options.horizontal.tolerance_deg,
                      "Stop when every edge pair is parallel within this angle")
      ->check(FiniteNumber)
      ->capture_default_str();
  command->add_option("--max-iterations", args->options.horizontal.max_iterations, "Most iterations (then exit 3)")
      ->check(WholePositive)
      ->capture_default_str();
  command->add_option("--fixed", args->options.horizontal.fixed,
                      "Vertices that keep their plan position besides the supports, e.g. 3,17,42")
      ->delimiter(',');
  auto* sag = command->add_option("--relax-openings", args->sag,
                                  "First relax the plan so each unsupported opening sags inward by SAG x its "
                                  "chord (e.g. 0.1)")
                  ->check(FinitePositive);

  command->add_option("--start", args->start,
                      "The force diagram to start from: scene (the scene's force_diagram when it is one of this "
                      "form diagram, e.g. an earlier run's; else the dual) or dual (rotated face barycentres)")
      ->check(CLI::IsMember({"scene", "dual"}))
      ->capture_default_str();

  command->callback([args, sag] {
    Scene scene = read_scene(args->input);
    SceneHorizontalOptions options = args->options;
    options.start_from_scene = args->start == "scene";
    if (sag->count()) options.relax_openings_sag = args->sag;
    HorizontalResult result;
    {
      TerminalProgress progress("horizontal");
      options.horizontal.progress = progress.callback();
      result = solve_scene_horizontal(scene, args->input, options);
    }
    write_scene(scene, args->output);
    const nlohmann::json& report = scene.report["horizontal"];
    std::cout << "horizontal: " << scene.num_vertices() << " vertices, largest angle " << result.max_angle_deg
              << " deg after " << result.iterations << " iterations, force densities "
              << report["min_force_density"].get<double>() << " to " << report["max_force_density"].get<double>()
              << ", " << result.seconds << " s\n"
              << "wrote " << args->output << "\n";
  });
}

}  // namespace voussoir::cli
