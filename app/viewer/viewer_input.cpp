#include "app/viewer/viewer_input.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "app/viewer/view_picking.h"
#include "app/viewer/viewer_app.h"

namespace voussoir::viewer {

namespace {

// The pane under the mouse among those shown, or -1.
int pane_under_mouse(const ViewerApp& app, const glm::dvec2& mouse) {
  int pane_under = -1;
  const int shown = app.show_blocks_slot ? static_cast<int>(app.panes.size()) : std::min<int>(3, app.panes.size());
  for (int k = 0; k < shown; ++k)
    if (app.panes[k].viewport.contains(mouse.x, mouse.y)) pane_under = k;
  return pane_under;
}

// A click in a pane starts a drag: an edit in the form view (by mode), a
// block's load in the blocks view, or else the camera's.
void start_drag(ViewerApp& app, const glm::dvec2& mouse, int pane_under) {
  const SceneGeometry& g = app.session.geometry();
  for (int button = 0; button < 3; ++button) {
    if (!ImGui::IsMouseClicked(button)) continue;
    app.drag_pane = pane_under;
    app.drag_button = button;
    app.drag_edit = false;
    ViewPane& pane = app.panes[pane_under];
    const glm::dvec2 local = mouse - glm::dvec2(pane.viewport.x, pane.viewport.y);
    if (button == 0 && pane.kind == ViewKind::Form) {
      const glm::dvec2 world = pane.camera.plane.screen_to_world(local, pane.viewport.width, pane.viewport.height);
      const double tolerance = 8.0 / pane.camera.plane.pixels_per_unit;
      if (app.mode == EditMode::Weights) {
        const int circle = pick_power_circle(g, world, tolerance);
        if (circle >= 0) {
          app.session.begin_weight_drag(circle);
          app.drag_edit = true;
        }
      } else if (app.mode == EditMode::MoveVertices) {
        const Hover picked = pick_form(g, world, tolerance);
        if (picked.kind == Hover::Vertex) {
          app.session.begin_vertex_move(picked.index);
          app.drag_edit = true;
        }
      } else if (app.mode == EditMode::Supports) {
        const Hover picked = pick_form(g, world, tolerance);
        if (picked.kind == Hover::Vertex) app.session.toggle_support(picked.index);
        app.drag_edit = true;  // a click, not a pan
      }
    } else if (button == 0 && pane.kind == ViewKind::Blocks && app.click_loads_block && g.has_blocks()) {
      const glm::dmat4 view_projection(pane.camera.view_projection(pane.viewport.width, pane.viewport.height));
      const int block = pick_block(g.blocks, block_placements(g.blocks, app.display.block_explode, app.display.block_poses),
                                   view_projection, pane.viewport.width, pane.viewport.height, local);
      if (block >= 0) {
        app.parameters.stand_load_block = block;
        app.run_step(PipelineStep::Stand);
        app.drag_edit = true;  // a click, not an orbit
      }
    }
    break;
  }
}

// A drag goes on: the edit follows the mouse, or the camera orbits or pans;
// it ends when its button is up.
void continue_drag(ViewerApp& app, const glm::dvec2& mouse) {
  ImGuiIO& io = ImGui::GetIO();
  const SceneGeometry& g = app.session.geometry();
  ViewPane& pane = app.panes[app.drag_pane];
  const glm::dvec2 delta(io.MouseDelta.x, io.MouseDelta.y);
  const glm::dvec2 local = mouse - glm::dvec2(pane.viewport.x, pane.viewport.y);
  if (app.drag_edit) {
    if (app.session.dragged_vertex() >= 0 && (delta.x != 0 || delta.y != 0)) {
      const glm::dvec2 world = pane.camera.plane.screen_to_world(local, pane.viewport.width, pane.viewport.height);
      const int v = app.session.dragged_vertex();
      if (app.mode == EditMode::Weights) {
        const glm::dvec2 centre(g.vertices(v, 0), g.vertices(v, 1));
        const double r = glm::length(world - centre);
        app.session.drag_weight(r * r, app.sigma());
      } else if (app.mode == EditMode::MoveVertices) {
        app.session.move_vertex(world.x, world.y);
      }
    }
  } else if (is_3d_view(pane.kind)) {
    if (app.drag_button == 0) pane.camera.orbit.orbit(delta);
    else pane.camera.orbit.pan(delta, pane.viewport.height);
  } else {
    pane.camera.plane.pan(delta);
  }
  if (!ImGui::IsMouseDown(app.drag_button)) {
    if (app.drag_edit) {
      if (app.mode == EditMode::Weights) app.session.end_weight_drag();
      if (app.mode == EditMode::MoveVertices) app.session.end_vertex_move();
    }
    app.drag_pane = -1;
    app.drag_edit = false;
  }
}

// The hover, linked across views, picked again only when the mouse, the view
// or the scene changed (a 3D pick projects every vertex).
void update_hover(ViewerApp& app, const glm::dvec2& mouse, int pane_under, bool over_ui) {
  const SceneGeometry& g = app.session.geometry();
  glm::mat4 camera_now(0.0f);
  Viewport viewport_now;
  if (pane_under >= 0) {
    const ViewPane& pane = app.panes[pane_under];
    camera_now = pane.camera.view_projection(pane.viewport.width, pane.viewport.height);
    viewport_now = pane.viewport;
  }
  const bool same_as_last = mouse == app.hover_mouse && pane_under == app.hover_pane &&
                            app.session.version() == app.hover_version && over_ui == app.hover_over_ui &&
                            camera_now == app.hover_camera && viewport_now.x == app.hover_viewport.x &&
                            viewport_now.y == app.hover_viewport.y && viewport_now.width == app.hover_viewport.width &&
                            viewport_now.height == app.hover_viewport.height;
  app.hover_mouse = mouse;
  app.hover_version = app.session.version();
  app.hover_over_ui = over_ui;
  app.hover_camera = camera_now;
  app.hover_viewport = viewport_now;
  // While a weight or vertex is dragged (by the mouse or the benchmark) the
  // hover stays on what is dragged: no pick per edit.
  const bool dragging = app.drag_pane >= 0 || app.session.dragged_vertex() >= 0;
  if (same_as_last && !dragging) return;
  Hover hover;
  if (!over_ui && pane_under >= 0 && !dragging) {
    ViewPane& pane = app.panes[pane_under];
    const glm::dvec2 local = mouse - glm::dvec2(pane.viewport.x, pane.viewport.y);
    if (pane.kind == ViewKind::Form || pane.kind == ViewKind::Force) {
      const glm::dvec2 world = pane.camera.plane.screen_to_world(local, pane.viewport.width, pane.viewport.height);
      const double tolerance = 6.0 / pane.camera.plane.pixels_per_unit;
      hover = pane.kind == ViewKind::Form ? pick_form(g, world, tolerance) : pick_force(g, world, tolerance);
    } else if (pane.kind == ViewKind::Surface3D) {
      const glm::dmat4 view_projection(pane.camera.view_projection(pane.viewport.width, pane.viewport.height));
      hover = pick_surface(g, view_projection, pane.viewport.width, pane.viewport.height, local);
    } else if (pane.kind == ViewKind::Blocks && g.has_blocks()) {
      const glm::dmat4 view_projection(pane.camera.view_projection(pane.viewport.width, pane.viewport.height));
      const int block = pick_block(g.blocks, block_placements(g.blocks, app.display.block_explode, app.display.block_poses), view_projection,
                                   pane.viewport.width, pane.viewport.height, local);
      if (block >= 0) hover = {Hover::Block, block};
    }
  }
  if (!dragging) app.hover = hover;
  app.hover_pane = pane_under;
}

}  // namespace

// Mouse handling of the views: camera navigation and the edits.
void handle_view_mouse(ViewerApp& app) {
  ImGuiIO& io = ImGui::GetIO();
  const glm::dvec2 mouse(io.MousePos.x, io.MousePos.y);
  const bool over_ui = io.WantCaptureMouse;
  const int pane_under = pane_under_mouse(app, mouse);
  if (app.drag_pane < 0 && !over_ui && pane_under >= 0 && app.splitter_drag < 0) start_drag(app, mouse, pane_under);
  if (app.drag_pane >= 0) continue_drag(app, mouse);
  // Zoom; a double click fits the pane again.
  if (!over_ui && pane_under >= 0 && io.MouseWheel != 0) {
    ViewPane& pane = app.panes[pane_under];
    const double factor = std::pow(1.15, io.MouseWheel);
    const glm::dvec2 local = mouse - glm::dvec2(pane.viewport.x, pane.viewport.y);
    if (pane.camera.is_3d) pane.camera.orbit.zoom(factor);
    else pane.camera.plane.zoom_at(local, factor, pane.viewport.width, pane.viewport.height);
  }
  if (!over_ui && pane_under >= 0 && ImGui::IsMouseDoubleClicked(0)) app.panes[pane_under].fitted = false;

  update_hover(app, mouse, pane_under, over_ui);
}

void key_callback(GLFWwindow* window, int key, int, int action, int mods) {
  auto* app = static_cast<ViewerApp*>(glfwGetWindowUserPointer(window));
  if (app && (action == GLFW_PRESS || (action == GLFW_REPEAT && key == GLFW_KEY_Z))) app->pending_keys.push_back({key, mods});
}

namespace {
// A key that answers the open question: S save, D discard, C or Escape cancel, R restore or replace.
char question_answer(Question question, int key) {
  if (question == Question::UnsavedChanges) {
    if (key == GLFW_KEY_S) return 's';
    if (key == GLFW_KEY_D) return 'd';
    if (key == GLFW_KEY_C || key == GLFW_KEY_ESCAPE) return 'c';
  } else if (question == Question::RestoreRecovery) {
    if (key == GLFW_KEY_R) return 'r';
    if (key == GLFW_KEY_D) return 'd';
  } else if (question == Question::ReplaceFile) {
    if (key == GLFW_KEY_R) return 'r';
    if (key == GLFW_KEY_C || key == GLFW_KEY_ESCAPE) return 'c';
  }
  return 0;
}
}  // namespace

void handle_keys(ViewerApp& app) {
  ImGuiIO& io = ImGui::GetIO();
  std::vector<std::pair<int, int>> keys;
  keys.swap(app.pending_keys);
  if (app.question != Question::None) {  // a question takes its answer and nothing else
    // Keys that came with the frame that opened it were pressed before it was
    // there (the end of a typed path): not answers.
    if (app.question_frames <= 1) return;
    for (const auto& [key, mods] : keys)
      if (const char answer = question_answer(app.question, key)) app.question_key = answer;
    return;
  }
  // A path dialog: Enter accepts, Escape cancels, even between two frames, and
  // also before its field has taken the keyboard (a frame or two after it opens).
  if (io.WantTextInput || ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel)) {
    for (const auto& [key, mods] : keys) {
      if (key == GLFW_KEY_ENTER || key == GLFW_KEY_KP_ENTER) app.dialog_key = '\n';
      if (key == GLFW_KEY_ESCAPE) app.dialog_key = 27;
    }
    return;
  }
  for (const auto& [key, mods] : keys) {
    const bool ctrl = mods & GLFW_MOD_CONTROL, shift = mods & GLFW_MOD_SHIFT;
    if (key == GLFW_KEY_F1 || (shift && !ctrl && key == GLFW_KEY_SLASH)) {
      app.show_help = !app.show_help;
      app.session.log_event({{"event", "help"}, {"shown", app.show_help}});
    } else if (ctrl && key == GLFW_KEY_Z) {
      if (shift ? app.session.redo() : app.session.undo()) app.say(shift ? "redo" : "undo");
    } else if (ctrl && key == GLFW_KEY_Y) {
      if (app.session.redo()) app.say("redo");
    } else if (ctrl && key == GLFW_KEY_O) {
      app.open_dialog = true;  // the unsaved-changes question comes once a scene is chosen
      app.dialog_path = app.session.path();
    } else if (ctrl && key == GLFW_KEY_S) {
      if (shift) app.ask_save_as();
      else app.save_or_ask();
    } else if (ctrl && shift && key == GLFW_KEY_E) {
      app.export_compas_dialog = true;
      app.dialog_path = compas_export_path(app.session.path());
    } else if (ctrl && key == GLFW_KEY_E) {
      app.export_dialog = true;
      app.dialog_path = path_beside_scene(app.session.path(), ".glb", "voussoir.glb");
    } else if (ctrl && key == GLFW_KEY_Q) {
      app.request({PendingAction::Quit, ""});
    } else if (!ctrl && key == GLFW_KEY_F12) {
      app.requested_screenshot = shift ? app.hover_pane : -1;
    } else if (!ctrl && key == GLFW_KEY_F) {
      app.fit_all();
    } else if (!ctrl && key == GLFW_KEY_1) {
      app.mode = EditMode::Weights;
    } else if (!ctrl && key == GLFW_KEY_2) {
      app.mode = EditMode::MoveVertices;
    } else if (!ctrl && key == GLFW_KEY_3) {
      app.mode = EditMode::Supports;
    } else if (!ctrl && key == GLFW_KEY_4) {
      app.mode = EditMode::Inspect;
    }
  }
}

