// voussoir remesh IN.json -o OUT.json: stress-potential remeshing of a
// power-diagram scene (Liu et al. 2013 Sec. 4.3, Eq. 9-14).

#include <iostream>
#include <memory>

#include "app/cli/commands.h"
#include "app/cli/option_checks.h"
#include "app/cli/terminal_progress.h"
#include "core/input_error.h"
#include "core/processing/processing_scene.h"
#include "core/scene_io.h"

namespace voussoir::cli {

void add_remesh_command(CLI::App& app) {
  struct Arguments {
    std::string input, output, potential;
    StressPotentialRemeshingOptions options;
    bool euclidean_step = false;
  };
  auto args = std::make_shared<Arguments>();
  CLI::App* command = app.add_subcommand(
      "remesh",
      "Move the interior plan vertices so the polyhedral stress potential matches a smooth one (Liu Eq. 14), keeping "
      "the shape and the load distribution; usually lowers the force densities. Writes the remeshed scene and "
      "report (force densities and discretisation error before/after, iterations).");
  command->add_option("input", args->input, "Scene with weights, supports, loads (docs/processing.md)")
      ->required()
      ->check(InputFile);
  command->add_option("-o,--output", args->output, "Output scene file (written atomically)")->required();
  command->add_option("--potential", args->potential,
                      "Analytic Phi_0: 'fig6' (x^2+5y^2+xy), 'fig8' ((x^2+y^2)/2) or 'a,b,c[,d,e,f]' for "
                      "a x^2 + b y^2 + c xy + d x + e y + f; default: butterfly-subdivided Phi of the weights");
  command->add_option("--subdivision-levels", args->options.subdivision_levels, "Butterfly levels")->check(CLI::Range(0, 6))->capture_default_str();
  command->add_option("--iterations", args->options.max_iterations, "Maximum iterations")->check(WholeNonNegative)->capture_default_str();
  command->add_option("--threshold", args->options.movement_threshold, "Stop when the movement is below this x L")->check(FinitePositive)
      ->capture_default_str();
  command->add_option("--anderson-memory", args->options.anderson_memory,
                      "Anderson acceleration of the fixed-point iteration over this many steps (same fixed points "
                      "and stopping rule); 0 = the plain iteration")
      ->check(CLI::Range(0, 50))
      ->capture_default_str();
  command->add_flag("--euclidean-step", args->euclidean_step,
                    "Use Liu Eq. 14 as written (scaled by 1/largest Hessian eigenvalue) instead of the metric step");
  command->callback([args] {
    Scene scene = read_scene(args->input);
    if (!args->potential.empty()) {
      try {
        args->options.analytic_potential = parse_quadratic_potential(args->potential);
      } catch (const std::exception& error) {
        throw InputError("--potential", args->potential, error.what(), "use fig6, fig8 or a,b,c[,d,e,f]");
      }
    }
    args->options.metric_preconditioning = !args->euclidean_step;
    StressPotentialRemeshingResult result;
    {
      TerminalProgress progress("remesh");
      args->options.progress = progress.callback();
      result = remesh_scene(scene, args->options, args->input);
      args->options.progress = nullptr;
    }
    write_scene(scene, args->output);
    const double before = result.mean_interior_force_density_before, after = result.mean_interior_force_density_after;
    std::cout << "remesh: " << result.iterations << " iterations" << (result.success ? " (converged)" : " (" + result.message + ")")
              << ", mean interior force density " << before << " -> " << after << " ("
              << (before > 0 ? 100 * (after - before) / before : 0) << "%), max " << result.max_interior_force_density_before
              << " -> " << result.max_interior_force_density_after << ", error Liu Eq. 11 " << result.discretization_error_before
              << " -> " << result.discretization_error_after << ", " << result.seconds << " s\n"
              << "wrote " << args->output << "\n";
  });
}

}  // namespace voussoir::cli
