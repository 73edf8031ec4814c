#pragma once
// `voussoir view [SCENE]`: the interactive viewer (GLFW window, ImGui panels,
// the renderer of gl_renderer.h). Returns the process exit code; 5 when no
// window can be opened (no display: use `voussoir render`).

#include <string>
#include <vector>

#include "app/viewer/pipeline_steps.h"
#include "app/viewer/view_builder.h"

namespace voussoir::viewer {

struct ViewerOptions {
  std::string scene_path;          // empty: start with an empty scene and the open dialog
  int width = 1600, height = 900;
  std::string log_edits_path;      // JSON lines of edits and the "ready" event (tests)
  // Unsaved changes are autosaved, `autosave_seconds` after a change at the
  // earliest, into one recovery file per scene in `recovery_dir` (empty: the
  // state folder's recovery/, viewer_files.h); the next start on that scene
  // offers to restore them.
  std::string recovery_dir;
  std::string recovery_file;       // one recovery file for this run instead (scripts)
  double autosave_seconds = 5;
  std::string recent_files;        // the recent-files list; empty: the state folder's recent-files
  std::string screenshot_dir;      // empty: the scene's folder
  std::vector<std::string> drop_paths;  // handled as if dropped onto the window after loading (tests)
  int exit_after_frames = 0;       // > 0: quit after this many frames (tests, screenshots)
  std::string screenshot_on_exit;  // PNG of the window written just before quitting
  int benchmark_frames = 0;        // > 0: drag a power circle automatically, print frame times, quit
  bool fixed_triangulation = false;  // start with the fixed-triangulation live solver
  bool keep_topology = false;        // start with "keep topology" (QP edit) on
  // Pipeline steps started after loading, one after another (pipeline_steps.h
  // names); one that fails or is cancelled stops the rest.
  std::vector<std::string> run_steps;
  PipelineParameters parameters;     // the pipeline panel's fields at the start (--step-parameter)
  double cancel_step_after_seconds = 0;  // > 0: press Cancel on each step after this long (tests)
  bool exit_when_idle = false;       // quit once no step runs (after --run-step's); exit 3 if one failed
  // When no window can be opened: write OUTDIR/views.png (voussoir render)
  // and OUTDIR/scene.glb (voussoir export), print their paths, return 0.
  std::string headless_fallback_dir;
  GuideOptions guides;               // axes, grid, scale bar, force arrows, thickness at the start
};

int run_viewer(const ViewerOptions& options);

}  // namespace voussoir::viewer
