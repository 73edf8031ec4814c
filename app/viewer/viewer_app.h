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
#include "app/viewer/viewer_files.h"
#include "app/viewer/viewer_window.h"

struct GLFWwindow;

namespace voussoir::viewer {

enum class EditMode { Weights, MoveVertices, Supports, Inspect };

// An action that would drop unsaved changes waits for the user's answer.
struct PendingAction {
  enum Kind { None, Quit, Open, NewTargetInput } kind = None;
  std::string path;  // Open: the scene; NewTargetInput: the dropped target mesh
};

// The modal question on screen (one at a time).
enum class Question { None, UnsavedChanges, RestoreRecovery, ReplaceFile };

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
  bool message_is_error = false;        // shown in the error colour
  std::chrono::steady_clock::time_point message_time;
  bool open_dialog = false, save_dialog = false, export_dialog = false, export_compas_dialog = false;
  std::string dialog_path;
  // The COMPAS file the scene was opened from, while it is the scene's path
  // (empty for a scene file): Save asks for a new path instead of writing it.
  std::string compas_source;
  // Unsaved changes and recovery (docs/viewer.md).
  RecoveryStore recovery;
  RecoveryOffer recovery_offer;         // asked about once no other question is open
  RecentFiles recent;
  PendingAction pending;                // waits for the unsaved-changes question
  PendingAction after_save;             // done once the save dialog saved
  std::string replace_path;             // the existing file Export COMPAS asks to replace
  Question question = Question::None;
  int question_frames = 0;              // frames the question's popup has been open (its buttons are logged at 3)
  char question_key = 0;                // a key answered it: 's', 'd', 'c' (cancel), 'r' (restore, replace)
  char dialog_key = 0;                  // Enter ('\n') or Escape (27) in a path dialog, from the key queue
  bool autosave_enabled = true;         // off for scripted runs (benchmark, exit after frames or when idle)
  std::vector<std::string> dropped;     // paths dropped onto the window, handled next frame
  bool show_help = false;               // keyboard and mouse help (F1 or ?)
  // Where the panel's status line and scrolling body start (window pixels),
  // the body's scroll, and the hover read-out last logged (tests read them).
  float status_top = 0, body_top = 0, body_scroll = 0;
  Hover logged_readout;
  int readout_frames = 0;
  // The Display section's controls as drawn this frame (window rectangles by
  // name) and as last logged: logged again whenever one moves (tests click them).
  nlohmann::json display_controls, logged_display_controls;

  // Frame timing.
  double last_frame_ms = 0, average_frame_ms = 0;
  long frame_count = 0;
  bool quit = false;
  // Key presses with their modifiers, queued by a GLFW callback: ImGui 1.86
  // polls key state once a frame and misses a press and release that arrive
  // between two frames (as injected events do).
  std::vector<std::pair<int, int>> pending_keys;

  void say(const std::string& text);    // a status message
  void say_error(const std::string& text);  // a message shown in the error colour
  double sigma() const;
  void load(const std::string& path);   // opens a scene now (see request), offers its recovery file
  bool save(const std::string& path);   // removes the recovery file; false when it could not
  void export_gltf(const std::string& path);
  void export_compas(const std::string& path);  // the scene as a COMPAS FormDiagram (compas_form_export.h)
  // Export COMPAS's dialog accepted `path`: exports, or asks first when it
  // would replace a file (replace / cancel).
  void export_compas_or_ask(const std::string& path);
  // Save (Ctrl+S): in place, or the save dialog when the scene has no file of
  // its own yet (new, or opened from a COMPAS file: STEM.voussoir.json proposed).
  void save_or_ask();
  void ask_save_as();                   // Save as (Ctrl+Shift+S)
  // Does `action` at once when nothing unsaved would be lost, else asks first
  // (save / discard / cancel).
  void request(const PendingAction& action);
  void perform(const PendingAction& action);
  void answer_unsaved(char answer);     // 's' save, 'd' discard, 'c' cancel
  void answer_restore(char answer);     // 'r' restore, 'd' discard
  void answer_replace(char answer);     // 'r' replace, 'c' cancel
  void handle_dropped_files();
  std::string screenshot_folder() const;
  void screenshot(int pane);            // -1: whole window; writes the frame drawn last
  // F12 and the Screenshot button ask for the frame drawn after the event, so
  // that the picture shows what the event changed and no tooltip the pointer
  // has since left; the frame loop takes it once that frame is drawn.
  std::optional<int> requested_screenshot;
  void fit_all();
  // viewer_panels.cpp: the side panel
  void draw_panels();
  void draw_scene_header();
  void draw_file_buttons(float width);
  void draw_status_line(float width);
  void draw_step_row();
  void draw_edit_panel();
  void draw_pipeline_panel();
  void draw_equilibrium_step();
  void draw_tna_steps();
  void draw_from_weights_steps();
  void draw_form_diagram_step();
  void draw_processing_steps();
  void draw_bestfit_step();
  void draw_blocks_step();
  void draw_display_panel();             // the Display section, its controls logged (tests click them)
  void draw_display_controls();
  bool draw_color_controls();  // in the Display section; true when something changed
  bool draw_guide_controls();  // axes, grid, scale bar, arrows, thickness; true when something changed
  void draw_quality_panel();
  // viewer_dialogs.cpp
  void draw_questions();                // the modal questions
  void draw_path_dialogs();             // open / save / export
  void draw_hover_tooltip();            // the read-out beside the cursor
  void draw_help();                     // keys and mouse
  void run_step(PipelineStep step);     // a pipeline step with `parameters` on the worker thread
  void draw_stand_step();
  void show_motion_frame();             // display.block_poses from motion at motion_time
  void advance_motion(double seconds);  // playback: the clock moves on, the last frame stops it
  void clear_motion();                  // the blocks changed: no motion, blocks at rest
};

}  // namespace voussoir::viewer