// Draggable gaps between the views.
void handle_splitters(ViewerApp& app, int gap) {
  ImGuiIO& io = ImGui::GetIO();
  const int n = static_cast<int>(app.panes.size());
  for (int k = 0; k + 1 < n; ++k) {
    const Viewport& left = app.panes[k].viewport;
    const float x = float(left.x + left.width);
    const bool over = io.MousePos.x >= x - 2 && io.MousePos.x <= x + gap + 2 && io.MousePos.y >= left.y &&
                      io.MousePos.y < left.y + left.height;
    if (over || app.splitter_drag == k) ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeEW);
    if (over && app.drag_pane < 0 && ImGui::IsMouseClicked(0) && !io.WantCaptureMouse) app.splitter_drag = k;
  }
  if (app.splitter_drag >= 0) {
    const int k = app.splitter_drag;
    const double total_width = app.views_area.width;
    double sum = 0;
    for (int i = 0; i < n; ++i) sum += app.fractions[i];
    const double moved = io.MouseDelta.x / total_width * sum;
    const double min_fraction = 0.08 * sum;
    if (app.fractions[k] + moved > min_fraction && app.fractions[k + 1] - moved > min_fraction) {
      app.fractions[k] += moved;
      app.fractions[k + 1] -= moved;
    }
    if (!ImGui::IsMouseDown(0)) app.splitter_drag = -1;
  }
}

}  // namespace voussoir::viewer
