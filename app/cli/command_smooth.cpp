// voussoir smooth IN.json -o OUT.json: CIMC smoothing of a power-diagram
// scene (Liu et al. 2013 Sec. 4.2), or the plain weight averaging of Fig. 5f.

#include <cstdio>
#include <iostream>
#include <memory>

#include "app/cli/commands.h"
#include "app/cli/option_checks.h"
#include "app/cli/terminal_progress.h"
#include "core/processing/processing_scene.h"
#include "core/scene_io.h"

namespace voussoir::cli {

void add_smooth_command(CLI::App& app) {
  struct Arguments {
    std::string input, output, update = "full";
    CimcSmoothingOptions options;
    bool averaging = false, quiet = false;
  };
  auto args = std::make_shared<Arguments>();
  CLI::App* command = app.add_subcommand(
      "smooth",
      "Smooth a self-supporting surface towards constant isotropic mean curvature: damped Newton updates of the "
      "interior weights until 2 F_i = A_i H (Liu et al. 2013 Eq. 6-8). Writes the scene with new weights, "
      "triangulation, force densities, heights and report.history (per iteration: max |2F_i - A_i H|/(A_i H), "
      "power-cell area spread).");
  command->add_option("input", args->input, "Scene with weights, supports, loads (docs/processing.md)")
      ->required()
      ->check(InputFile);
  command->add_option("-o,--output", args->output, "Output scene file (written atomically)")->required();
  command->add_option("--iterations", args->options.max_iterations, "Maximum iterations")->check(WholeNonNegative)->capture_default_str();
  command->add_option("--tolerance", args->options.tolerance, "Stop below this relative CIMC residual")->check(FinitePositive)->capture_default_str();
  command->add_option("--mean-curvature", args->options.mean_curvature,
                      "H; 0: the median of 2 F_i / A_i over the free vertices")->check(FiniteNonNegative)
      ->capture_default_str();
  command->add_option("--damping", args->options.damping, "Initial damping lambda of every step")->check(FinitePositive)->capture_default_str();
  command->add_flag("--keep-topology", args->options.keep_topology, "Halve lambda until no edge flips");
  command->add_option("--update", args->update, "full: Newton with the full Jacobian; eq8: the per-vertex Liu Eq. 8")
      ->check(CLI::IsMember({"full", "eq8"}))
      ->capture_default_str();
  command->add_flag("--averaging", args->averaging, "Plain weight averaging (Liu Fig. 5f) instead, for comparison");
  command->add_flag("--reset-hidden", args->options.reset_hidden_vertices,
                    "The paper's handling (Liu Sec. 4.2): take steps that hide vertices and reset them onto their lifted "
                    "triangles (lowered by --reset-lift so their cells open) instead of halving the step");
  command->add_option("--reset-lift", args->options.reset_lift,
                      "With --reset-hidden: weight added to a reset vertex, x the mean squared edge length of its "
                      "triangle (0 = exactly on the plane, which cascades)")->check(FiniteNonNegative)
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command->add_flag("-q,--quiet", args->quiet, "Do not print the iteration table");
  command->callback([args] {
    Scene scene = read_scene(args->input);
    args->options.update = args->update == "eq8" ? NewtonUpdate::Eq8Diagonal : NewtonUpdate::Full;
    CimcSmoothingResult result;
    {
      TerminalProgress progress("smooth");
      args->options.progress = progress.callback();
      result = smooth_scene(scene, args->options, args->averaging, args->input);
      args->options.progress = nullptr;
    }
    write_scene(scene, args->output);
    if (!args->quiet) {
      std::printf("%9s %24s %18s %10s %6s\n", "iteration", "max |2F-AH|/(AH)", "area std/mean", "lambda", "flips");
      for (size_t k = 0; k < result.history.size(); ++k)
        std::printf("%9zu %24.3e %18.4f %10.4g %6d\n", k, result.history[k].max_relative_residual,
                    result.history[k].area_relative_std, result.history[k].damping, result.history[k].flips);
    }
    std::cout << "smooth: H = " << result.mean_curvature << ", " << result.iterations << " iterations, residual "
              << result.history.front().max_relative_residual << " -> " << result.final_relative_residual
              << (result.success ? " (converged)" : " (" + result.message + ")") << ", " << result.seconds << " s\n"
              << "wrote " << args->output << "\n";
  });
}

}  // namespace voussoir::cli
