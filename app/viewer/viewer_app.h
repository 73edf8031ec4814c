#pragma once
// Internal state of the interactive viewer, shared by viewer_window.cpp (the
// window and frame loop), viewer_input.cpp (mouse and keys) and
// viewer_panels.cpp (the ImGui panels).

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/viewer/background_job.h"
#include "app/viewer/edit_session.h"
#include "app/viewer/frame_target.h"
#include "app/viewer/pipeline_steps.h"
#include "app/viewer/view_set.h"
#include "app/viewer/viewer_window.h"

struct GLFWwindow;

namespace voussoir::viewer {

enum class EditMode { Weights, MoveVertices, Supports, Inspect };

struct ViewerApp {
  ViewerOptions options;
  GLFWwindow* window = nullptr;
  EditSession session;
  ViewSet views;
  FrameTarget frame;
  DisplayOptions display;
  long shown_version = -1;

  std::vector<ViewPane> panes;          // surface, form, force, [blocks]
  std::vector<double> fractions{1.25, 1.0, 1.0, 0.6};
  bool show_blocks_slot = false;
  int panel_width = 340;
  Viewport views_area;

  EditMode mode = EditMode::Weights;
  double sigma_fraction = 0.02;         // sigma = fraction * (bounding-box diagonal)^2
  Hover hover;
  int hover_pane = -1;
  // What hover was last picked for: mouse, scene version, camera and viewport of
  // the pane under the mouse, whether the mouse was over the panel.
  glm::dvec2 hover_mouse{-1e9};
  long hover_version = -1;
  glm::mat4 hover_camera{0.0f};
  Viewport hover_viewport;
  bool hover_over_ui = false;
  int drag_pane = -1;                   // pane being dragged in, -1 none
  int drag_button = -1;
  bool drag_edit = false;               // the drag edits the scene (not the camera)
  int splitter_drag = -1;

  BackgroundJob job;
  std::optional<PipelineStep> job_step;  // the step the job runs (or ran last)
  PipelineParameters parameters;        // the pipeline panel's fields
  // The last simulation (played back in the blocks view) and the one running.
  std::shared_ptr<RigidBodySimulationResult> motion, pending_motion;
  double motion_time = 0;
  bool motion_playing = false;
  bool click_loads_block = false;       // a click on a block loads it and re-runs the stand step
  std::string message;                  // status line
  std::chrono::steady_clock::time_point message_time;
  bool open_dialog = false, save_dialog = false, export_dialog = false;
  std::string dialog_path;
  std::string recovery_path;

  // Frame timing.
  double last_frame_ms = 0, average_frame_ms = 0;
  long frame_count = 0;
  bool quit = false;
  // Key presses with their modifiers, queued by a GLFW callback: ImGui 1.86
  // polls key state once a frame and misses a press and release that arrive
  // between two frames (as injected events do).
  std::vector<std::pair<int, int>> pending_keys;

  void say(const std::string& text);
  double sigma() const;
  void load(const std::string& path);
  void save(const std::string& path);
  void export_gltf(const std::string& path);
  void screenshot(int pane);            // -1: whole window
  void fit_all();
  void draw_panels();                   // viewer_panels.cpp
  void run_step(PipelineStep step);     // a pipeline step with `parameters` on the worker thread
  void draw_stand_step();               // viewer_panels.cpp
  void show_motion_frame();             // display.block_poses from motion at motion_time
  void advance_motion(double seconds);  // playback: the clock moves on, the last frame stops it
  void clear_motion();                  // the blocks changed: no motion, blocks at rest
};

}  // namespace voussoir::viewer
