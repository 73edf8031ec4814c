// The viewer's dialogs and overlays (ImGui): the modal questions (unsaved
// changes, restoring a recovery file), the open / save / export dialogs with
// recent files and a simple folder browser, the keyboard help, and the hover
// read-out beside the cursor.

#include <imgui.h>
#include <imgui_stdlib.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "app/viewer/panel_widgets.h"
#include "app/viewer/viewer_app.h"

namespace voussoir::viewer {
namespace {

struct QuestionButton {
  const char* label;
  const char* name;  // in the log
  char answer;
};

// A modal question with its buttons in a row; the buttons' rectangles (window
// coordinates) are logged once the popup has settled, so tests can click them.
char ask(EditSession& session, const char* title, const std::string& text, const std::vector<QuestionButton>& buttons,
         char key_answer, int& frames) {
  if (!ImGui::IsPopupOpen(title)) ImGui::OpenPopup(title);
  const ImVec2 centre(ImGui::GetIO().DisplaySize.x * 0.5f, ImGui::GetIO().DisplaySize.y * 0.5f);
  ImGui::SetNextWindowPos(centre, ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(ImVec2(480, 0));
  char answer = 0;
  if (!ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize)) return 0;
  wrapped_text(text);
  ImGui::Spacing();
  nlohmann::json rectangles = nlohmann::json::object();
  const float width = (ImGui::GetContentRegionAvail().x - ImGui::GetStyle().ItemSpacing.x * (buttons.size() - 1)) /
                      float(buttons.size());
  for (size_t k = 0; k < buttons.size(); ++k) {
    if (k > 0) ImGui::SameLine();
    if (ImGui::Button(buttons[k].label, ImVec2(width, 0))) answer = buttons[k].answer;
    const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
    rectangles[buttons[k].name] = {lo.x, lo.y, hi.x - lo.x, hi.y - lo.y};
  }
  if (++frames == 3) session.log_event({{"event", "question"}, {"title", title}, {"buttons", rectangles}});
  if (key_answer) answer = key_answer;
  if (answer) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
  return answer;
}

// The entries of a folder, read again only when the folder changes.
const std::vector<FolderEntry>& folder_entries(const std::string& folder, const std::vector<std::string>& extensions) {
  static std::string cached_folder = "\n";
  static std::vector<std::string> cached_extensions;
  static std::vector<FolderEntry> entries;
  if (folder != cached_folder || extensions != cached_extensions) {
    entries = list_folder(folder, extensions);
    cached_folder = folder;
    cached_extensions = extensions;
  }
  return entries;
}

// A path field with the recent scenes and the typed path's folder below it:
// a click on a file takes it, a double click takes it and accepts, a click on
// a folder goes into it. Returns true when the user accepted a path.
// key: Enter or Escape from the viewer's key queue (ImGui 1.86 misses a press
// and release that come between two frames).
bool path_dialog(const char* id, const char* action, bool& open, std::string& path,
                 const std::vector<std::string>& extensions, const std::vector<std::string>& recent, char key) {
  namespace fs = std::filesystem;
  if (open) {
    ImGui::OpenPopup(id);
    open = false;
  }
  bool accepted = false;
  ImGui::SetNextWindowSize(ImVec2(540, 0), ImGuiCond_Appearing);
  if (!ImGui::BeginPopupModal(id, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return false;
  ImGui::TextUnformatted("Path:");
  ImGui::SetNextItemWidth(500);
  if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
  bool enter = ImGui::InputText("##path", &path, ImGuiInputTextFlags_EnterReturnsTrue) || key == '\n';
  const fs::path typed(path);
  std::error_code error;
  const bool typed_folder = !path.empty() && fs::is_directory(typed, error);
  const std::string folder = typed_folder ? path : typed.parent_path().string();
  const std::string file_name = typed_folder ? std::string() : typed.filename().string();
  if (!recent.empty()) {
    ImGui::TextUnformatted("Recent:");
    ImGui::BeginChild("recent", ImVec2(500, ImGui::GetTextLineHeightWithSpacing() * std::min<float>(5, recent.size()) + 8),
                      true);
    for (const std::string& entry : recent) {
      if (ImGui::Selectable(elide_left(entry, 470, text_width).c_str(), entry == path,
                            ImGuiSelectableFlags_AllowDoubleClick)) {
        path = entry;
        enter |= ImGui::IsMouseDoubleClicked(0);
      }
    }
    ImGui::EndChild();
  }
  const std::string shown_folder = fs::absolute(folder.empty() ? fs::path(".") : fs::path(folder), error).lexically_normal().string();
  ImGui::TextUnformatted(elide_left("Folder: " + shown_folder, 500, text_width).c_str());
  ImGui::BeginChild("folder", ImVec2(500, 180), true);
  const fs::path here = folder.empty() ? fs::path(".") : fs::path(folder);
  if (ImGui::Selectable("../")) path = (fs::absolute(here, error).parent_path() / file_name).string();
  for (const FolderEntry& entry : folder_entries(folder, extensions)) {
    const std::string label = entry.folder ? entry.name + "/" : entry.name;
    if (!ImGui::Selectable(label.c_str(), entry.path == path, ImGuiSelectableFlags_AllowDoubleClick)) continue;
    if (entry.folder) {
      path = (fs::path(entry.path) / file_name).string();
    } else {
      path = entry.path;
      enter |= ImGui::IsMouseDoubleClicked(0);
    }
  }
  ImGui::EndChild();
  if (ImGui::Button(action, ImVec2(120, 0)) || enter) {
    accepted = !path.empty() && !typed_folder;
    if (accepted) ImGui::CloseCurrentPopup();
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel", ImVec2(120, 0)) || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape)) || key == 27)
    ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
  return accepted;
}

}  // namespace

void ViewerApp::draw_questions() {
  if (question == Question::None) {
    question_frames = 0;
    return;
  }
  const char key = question_key;
  question_key = 0;
  const std::string name = session.path().empty() ? std::string("this scene") : session.path();
  if (question == Question::UnsavedChanges) {
    const char* doing = pending.kind == PendingAction::Quit   ? "Quitting"
                        : pending.kind == PendingAction::Open ? "Opening another scene"
                                                              : "Making a new best-fit input for the dropped target";
    const char answer = ask(session, "Unsaved changes",
                            std::string(doing) + " drops the unsaved changes to " + name + ". Save them first?",
                            {{"Save (S)", "save", 's'}, {"Discard (D)", "discard", 'd'}, {"Cancel (Esc)", "cancel", 'c'}},
                            key, question_frames);
    if (answer) answer_unsaved(answer);
  } else if (question == Question::ReplaceFile) {
    const char answer = ask(session, "Replace file", replace_path + " exists. Export COMPAS replaces it. Replace it?",
                            {{"Replace (R)", "replace", 'r'}, {"Cancel (Esc)", "cancel", 'c'}}, key, question_frames);
    if (answer) answer_replace(answer);
  } else {
    std::string text = "Unsaved changes to " + name + " were kept on " + recovery_offer.written_at +
                       ", when the viewer last closed without saving them.";
    if (recovery_offer.scene_newer) text += " The scene file was written after that: restoring replaces what it holds now.";
    text += " Restore them?";
    const char answer = ask(session, "Restore unsaved changes", text,
                            {{"Restore (R)", "restore", 'r'}, {"Discard (D)", "discard", 'd'}}, key, question_frames);
    if (answer) answer_restore(answer);
  }
  if (question == Question::None) question_frames = 0;
}

void ViewerApp::draw_path_dialogs() {
  const std::vector<std::string> recent_scenes = recent.existing();
  const char key = dialog_key;
  dialog_key = 0;
  // What each dialog proposes, as it opens (tests read it).
  for (const auto& [opening, title] : {std::pair<bool, const char*>{open_dialog, "Open scene"},
                                       {save_dialog, "Save scene"},
                                       {export_dialog, "Export glTF"},
                                       {export_compas_dialog, "Export COMPAS"}})
    if (opening) session.log_event({{"event", "dialog"}, {"title", title}, {"path", dialog_path}});
  if (path_dialog("Open scene", "Open", open_dialog, dialog_path, {".json"}, recent_scenes, key))
    request({PendingAction::Open, dialog_path});
  if (path_dialog("Save scene", "Save", save_dialog, dialog_path, {".json"}, {}, key)) save(dialog_path);
  // A save dialog closed without saving drops what was to follow the save (a quit, an open).
  if (!save_dialog && !ImGui::IsPopupOpen("Save scene")) after_save = {};
  if (path_dialog("Export glTF (.glb or .gltf)", "Export", export_dialog, dialog_path, {".glb", ".gltf"}, {}, key))
    export_gltf(dialog_path);
  if (path_dialog("Export COMPAS FormDiagram (.json)", "Export", export_compas_dialog, dialog_path, {".json"}, {}, key))
    export_compas_or_ask(dialog_path);
}

void ViewerApp::draw_help() {
  if (!show_help) return;
  const ImVec2 centre(ImGui::GetIO().DisplaySize.x * 0.5f, ImGui::GetIO().DisplaySize.y * 0.5f);
  ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(ImVec2(620, 0), ImGuiCond_Appearing);
  if (!ImGui::Begin("Keys and mouse (F1 or ? to close)", &show_help, ImGuiWindowFlags_NoCollapse)) {
    ImGui::End();
    return;
  }
  static const char* const rows[][2] = {
      {"3D views: left drag / right drag / wheel", "turn / pan / zoom"},
      {"2D views: drag / wheel", "pan / zoom at the cursor"},
      {"double click in a view, F", "fit the view (all views)"},
      {"1, then drag a power circle (form view)", "change that weight; nearby weights follow (the falloff)"},
      {"2, then drag a vertex (form view)", "move the vertex in plan"},
      {"3, then click a vertex (form view)", "support it, or free it"},
      {"4", "inspect only: hover to read values"},
      {"hover anything", "its values beside the cursor; its dual highlighted in the other views"},
      {"Ctrl+Z / Ctrl+Shift+Z or Ctrl+Y", "undo / redo"},
      {"Ctrl+O / Ctrl+S / Ctrl+Shift+S", "open / save / save as"},
      {"drop a .json onto the window", "open it (a scene, or a COMPAS FormDiagram)"},
      {"drop an .obj / .ply / .off", "use it as the best-fit target"},
      {"Ctrl+E", "export glTF (.glb or .gltf)"},
      {"Ctrl+Shift+E", "export a COMPAS FormDiagram (.json)"},
      {"F12 / Shift+F12", "screenshot of the window / of the view under the mouse"},
      {"Ctrl+Q, or close the window", "quit (asks when changes are unsaved)"},
      {"F1 or ?", "this help"},
  };
  ImGui::Columns(2, "keys", false);
  ImGui::SetColumnWidth(0, 300);
  for (const auto& row : rows) {
    wrapped_text(row[0]);
    ImGui::NextColumn();
    wrapped_text(row[1]);
    ImGui::NextColumn();
  }
  ImGui::Columns(1);
  ImGui::Separator();
  wrapped_text("Unsaved changes are kept in a recovery file a few seconds after each change; opening the scene "
               "again after a crash offers to restore them. docs/viewer.md has the details.");
  ImGui::End();
}

void ViewerApp::draw_hover_tooltip() {
  const SceneGeometry& g = session.geometry();
  if (hover.kind == Hover::None || hover_pane < 0 || hover_over_ui || question != Question::None ||
      ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopup)) {
    logged_readout = {};
    return;
  }
  ImGui::BeginTooltip();
  ImGui::PushTextWrapPos(ImGui::GetFontSize() * 24);
  if (hover.kind == Hover::Vertex && hover.index < g.num_vertices()) {
    const int v = hover.index;
    ImGui::Text("vertex %d   height z %.4g", v, g.vertices(v, 2));
    if (g.supported[v]) ImGui::TextUnformatted("supported");
    if (g.has_weights())
      ImGui::Text("weight %.4g (power circle radius %.4g)", g.weights[v], std::sqrt(std::max(0.0, g.weights[v])));
    if (std::binary_search(g.hidden_vertices.begin(), g.hidden_vertices.end(), v))
      wrapped_text("hidden: its power cell is empty, so it has no edge and carries no force; a larger weight "
                   "brings it back");
  } else if (hover.kind == Hover::Edge && hover.index < g.num_edges()) {
    const int e = hover.index, a = g.edges(e, 0), b = g.edges(e, 1);
    const double length = (g.vertices.row(a) - g.vertices.row(b)).norm();
    ImGui::Text("edge %d, vertices %d - %d", e, a, b);
    if (g.has_force_densities) {
      ImGui::Text("force density q %.4g", g.force_densities[e]);
      ImGui::Text("force %.4g (q x length %.4g)", g.force_densities[e] * length, length);
    }
  } else if (hover.kind == Hover::Face && hover.index < g.num_faces()) {
    ImGui::Text("face %d (a vertex of the force diagram)", hover.index);
  } else if (hover.kind == Hover::Block && hover.index < g.blocks.num_blocks()) {
    const auto& block = g.blocks.blocks[hover.index];
    ImGui::Text("%s%s", block_name(hover.index).c_str(), block.support ? " (on a support)" : "");
    ImGui::Text("volume %.4g   mass %.4g", block.volume, block.mass);
    std::string neighbours;
    for (int other : block.neighbours) neighbours += (neighbours.empty() ? "" : ", ") + std::to_string(other + 1);
    wrapped_text("neighbours: " + (neighbours.empty() ? std::string("none") : neighbours));
  }
  ImGui::PopTextWrapPos();
  // Logged once it has settled (an auto-sized window takes a frame), for tests.
  readout_frames = hover == logged_readout ? readout_frames + 1 : 0;
  logged_readout = hover;
  if (readout_frames == 2) {
    const ImVec2 at = ImGui::GetWindowPos(), size = ImGui::GetWindowSize(), mouse = ImGui::GetIO().MousePos;
    const char* kinds[] = {"none", "vertex", "edge", "face", "block"};
    session.log_event({{"event", "hover_readout"}, {"kind", kinds[hover.kind]}, {"index", hover.index},
                       {"rect", {at.x, at.y, size.x, size.y}}, {"mouse", {mouse.x, mouse.y}}});
  }
  ImGui::EndTooltip();
}

}  // namespace voussoir::viewer
