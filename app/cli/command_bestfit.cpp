// voussoir bestfit IN.json -o OUT.json: best-fit self-supporting surface to a
// target height field (Panozzo et al. 2013 Sec. 5; docs/bestfit.md).

#include <iostream>
#include <memory>

#include "app/cli/commands.h"
#include "app/cli/option_checks.h"
#include "app/cli/terminal_progress.h"
#include "core/remeshing/scene_form_diagram.h"
#include "core/scene_io.h"

namespace voussoir::cli {

void add_bestfit_command(CLI::App& app) {
  struct Arguments {
    std::string input, output, method, measure;
    int max_iterations = 0, hausdorff_divisions = 0;
    double spacing = 0, max_hausdorff = 0;
    bool allow_approximate = false;
  };
  auto args = std::make_shared<Arguments>();
  CLI::App* command = app.add_subcommand(
      "bestfit",
      "Fit a self-supporting surface to the target height field named in the scene's \"bestfit\" block: "
      "least-squares reciprocal diagrams, scale fit, descent over force densities with reciprocity kept. "
      "Writes the surface, force densities, \"force_diagram\", \"target_heights\" and report.hausdorff_normalized, "
      "report.max_relative_residual, report.reciprocal_max_angle_deg, report.iterations, report.seconds.");
  command->add_option("input", args->input, "Scene file with a \"bestfit\" block (docs/bestfit.md)")
      ->required()
      ->check(InputFile);
  command->add_option("-o,--output", args->output, "Output scene file (written atomically)")->required();
  auto* method = command->add_option("--method", args->method, "Descent: auto (default: moving-plan on quad-dominant diagrams, else lbfgs), lbfgs, gauss-newton, ceres (Ceres line search), gradient-descent (the paper's), or moving-plan (the plan moves with the force densities)")
                     ->check(CLI::IsMember({"auto", "gauss-newton", "lbfgs", "ceres", "gradient-descent", "moving-plan"}));
  auto* measure = command->add_option("--measure", args->measure, "Load areas on the surface (default) or in plan")
                      ->check(CLI::IsMember({"surface", "plan"}));
  auto* iterations = command->add_option("--max-iterations", args->max_iterations, "Most descent steps (default: the block's max_iterations, else a budget that grows with the mesh)")
                         ->check(WholePositive);
  auto* spacing = command->add_option("--spacing", args->spacing, "Form-diagram edge length for a generated domain")->check(FinitePositive)
                      ->check(CLI::PositiveNumber);

  auto* limit = command->add_option("--max-hausdorff", args->max_hausdorff,
                                    "Fail (exit 3) when hausdorff_normalized exceeds this: the target cannot stand")->check(FinitePositive)
                    ->check(CLI::PositiveNumber);

  auto* divisions = command->add_option("--hausdorff-divisions", args->hausdorff_divisions,
                                        "d_H samples along the bounding-box diagonal (default 400): d_H is "
                                        "underestimated by at most the diagonal / this; fewer are faster (cost ~ its square)")
                        ->check(whole_number_check("WHOLE in [10, 4000]", 10, 4000));

  command->add_flag("--allow-approximate", args->allow_approximate,
                    "Accept a target that cannot stand (an open edge straight under load): write the closest "
                    "surface with report.status \"approximate: ...\" instead of failing with exit 3");

  command->callback([args, method, measure, iterations, spacing, limit, divisions] {
    Scene scene = read_scene(args->input);
    SceneBestFitOverrides overrides;
    if (method->count()) overrides.method = parse_descent_method(args->method);  // IsMember checked it
    if (measure->count()) overrides.measure = args->measure == "plan" ? AreaMeasure::Plan : AreaMeasure::Surface;
    if (iterations->count()) overrides.max_iterations = args->max_iterations;
    if (spacing->count()) overrides.spacing = args->spacing;
    if (limit->count()) overrides.max_hausdorff_normalized = args->max_hausdorff;
    if (divisions->count()) overrides.hausdorff_divisions = args->hausdorff_divisions;
    if (args->allow_approximate) overrides.allow_approximate = true;
    BestFitResult result;
    {
      TerminalProgress progress("bestfit");
      overrides.progress = progress.callback();
      result = solve_scene_bestfit_with_form_diagram(scene, args->input, overrides);
    }
    write_scene(scene, args->output);
    if (result.approximate) std::cerr << "bestfit: warning: " << result.status << "\n";
    const std::string step_limit = step_limit_summary(result);
    if (!step_limit.empty()) std::cerr << "bestfit: warning: " << step_limit << "\n";
    std::cout << "bestfit: " << scene.num_vertices() << " vertices, " << scene.report["unsupported_edges"].get<int>()
              << " unsupported edges, d_H " << result.hausdorff_normalized << ", residual "
              << result.max_relative_residual << ", angle " << result.reciprocal_max_angle_deg << " deg, "
              << result.iterations << " iterations (" << stop_reason_name(result.stop_reason) << "), " << result.seconds
              << " s\n"
              << "wrote " << args->output << "\n";
  });
}

}  // namespace voussoir::cli
