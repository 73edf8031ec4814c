// The viewer's window: GLFW and ImGui set-up, the callbacks, the main loop
// (run_viewer) and the offscreen fallback without a display. What the app
// does on the user's actions is in viewer_app_actions.cpp.

#include "app/viewer/viewer_window.h"

#include <glad/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "app/viewer/edit_benchmark.h"
#include "app/viewer/edit_session.h"
#include "app/viewer/gltf_export.h"
#include "app/viewer/offscreen_render.h"
#include "app/viewer/scene_on_load.h"
#include "app/viewer/image_file.h"
#include "app/viewer/view_layout.h"
#include "app/viewer/viewer_app.h"
#include "app/viewer/viewer_input.h"
#include "core/compas/scene_file.h"
#include "core/input_error.h"
#include "core/scene_io.h"

namespace voussoir::viewer {

namespace {

GLADapiproc load_glfw(const char* name) { return reinterpret_cast<GLADapiproc>(glfwGetProcAddress(name)); }

bool software_renderer() {
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const std::string name = renderer ? renderer : "";
  return name.find("llvmpipe") != std::string::npos || name.find("softpipe") != std::string::npos ||
         name.find("SWR") != std::string::npos;
}

// Closing the window with unsaved changes asks first: the close is held back.
void close_callback(GLFWwindow* window) {
  auto* app = static_cast<ViewerApp*>(glfwGetWindowUserPointer(window));
  if (!app || !app->session.dirty()) return;
  glfwSetWindowShouldClose(window, GLFW_FALSE);
  app->session.log_event({{"event", "close_requested"}});
  app->request({PendingAction::Quit, ""});
}

void drop_callback(GLFWwindow* window, int count, const char** paths) {
  auto* app = static_cast<ViewerApp*>(glfwGetWindowUserPointer(window));
  if (!app) return;
  for (int k = 0; k < count; ++k) app->dropped.push_back(paths[k]);
}

// The interior vertex nearest the centre of the plan: the handle the tests drag.
glm::dvec2 circle_handle(const ViewerApp& app, int vertex) {
  const ViewPane& form = app.panes[kFormView];
  const SceneGeometry& g = app.session.geometry();
  const double r = std::sqrt(std::max(0.0, g.weights[vertex]));
  const glm::dvec2 world(g.vertices(vertex, 0) + r, g.vertices(vertex, 1));
  return glm::dvec2(form.viewport.x, form.viewport.y) + form.camera.plane.world_to_screen(world, form.viewport.width, form.viewport.height);
}

void write_ready_event(ViewerApp& app, double pixel_ratio) {
  const SceneGeometry& g = app.session.geometry();
  nlohmann::json event = {{"event", "ready"}, {"vertices", g.num_vertices()}, {"pixel_ratio", pixel_ratio}};
  nlohmann::json panes = nlohmann::json::array();
  for (const auto& pane : app.panes)
    panes.push_back({pane.viewport.x / pixel_ratio, pane.viewport.y / pixel_ratio, pane.viewport.width / pixel_ratio,
                     pane.viewport.height / pixel_ratio});
  event["panes"] = panes;
  event["panel"] = {{"width", app.panel_width}, {"status_top", app.status_top}, {"body_top", app.body_top}};
  if (g.has_weights()) {
    const int v = central_unsupported_vertex(g);
    if (v >= 0) {
      const glm::dvec2 handle = circle_handle(app, v) / pixel_ratio;
      event["circle_handle"] = {{"vertex", v}, {"x", handle.x}, {"y", handle.y}, {"weight", g.weights[v]},
                                {"pixels_per_unit", app.panes[kFormView].camera.plane.pixels_per_unit / pixel_ratio}};
    }
  }
  app.session.log_event(event);
}

int headless_fallback(const ViewerOptions& options) {
  if (options.headless_fallback_dir.empty() || options.scene_path.empty()) return 5;
  Scene scene = open_scene_file(options.scene_path).scene;
  prepare_scene_for_display(scene, options.scene_path);
  std::error_code error;
  std::filesystem::create_directories(options.headless_fallback_dir, error);
  if (error || !std::filesystem::is_directory(options.headless_fallback_dir))
    throw InputError(options.headless_fallback_dir, "--headless-fallback",
                     "cannot be made a folder" + (error ? " (" + error.message() + ")" : std::string(" (a file is there)")),
                     "give a folder that exists or can be created");
  const std::string png = (std::filesystem::path(options.headless_fallback_dir) / "views.png").string();
  const std::string glb = (std::filesystem::path(options.headless_fallback_dir) / "scene.glb").string();
  OffscreenRenderOptions render_options;
  render_options.views = default_view_kinds(scene);
  render_options.width = render_options.width * int(render_options.views.size()) / 3;
  render_options.display.guides = options.guides;
  const SceneGeometry geometry = build_scene_geometry(scene, options.scene_path);
  const OffscreenImage image = render_scene_offscreen(geometry, render_options);
  write_image(png, image.width, image.height, image.rgba);
  write_gltf(geometry, glb);
  std::cout << "voussoir view: no display, so the views were rendered offscreen instead:\n"
            << "  " << png << "\n  " << glb << "\n";
  return 0;
}

// GLFW started with the hints of an OpenGL 3.3 core context; otherwise the exit code
// (the headless fallback's when one is asked for).
std::optional<int> start_glfw(const ViewerOptions& options) {
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!display || !*display) && (!wayland || !*wayland) && !options.headless_fallback_dir.empty())
    return headless_fallback(options);
  if (!glfwInit()) {
    if (!options.headless_fallback_dir.empty()) return headless_fallback(options);
    std::cerr << "voussoir view: no display (GLFW could not start). Without a display use\n"
                 "  voussoir render SCENE.json -o views.png   and   voussoir export SCENE.json -o scene.glb\n";
    return 5;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  return std::nullopt;
}

// The window with its GL functions loaded; otherwise the exit code.
std::optional<int> open_window(const ViewerOptions& options, ViewerApp& app) {
  const std::string title = "Voussoir" + (options.scene_path.empty() ? std::string() : " - " + options.scene_path);
  app.window = glfwCreateWindow(options.width, options.height, title.c_str(), nullptr, nullptr);
  if (!app.window && !options.headless_fallback_dir.empty()) {
    glfwTerminate();
    return headless_fallback(options);
  }
  if (!app.window) {
    std::cerr << "voussoir view: could not open an OpenGL 3.3 core window; use voussoir render instead\n";
    glfwTerminate();
    return 5;
  }
  glfwMakeContextCurrent(app.window);
  if (!gladLoadGL(load_glfw)) {
    std::cerr << "voussoir view: glad could not load OpenGL\n";
    return 5;
  }
  glfwSwapInterval(options.benchmark_frames > 0 ? 0 : 1);
  return std::nullopt;
}

// ImGui's context, style and font, and the window's callbacks (installed before
// ImGui's, which chain to them).
void start_imgui(ViewerApp& app) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;
  ImGui::StyleColorsLight();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 0;
  style.FrameRounding = 3;
  style.GrabRounding = 3;
  style.WindowBorderSize = 0;
  load_ui_font(15.0f);
  glfwSetWindowUserPointer(app.window, &app);
  glfwSetKeyCallback(app.window, key_callback);
  glfwSetWindowCloseCallback(app.window, close_callback);
  glfwSetDropCallback(app.window, drop_callback);
  ImGui_ImplGlfw_InitForOpenGL(app.window, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
}

// The session's solver and logs, recovery and recent files, the four panes, and the scene.
void configure_app(const ViewerOptions& options, ViewerApp& app) {
  app.session.set_log(options.log_edits_path);
  if (options.fixed_triangulation) app.session.live_solver = LiveSolver::FixedTriangulation;
  app.session.keep_topology = options.keep_topology;
  app.recovery = RecoveryStore(options.recovery_dir, options.recovery_file);
  // Scripted runs (benchmarks, --exit-after-frames, --exit-when-idle) leave no
  // recovery files and no recent-files entries behind.
  const bool scripted = options.benchmark_frames > 0 || options.exit_after_frames > 0 || options.exit_when_idle;
  app.autosave_enabled = !scripted;
  app.recent = RecentFiles(options.recent_files, 10, !scripted);
  app.panes.resize(4);
  app.panes[0].kind = ViewKind::Surface3D;
  app.panes[1].kind = ViewKind::Form;
  app.panes[2].kind = ViewKind::Force;
  app.panes[3].kind = ViewKind::Blocks;
  if (!options.scene_path.empty()) app.load(options.scene_path);
  else app.open_dialog = true;
}

// The panel on the left, the views side by side on the right. Returns the number of panes shown.
int layout_views(ViewerApp& app, double pixel_ratio, int fb_height, int gap) {
  const int panel = int(app.panel_width * pixel_ratio);
  app.views_area = {panel, 0, std::max(1, int(ImGui::GetIO().DisplaySize.x * pixel_ratio) - panel), fb_height};
  const int num_panes = app.show_blocks_slot ? 4 : 3;
  std::vector<double> fractions(app.fractions.begin(), app.fractions.begin() + num_panes);
  const std::vector<Viewport> viewports = layout_row(app.views_area, fractions, gap);
  // On resize a 2D view keeps its scale and centre; the 3D view its orbit.
  for (int k = 0; k < num_panes; ++k) app.panes[k].viewport = viewports[k];
  return num_panes;
}

// The pipeline steps asked for on the command line (--run-step), one after another.
struct StepScript {
  size_t started = 0;
  bool failed = false;   // one failed: the exit code says so with --exit-when-idle
  bool stopped = false;  // one failed or was cancelled: the rest do not start
};

// This frame's scripted actions: the next step once the last was collected, dropped
// paths, the recovery question, the scripted cancel and the quit when idle. Returns
// how long the running step has run.
double script_frame(const ViewerOptions& options, ViewerApp& app, StepScript& script) {
  if (script.started < options.run_steps.size() && !script.stopped && !app.job.active() && app.frame_count >= 3) {
    const std::optional<PipelineStep> step = pipeline_step_named(options.run_steps[script.started++]);
    if (step) app.run_step(*step);
  }
  if (!options.drop_paths.empty() && app.frame_count == 3)
    app.dropped.insert(app.dropped.end(), options.drop_paths.begin(), options.drop_paths.end());
  app.handle_dropped_files();
  if (app.question == Question::None && app.recovery_offer.found) app.question = Question::RestoreRecovery;
  if (app.job.running() && options.cancel_step_after_seconds > 0 &&
      app.job.seconds() > options.cancel_step_after_seconds && !app.job.cancelling())
    app.job.cancel();
  const double step_seconds = app.job.active() ? app.job.seconds() : 0.0;
  if (options.exit_when_idle && (script.started == options.run_steps.size() || script.stopped) && !app.job.active() &&
      app.frame_count >= 3)
    app.quit = true;
  return step_seconds;
}

// A finished step's scene replaces the session's (a simulation's motion plays instead);
// a cancelled or failed one leaves it and stops the scripted steps.
void collect_finished_step(ViewerApp& app, double step_seconds, StepScript& script) {
  JobOutcome outcome = JobOutcome::Failed;
  Scene result;
  std::string job_message;
  const std::string label = app.job.label();
  if (!app.job.collect(outcome, result, job_message)) return;
  app.session.log_event({{"event", "step_finished"}, {"label", label}, {"success", outcome == JobOutcome::Succeeded},
                         {"message", job_message}, {"seconds", step_seconds}});
  if (outcome == JobOutcome::Succeeded && app.job_step == PipelineStep::Simulate) {
    app.motion = std::move(app.pending_motion);
    app.motion_time = 0;
    app.motion_playing = true;
    app.say(std::string("simulation done: ") + (app.motion->stands ? "it stands" : "it falls") + ", " +
            std::to_string(app.motion->moved_blocks) + " blocks moved");
  } else if (outcome == JobOutcome::Succeeded) {
    // A step that cut blocks shows them, as opening an assembly does.
    const bool new_blocks = result.blocks.has_value() && !result.blocks->blocks.empty();
    if (app.job_step != PipelineStep::Stand) app.clear_motion();  // the blocks may have changed
    app.session.replace_scene(std::move(result), label);
    if (new_blocks && !app.show_blocks_slot) {
      app.show_blocks_slot = true;
      app.fractions[3] = std::max(app.fractions[3], app.fractions[2]);
    }
    for (ViewPane& pane : app.panes) pane.fitted = false;  // a step may move, add or remove everything
    app.say(label + " done");
  } else if (outcome == JobOutcome::Cancelled) {
    app.say(label + " cancelled; the scene is unchanged");
    script.stopped = true;
  } else {
    app.say(label + " failed: " + job_message);
    script.failed = script.stopped = true;
  }
}

// The panels, then the mouse and keys on the views and splitters.
void handle_ui(ViewerApp& app, double pixel_ratio, int gap) {
  ImGuiIO& io = ImGui::GetIO();
  app.advance_motion(io.DeltaTime);
  app.draw_panels();
  // The views use ImGui's mouse state in window pixels; scale to framebuffer pixels.
  const ImVec2 mouse_pos = io.MousePos, mouse_delta = io.MouseDelta;
  io.MousePos = ImVec2(mouse_pos.x * float(pixel_ratio), mouse_pos.y * float(pixel_ratio));
  io.MouseDelta = ImVec2(mouse_delta.x * float(pixel_ratio), mouse_delta.y * float(pixel_ratio));
  handle_splitters(app, gap);
  handle_view_mouse(app);
  io.MousePos = mouse_pos;
  io.MouseDelta = mouse_delta;
  handle_keys(app);
}

// What the views draw, rebuilt when the session changed (and the benchmark's edit first).
void update_views(ViewerApp& app, EditBenchmark& benchmark) {
  benchmark.edit(app.session, app.sigma());  // drags the central circle's weight up and down
  benchmark.mark_edited();
  if (app.session.version() != app.shown_version) {
    app.views.set_geometry(app.session.geometry(), app.display);
    app.shown_version = app.session.version();
  }
  app.views.set_hover(app.hover);
  benchmark.mark_built(app.views.last_update().build_ms);
}

// The views into the frame target, their decorations and the panels, then onto the screen.
void render_frame(ViewerApp& app, int fb_width, int fb_height, int num_panes, double pixel_ratio,
                  EditBenchmark& benchmark) {
  // 4x MSAA on a GPU; none on a software rasteriser (llvmpipe), where it
  // quadruples the fill work of every frame for the surface edges only (lines
  // and circles anti-alias themselves). VOUSSOIR_MSAA overrides.
  static const int samples = std::getenv("VOUSSOIR_MSAA") ? std::atoi(std::getenv("VOUSSOIR_MSAA"))
                             : software_renderer()                      ? 0
                                                                        : 4;
  app.frame.resize(fb_width, fb_height, samples);
  app.frame.bind_for_drawing();
  glDisable(GL_SCISSOR_TEST);
  glClearColor(0.82f, 0.83f, 0.85f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  std::vector<ViewPane> drawn(app.panes.begin(), app.panes.begin() + num_panes);
  ImDrawList* decorations = ImGui::GetBackgroundDrawList();
  auto in_window = [pixel_ratio](const Viewport& v) {
    return Viewport{int(v.x / pixel_ratio), int(v.y / pixel_ratio), int(v.width / pixel_ratio),
                    int(v.height / pixel_ratio)};
  };
  // Decorations are in ImGui (window) coordinates; a fit leaves their rows free.
  for (ViewPane& pane : drawn)
    pane.rows = reserved_rows(in_window(pane.viewport), app.views.contents(pane.kind), pixel_ratio);
  app.views.draw(drawn, fb_height, nullptr);
  for (int k = 0; k < num_panes; ++k) {
    app.panes[k].camera = drawn[k].camera;
    app.panes[k].fitted = drawn[k].fitted;
    const Viewport v = in_window(drawn[k].viewport);
    draw_view_guides(decorations, v, app.views.contents(drawn[k].kind), drawn[k].camera);
    draw_view_decorations(decorations, v, app.views.contents(drawn[k].kind), app.session.geometry());
  }
  // GL work is finished at the marks only when the benchmark times the
  // parts; otherwise the rasteriser overlaps the next frame's CPU work.
  if (benchmark.timing_parts()) glFinish();
  benchmark.mark_drawn();
  ImGui::Render();
  glViewport(0, 0, fb_width, fb_height);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  app.frame.resolve();
  app.frame.blit_to_default();
  glfwSwapBuffers(app.window);
}

// The frame's time, the "ready" event (frame 3), the autosave, and the scripted quits.
void end_frame(const ViewerOptions& options, ViewerApp& app, std::chrono::steady_clock::time_point frame_start,
               double pixel_ratio, EditBenchmark& benchmark, bool& ready_written) {
  if (benchmark.timing_parts()) glFinish();
  const auto now = std::chrono::steady_clock::now();
  app.last_frame_ms = std::chrono::duration<double, std::milli>(now - frame_start).count();
  app.average_frame_ms = app.frame_count == 0 ? app.last_frame_ms : 0.9 * app.average_frame_ms + 0.1 * app.last_frame_ms;
  ++app.frame_count;
  if (!ready_written && app.frame_count >= 3) {
    write_ready_event(app, pixel_ratio);
    ready_written = true;
  }
  if (app.autosave_enabled && !app.session.path().empty()) {
    const std::string recovery_path = app.recovery.path_for(app.session.path());
    const auto period = std::chrono::milliseconds(std::lround(1000 * options.autosave_seconds));
    if (app.session.autosave(recovery_path, period))
      app.session.log_event({{"event", "autosave"}, {"path", recovery_path}});
  }
  if (benchmark.end_frame(frame_start, app.session, std::cout)) app.quit = true;
  if (options.exit_after_frames > 0 && app.frame_count >= options.exit_after_frames) app.quit = true;
}

// Frames until the window closes or a script quits: events, layout, script, the finished
// step, the UI, the views, the drawing. Returns the scripted steps' state.
StepScript frame_loop(const ViewerOptions& options, ViewerApp& app) {
  const int gap = 4;
  bool ready_written = false;
  StepScript script;
  EditBenchmark benchmark(options.benchmark_frames);
  while (!glfwWindowShouldClose(app.window) && !app.quit) {
    const bool busy = app.drag_pane >= 0 || app.job.running() || app.motion_playing || options.benchmark_frames > 0 ||
                      options.exit_after_frames > 0 || app.frame_count < 5;
    if (busy) glfwPollEvents();
    else glfwWaitEventsTimeout(0.25);
    const auto frame_start = std::chrono::steady_clock::now();  // frame time excludes waiting for events
    int fb_width, fb_height, win_width, win_height;
    glfwGetFramebufferSize(app.window, &fb_width, &fb_height);
    glfwGetWindowSize(app.window, &win_width, &win_height);
    if (fb_width <= 0 || fb_height <= 0) continue;
    const double pixel_ratio = win_width > 0 ? double(fb_width) / win_width : 1.0;
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    const int num_panes = layout_views(app, pixel_ratio, fb_height, gap);
    const double step_seconds = script_frame(options, app, script);
    collect_finished_step(app, step_seconds, script);
    handle_ui(app, pixel_ratio, gap);
    update_views(app, benchmark);
    render_frame(app, fb_width, fb_height, num_panes, pixel_ratio, benchmark);
    if (app.requested_screenshot) {
      app.screenshot(*app.requested_screenshot);
      app.requested_screenshot.reset();
    }
    end_frame(options, app, frame_start, pixel_ratio, benchmark, ready_written);
  }
  return script;
}

}  // namespace

int run_viewer(const ViewerOptions& options) {
  if (const std::optional<int> code = start_glfw(options)) return *code;
  // Owned here so its GL objects go before the context does.
  auto app_holder = std::make_unique<ViewerApp>();
  ViewerApp& app = *app_holder;
  app.options = options;
  app.parameters = options.parameters;
  app.display.guides = options.guides;
  if (const std::optional<int> code = open_window(options, app)) return *code;
  start_imgui(app);
  std::string error;
  if (!app.views.initialize(&error)) {
    std::cerr << "voussoir view: " << error << "\n";
    return 4;
  }
  configure_app(options, app);
  const StepScript script = frame_loop(options, app);
  if (!options.screenshot_on_exit.empty()) {
    write_image(options.screenshot_on_exit, app.frame.width(), app.frame.height(), app.frame.read());
    std::cout << "view: wrote " << options.screenshot_on_exit << std::endl;
  }
  app.session.log_event({{"event", "exit"}, {"frames", app.frame_count}});
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  GLFWwindow* window = app.window;
  app_holder.reset();
  glfwDestroyWindow(window);
  glfwTerminate();
  // Scripts (--run-step ... --exit-when-idle) learn of a failed step as the CLI reports one.
  return options.exit_when_idle && script.failed ? 3 : 0;
}

}  // namespace voussoir::viewer
