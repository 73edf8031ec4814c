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
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <memory>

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
}  // namespace

int run_viewer(const ViewerOptions& options) {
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
  // Owned here so its GL objects go before the context does.
  auto app_holder = std::make_unique<ViewerApp>();
  ViewerApp& app = *app_holder;
  app.options = options;
  app.parameters = options.parameters;
  app.display.guides = options.guides;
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

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  ImGui::StyleColorsLight();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 0;
  style.FrameRounding = 3;
  style.GrabRounding = 3;
  style.WindowBorderSize = 0;
  load_ui_font(15.0f);
  // Installed before ImGui's callbacks, which chain to it.
  glfwSetWindowUserPointer(app.window, &app);
  glfwSetKeyCallback(app.window, key_callback);
  glfwSetWindowCloseCallback(app.window, close_callback);
  glfwSetDropCallback(app.window, drop_callback);
  ImGui_ImplGlfw_InitForOpenGL(app.window, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");

  std::string error;
  if (!app.views.initialize(&error)) {
    std::cerr << "voussoir view: " << error << "\n";
    return 4;
  }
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

  const int gap = 4;
  bool ready_written = false, step_failed = false, steps_stopped = false;
  size_t steps_started = 0;
  EditBenchmark benchmark(options.benchmark_frames);
  auto frame_start = std::chrono::steady_clock::now();
  while (!glfwWindowShouldClose(app.window) && !app.quit) {
    const bool busy = app.drag_pane >= 0 || app.job.running() || app.motion_playing || options.benchmark_frames > 0 ||
                      options.exit_after_frames > 0 || app.frame_count < 5;
    if (busy) glfwPollEvents();
    else glfwWaitEventsTimeout(0.25);
    frame_start = std::chrono::steady_clock::now();  // frame time excludes waiting for events
    int fb_width, fb_height, win_width, win_height;
    glfwGetFramebufferSize(app.window, &fb_width, &fb_height);
    glfwGetWindowSize(app.window, &win_width, &win_height);
    if (fb_width <= 0 || fb_height <= 0) continue;
    const double pixel_ratio = win_width > 0 ? double(fb_width) / win_width : 1.0;

    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();

    // Layout: the panel on the left, the views side by side on the right.
    const int panel = int(app.panel_width * pixel_ratio);
    app.views_area = {panel, 0, std::max(1, int(io.DisplaySize.x * pixel_ratio) - panel), fb_height};
    const int num_panes = app.show_blocks_slot ? 4 : 3;
    std::vector<double> fractions(app.fractions.begin(), app.fractions.begin() + num_panes);
    const std::vector<Viewport> viewports = layout_row(app.views_area, fractions, gap);
    // On resize a 2D view keeps its scale and centre; the 3D view its orbit.
    for (int k = 0; k < num_panes; ++k) app.panes[k].viewport = viewports[k];

    // The steps asked for on the command line, in turn (the next once the last
    // was collected), and their scripted cancel.
    if (steps_started < options.run_steps.size() && !steps_stopped && !app.job.active() && app.frame_count >= 3) {
      const std::optional<PipelineStep> step = pipeline_step_named(options.run_steps[steps_started++]);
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
    if (options.exit_when_idle && (steps_started == options.run_steps.size() || steps_stopped) && !app.job.active() &&
        app.frame_count >= 3)
      app.quit = true;

    // Collect a finished background job.
    {
      bool success = false;
      Scene result;
      std::string job_message;
      const std::string label = app.job.label();
      if (app.job.collect(success, result, job_message)) {
        app.session.log_event({{"event", "step_finished"}, {"label", label}, {"success", success},
                               {"message", job_message}, {"seconds", step_seconds}});
        if (success && app.job_step == PipelineStep::Simulate) {
          app.motion = std::move(app.pending_motion);
          app.motion_time = 0;
          app.motion_playing = true;
          app.say(std::string("simulation done: ") + (app.motion->stands ? "it stands" : "it falls") + ", " +
                  std::to_string(app.motion->moved_blocks) + " blocks moved");
        } else if (success) {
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
        } else if (job_message.rfind("cancelled", 0) == 0) {
          app.say(label + " cancelled; the scene is unchanged");
          steps_stopped = true;
        } else {
          app.say(label + " failed: " + job_message);
          step_failed = steps_stopped = true;
        }
      }
    }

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

    // Benchmark: drag the central circle's weight up and down automatically.
    benchmark.edit(app.session, app.sigma());

    benchmark.mark_edited();
    if (app.session.version() != app.shown_version) {
      app.views.set_geometry(app.session.geometry(), app.display);
      app.shown_version = app.session.version();
    }
    app.views.set_hover(app.hover);
    benchmark.mark_built(app.views.last_update().build_ms);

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
    // Decorations are in ImGui (window) coordinates; a fit leaves their rows free.
    for (ViewPane& pane : drawn) {
      const Viewport& v = pane.viewport;
      const Viewport window_viewport{int(v.x / pixel_ratio), int(v.y / pixel_ratio), int(v.width / pixel_ratio),
                                     int(v.height / pixel_ratio)};
      pane.rows = reserved_rows(window_viewport, app.views.contents(pane.kind), pixel_ratio);
    }
    app.views.draw(drawn, fb_height, nullptr);
    for (int k = 0; k < num_panes; ++k) {
      app.panes[k].camera = drawn[k].camera;
      app.panes[k].fitted = drawn[k].fitted;
      Viewport v = drawn[k].viewport;
      v = {int(v.x / pixel_ratio), int(v.y / pixel_ratio), int(v.width / pixel_ratio), int(v.height / pixel_ratio)};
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
  return options.exit_when_idle && step_failed ? 3 : 0;
}

}  // namespace voussoir::viewer
