// What the viewer does on the user's actions: load, save and export, the
// unsaved-work and recovery questions, dropped files, pipeline steps and the
// simulation's playback. The window and its main loop are in viewer_window.cpp.

#include <glad/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <memory>

#include "app/viewer/dropped_files.h"
#include "app/viewer/edit_session.h"
#include "app/viewer/gltf_export.h"
#include "app/viewer/offscreen_render.h"
#include "app/viewer/scene_on_load.h"
#include "app/viewer/image_file.h"
#include "app/viewer/viewer_app.h"
#include "core/compas/compas_form_export.h"
#include "core/compas/scene_file.h"
#include "core/scene_io.h"

namespace voussoir::viewer {

void ViewerApp::say(const std::string& text) {
  message = text;
  message_is_error = false;
  message_time = std::chrono::steady_clock::now();
  std::cout << "view: " << text << std::endl;
}

void ViewerApp::say_error(const std::string& text) {
  say(text);
  message_is_error = true;
}

double ViewerApp::sigma() const {
  const SceneGeometry& g = session.geometry();
  const double diagonal = (g.hi - g.lo).head<2>().norm();
  return sigma_fraction * diagonal * diagonal;
}

void ViewerApp::load(const std::string& path) {
  try {
    OpenedSceneFile opened = open_scene_file(path);
    Scene& scene = opened.scene;
    const SceneOnLoad on_load = prepare_scene_for_display(scene, path);
    const bool has_blocks = scene.blocks.has_value() && !scene.blocks->blocks.empty();
    session.load(std::move(scene), path);
    compas_source = opened.from_compas ? path : std::string();
    clear_motion();
    parameters.stand_load_block = -1;
    if (has_blocks) {  // an assembly opens with its blocks view shown, as wide as the diagrams
      show_blocks_slot = true;
      fractions[3] = std::max(fractions[3], fractions[2]);
    }
    session.log_event({{"event", "open"}, {"path", path}, {"compas", opened.from_compas}});
    if (on_load == SceneOnLoad::HeightsSolved) session.log_event({{"event", "solved_on_load"}});
    for (auto& pane : panes) pane.fitted = false;
    recent.add(path);
    recovery_offer = recovery.find(path);
    const std::string from = opened.from_compas ? " (COMPAS FormDiagram)" : "";
    if (window) glfwSetWindowTitle(window, ("Voussoir - " + path + from).c_str());
    say("opened " + path + from + scene_on_load_note(on_load) +
        (opened.from_compas ? "; Save writes a Voussoir scene beside it, Export COMPAS... a FormDiagram" : ""));
  } catch (const std::exception& error) {
    say_error(std::string("could not open: ") + error.what());
  }
}

bool ViewerApp::save(const std::string& path) {
  const std::string before = session.path();
  try {
    session.save(path);
  } catch (const std::exception& error) {
    say_error(std::string("could not save: ") + error.what());
    return false;
  }
  compas_source.clear();
  recovery.remove(before);
  recovery.remove(path);
  recent.add(path);
  if (window) glfwSetWindowTitle(window, ("Voussoir - " + path).c_str());
  say("saved " + path);
  if (after_save.kind != PendingAction::None) {
    const PendingAction action = after_save;
    after_save = {};
    perform(action);
  }
  return true;
}

void ViewerApp::save_or_ask() {
  if (session.path().empty() || !compas_source.empty()) {
    save_dialog = true;
    dialog_path = compas_source.empty() ? "scene.json" : scene_path_for_compas(compas_source);
  } else {
    save(session.path());
  }
}

void ViewerApp::ask_save_as() {
  save_dialog = true;
  dialog_path = compas_source.empty() ? session.path() : scene_path_for_compas(compas_source);
}

void ViewerApp::export_compas(const std::string& path) {
  try {
    CompasExportSummary summary;
    write_compas_form_diagram(session.scene(), path, &summary);
    session.log_event({{"event", "export_compas"}, {"path", path}, {"vertices", summary.vertices},
                       {"kept_record", summary.kept_record}});
    say("exported the COMPAS FormDiagram " + path);
  } catch (const std::exception& error) {
    say_error(std::string("could not export COMPAS: ") + error.what());
  }
}

void ViewerApp::export_compas_or_ask(const std::string& path) {
  if (!export_replaces_file(path)) {
    export_compas(path);
    return;
  }
  replace_path = path;
  question = Question::ReplaceFile;
}

void ViewerApp::answer_replace(char answer) {
  const std::string path = replace_path;
  replace_path.clear();
  question = Question::None;
  session.log_event({{"event", "answer"}, {"question", "replace"}, {"answer", answer == 'r' ? "replace" : "cancel"}});
  if (answer == 'r') export_compas(path);
  else say("nothing exported: " + path + " kept");
}

void ViewerApp::request(const PendingAction& action) {
  if (action.kind == PendingAction::None) return;
  if (!session.dirty()) {
    perform(action);
    return;
  }
  pending = action;
  question = Question::UnsavedChanges;
}

void ViewerApp::perform(const PendingAction& action) {
  switch (action.kind) {
    case PendingAction::Quit: quit = true; break;
    case PendingAction::Open: load(action.path); break;
    case PendingAction::NewTargetInput:
      try {
        Scene input = scene_with_dropped_target(Scene(), action.path);
        session.load(std::move(input), "");
        clear_motion();
        for (auto& pane : panes) pane.fitted = false;
        if (window) glfwSetWindowTitle(window, "Voussoir - (unsaved best-fit input)");
        say("a new best-fit input for the target " + action.path + ": Run best-fit, then Save as");
      } catch (const std::exception& error) {
        say_error(std::string("could not use the target: ") + error.what());
      }
      break;
    case PendingAction::None: break;
  }
}

void ViewerApp::answer_unsaved(char answer) {
  const PendingAction action = pending;
  session.log_event({{"event", "answer"}, {"question", "unsaved"},
                     {"answer", answer == 's' ? "save" : answer == 'd' ? "discard" : "cancel"}});
  question = Question::None;
  pending = {};
  if (answer == 'd') {
    recovery.remove(session.path());
    perform(action);
  } else if (answer == 's') {
    if (session.path().empty() || !compas_source.empty()) {  // the save dialog first; the action once it saved
      after_save = action;
      save_or_ask();
    } else if (save(session.path())) {
      perform(action);
    }
  }
}

void ViewerApp::answer_restore(char answer) {
  const RecoveryOffer offer = recovery_offer;
  recovery_offer = {};
  question = Question::None;
  session.log_event({{"event", "answer"}, {"question", "restore"}, {"answer", answer == 'r' ? "restore" : "discard"}});
  if (answer != 'r') {
    recovery.remove(session.path());
    say("discarded the unsaved changes kept from " + offer.written_at);
    return;
  }
  try {
    Scene recovered = read_scene(offer.path);
    session.replace_scene(std::move(recovered), "restore unsaved changes",
                          "unsaved changes restored (kept " + offer.written_at + ")");
    clear_motion();
    for (auto& pane : panes) pane.fitted = false;
    say("restored the unsaved changes kept " + offer.written_at + " (Ctrl+Z: the file as saved)");
  } catch (const std::exception& error) {
    say_error(std::string("could not restore: ") + error.what());
  }
}

void ViewerApp::handle_dropped_files() {
  if (dropped.empty() || question != Question::None) return;
  const DroppedFiles files = sort_dropped_files(dropped);
  dropped.clear();
  session.log_event({{"event", "drop"}, {"scene", files.scene}, {"target", files.target}, {"ignored", files.ignored}});
  if (!files.ignored.empty())
    say("not a scene (.json) or a target mesh (.obj, .ply, .off): " + files.ignored.front());
  if (!files.scene.empty()) {
    request({PendingAction::Open, files.scene});
    if (!files.target.empty()) say("dropped a scene and a target: opened the scene; drop the target again onto it");
    return;
  }
  if (files.target.empty()) return;
  if (!session.scene().extra.contains("bestfit")) {
    request({PendingAction::NewTargetInput, files.target});  // replaces the scene: ask first
    return;
  }
  try {  // a best-fit input keeps its path, supports and domain; undoable
    session.replace_scene(scene_with_dropped_target(session.scene(), files.target), "best-fit target",
                          "best-fit target " + files.target + " (Run best-fit)");
    say("best-fit target is now " + files.target + ": Run best-fit");
  } catch (const std::exception& error) {
    say_error(std::string("could not use the target: ") + error.what());
  }
}

std::string ViewerApp::screenshot_folder() const {
  return options.screenshot_dir.empty() ? scene_folder(session.path()) : options.screenshot_dir;
}

void ViewerApp::export_gltf(const std::string& path) {
  try {
    write_gltf(session.geometry(), path);
    say("exported " + path);
  } catch (const std::exception& error) {
    say_error(std::string("could not export: ") + error.what());
  }
}

void ViewerApp::screenshot(int pane) {
  char stamp[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
  std::string name = std::string("voussoir-") + stamp + (pane >= 0 ? "-view" + std::to_string(pane) : "") + ".png";
  const std::string path = (std::filesystem::path(screenshot_folder()) / name).string();
  try {
    if (pane >= 0 && pane < static_cast<int>(panes.size())) {
      const Viewport& v = panes[pane].viewport;
      write_image(path, v.width, v.height, frame.read(v.x, v.y, v.width, v.height));
    } else {
      write_image(path, frame.width(), frame.height(), frame.read());
    }
    say("screenshot " + path);
  } catch (const std::exception& error) {
    say_error(std::string("could not write screenshot: ") + error.what());
  }
}

void ViewerApp::fit_all() {
  for (auto& pane : panes) pane.fitted = false;
}

void ViewerApp::run_step(PipelineStep step) {
  if (job.running()) {  // before pending_motion: the running simulation writes into it
    say("busy: " + job.label());
    return;
  }
  if (step == PipelineStep::Simulate) pending_motion = std::make_shared<RigidBodySimulationResult>();
  job_step = step;
  job.start(pipeline_step_label(step), session.scene(),
            pipeline_step_work(step, parameters, session.path().empty() ? "viewer" : session.path(),
                               step == PipelineStep::Simulate ? pending_motion : nullptr));
}

void ViewerApp::show_motion_frame() {
  display.block_poses = motion ? block_poses_at(*motion, motion_time) : std::vector<BlockPose>();
  shown_version = -1;
}

void ViewerApp::clear_motion() {
  motion.reset();
  motion_playing = false;
  motion_time = 0;
  if (!display.block_poses.empty()) show_motion_frame();
}

void ViewerApp::advance_motion(double seconds) {
  if (!motion_playing || !motion || motion->times.empty()) return;
  motion_time = std::min(motion_time + seconds, motion->times.back());
  if (motion_time >= motion->times.back()) motion_playing = false;
  show_motion_frame();
}

}  // namespace voussoir::viewer
