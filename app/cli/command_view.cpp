// voussoir view [SCENE]: the interactive viewer (needs a display; see
// docs/viewer.md for keys). Without a display it says so and exits with 5.

#include <cstdlib>
#include <memory>

#include "app/cli/commands.h"
#include "app/cli/guide_options.h"
#include "app/cli/option_checks.h"
#include "app/viewer/view_layout.h"
#include "app/viewer/viewer_window.h"
#include "core/input_error.h"

namespace voussoir::cli {

void add_view_command(CLI::App& app) {
  auto options = std::make_shared<viewer::ViewerOptions>();
  auto size = std::make_shared<std::string>("1600x900");
  CLI::App* command = app.add_subcommand(
      "view",
      "Open the viewer: the 3D surface, the form diagram with the power diagram and circles, and the force "
      "diagram side by side; drag power circles to edit weights (Liu et al. Sec. 5). Keys: docs/viewer.md.");
  command->add_option("scene", options->scene_path, "Scene file (docs/scene-format.md) or COMPAS FormDiagram JSON")
      ->check(InputFile);
  command->add_option("--size", *size, "Window size WIDTHxHEIGHT")->capture_default_str();
  command->add_option("--log-edits", options->log_edits_path, "Append every edit as a JSON line to this file");
  command->add_option("--recovery-dir", options->recovery_dir,
                      "Folder of the per-scene recovery files of unsaved changes (default "
                      "$XDG_STATE_HOME/voussoir/recovery, else ~/.local/state/voussoir/recovery)");
  command->add_option("--recovery", options->recovery_file,
                      "One recovery file for this run, whatever scene is open, instead of the per-scene ones (scripts)");
  command->add_option("--autosave-seconds", options->autosave_seconds,
                      "Autosave unsaved changes this long after a change at the earliest")
      ->capture_default_str()
      ->check(FiniteNonNegative);
  command->add_option("--recent-files", options->recent_files,
                      "The recent-files list (default $XDG_STATE_HOME/voussoir/recent-files, else "
                      "~/.local/state/voussoir/recent-files)");
  command->add_option("--screenshot-dir", options->screenshot_dir, "Folder for F12 screenshots (default: the scene's)");
  command->add_option("--drop", options->drop_paths,
                      "Handle this file as if dropped onto the window after loading (repeat for more): a scene opens, "
                      "a target mesh becomes the best-fit target (scripts, tests)")
      ->allow_extra_args(false);  // one file per --drop: the scene after it stays the scene
  command->add_option("--exit-after-frames", options->exit_after_frames, "Quit after N frames (scripts)");
  command->add_option("--screenshot-on-exit", options->screenshot_on_exit, "Write a PNG of the window when quitting");
  command->add_option("--benchmark-frames", options->benchmark_frames,
                      "Drag the central power circle for N frames, print frame and solve times, quit");
  command->add_flag("--fixed-triangulation", options->fixed_triangulation,
                    "Start with the fixed-triangulation live solver instead of mesh_from_weights");
  command->add_flag("--keep-topology", options->keep_topology,
                    "Start with weight drags solving the topology-preserving QP edit (Liu Eq. 15)");
  command->add_option("--run-step", options->run_steps,
                      "Start a pipeline step after loading (repeat for more, run in turn): " +
                          CLI::detail::join(viewer::pipeline_step_names(), ", "))
      ->check(CLI::IsMember(viewer::pipeline_step_names()))
      ->allow_extra_args(false);
  auto step_parameters = std::make_shared<std::vector<std::string>>();
  command->add_option("--step-parameter", *step_parameters,
                      "Set a pipeline panel field, NAME=VALUE (repeat for more): horizontal.alpha, "
                      "horizontal.tolerance-deg, horizontal.max-iterations, horizontal.relax-openings, vertical.zmax, "
                      "vertical.scale, vertical.self-weight, equilibrium.self-weight")
      ->allow_extra_args(false);
  command->add_option("--cancel-step-after", options->cancel_step_after_seconds,
                      "Press Cancel on the started step after this many seconds (scripts, tests)")
      ->check(FiniteNonNegative);
  command->add_flag("--exit-when-idle", options->exit_when_idle,
                    "Quit once the step started with --run-step has finished or was cancelled (exit 3 when it failed)");
  command->add_option("--headless-fallback", options->headless_fallback_dir,
                      "Without a display, write DIR/views.png and DIR/scene.glb instead of failing");
  add_guide_options(command, options->guides);
  command->callback([options, size, step_parameters] {
    try {
      viewer::parse_size(*size, options->width, options->height);
    } catch (const std::invalid_argument& error) {
      throw InputError("command line", "--size", error.what(), "e.g. --size 1600x900");
    }
    for (const std::string& assignment : *step_parameters) {
      try {
        viewer::set_pipeline_parameter(options->parameters, assignment);
      } catch (const std::invalid_argument& error) {
        throw InputError("command line", "--step-parameter", error.what(), "e.g. --step-parameter vertical.zmax=2");
      }
    }
    const int code = viewer::run_viewer(*options);
    if (code != 0) std::exit(code);
  });
}

}  // namespace voussoir::cli
