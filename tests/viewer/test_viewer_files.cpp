// The viewer's files and panel layout, GL-free (app/viewer/viewer_files.h,
// dropped_files.h, panel_layout.h): recovery files are named per scene and
// found again from another relative path, offered only for their scene, and
// an autosaved scene restores exactly; the recent list keeps order, bound and
// uniqueness across a restart; dropped files are sorted by kind and a dropped
// mesh becomes the best-fit target; fields, elided paths and folder listings
// fit their rows.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include "app/viewer/dropped_files.h"
#include "app/viewer/edit_session.h"
#include "app/viewer/panel_layout.h"
#include "app/viewer/viewer_files.h"
#include "core/bestfit/bestfit_spec.h"
#include "core/compas/scene_file.h"
#include "core/input_error.h"
#include "core/scene_io.h"
#include "tests/support/temp_folder.h"

namespace voussoir::viewer {
namespace {
namespace fs = std::filesystem;

// A fresh folder under the test's temporary folder.
fs::path scratch(const std::string& name) {
  const fs::path folder = fs::path(voussoir::test_support::test_path(name));
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

std::string example(const std::string& name) { return std::string(VOUSSOIR_SOURCE_DIR) + "/examples/" + name; }

TEST(RecoveryFile, NameIsTheStemAndAHashOfTheAbsolutePath) {
  const fs::path folder = scratch("names");
  const fs::path scene = folder / "vault.json";
  const std::string name = recovery_file_name(scene.string());
  ASSERT_EQ(name.size(), std::string("vault-").size() + 16 + std::string(".json").size()) << name;
  EXPECT_EQ(name.rfind("vault-", 0), 0u);
  EXPECT_EQ(name.substr(name.size() - 5), ".json");
  // The same file through a relative path with a detour: the same name.
  const fs::path cwd = fs::current_path();
  fs::current_path(folder);
  EXPECT_EQ(recovery_file_name("./sub/../vault.json"), name);
  fs::current_path(cwd);
  // Another folder, same stem: another name; another stem: another name.
  EXPECT_NE(recovery_file_name((folder / "other" / "vault.json").string()), name);
  EXPECT_NE(recovery_file_name((folder / "vault2.json").string()), name);
}

TEST(RecoveryFile, StateFolderFollowsXdgStateHome) {
  const char* saved = std::getenv("XDG_STATE_HOME");
  const std::string before = saved ? saved : "";
  setenv("XDG_STATE_HOME", "/some/state", 1);
  EXPECT_EQ(viewer_state_directory(), "/some/state/voussoir");
  EXPECT_EQ(RecoveryStore().directory(), "/some/state/voussoir/recovery");
  unsetenv("XDG_STATE_HOME");
  const char* home = std::getenv("HOME");
  if (home && *home) EXPECT_EQ(viewer_state_directory(), std::string(home) + "/.local/state/voussoir");
  if (saved) setenv("XDG_STATE_HOME", before.c_str(), 1);
}

// An edit autosaved by the session is offered for its scene only, restores
// to the same scene exactly, and is gone once removed.
TEST(RecoveryFile, AutosavedEditIsOfferedForItsSceneAndRestoresExactly) {
  const fs::path folder = scratch("restore");
  const fs::path scene_path = folder / "square_vault.json";
  fs::copy_file(example("square_vault.json"), scene_path);
  const RecoveryStore store((folder / "recovery").string());
  EXPECT_FALSE(store.find(scene_path.string()).found);

  EditSession session;
  session.load(read_scene(scene_path.string()), scene_path.string());
  EXPECT_FALSE(session.autosave(store.path_for(scene_path.string()), std::chrono::milliseconds(0)))
      << "nothing changed yet";
  session.toggle_support(40);
  ASSERT_TRUE(session.dirty());
  ASSERT_TRUE(session.autosave(store.path_for(scene_path.string()), std::chrono::milliseconds(0)));
  EXPECT_FALSE(session.autosave(store.path_for(scene_path.string()), std::chrono::milliseconds(0)))
      << "written once per change";

  const RecoveryOffer offer = store.find(scene_path.string());
  ASSERT_TRUE(offer.found);
  EXPECT_EQ(offer.path, store.path_for(scene_path.string()));
  EXPECT_FALSE(offer.scene_newer);
  EXPECT_EQ(offer.written_at.size(), std::string("2024-05-01 14:03:00").size()) << offer.written_at;
  EXPECT_FALSE(store.find((folder / "other.json").string()).found);

  const Scene restored = read_scene(offer.path);
  EXPECT_EQ(scene_to_json_text(restored), scene_to_json_text(session.scene()));
  EXPECT_NE(std::find(restored.supports.begin(), restored.supports.end(), 40), restored.supports.end());

  // The scene written after the recovery file: the offer says so.
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  write_scene(read_scene(scene_path.string()), scene_path.string());
  EXPECT_TRUE(store.find(scene_path.string()).scene_newer);

  // Saving clears what is pending; removing deletes the file once.
  session.save(scene_path.string());
  EXPECT_FALSE(session.autosave(store.path_for(scene_path.string()), std::chrono::milliseconds(0)));
  EXPECT_TRUE(store.remove(scene_path.string()));
  EXPECT_FALSE(store.remove(scene_path.string()));
  EXPECT_FALSE(store.find(scene_path.string()).found);
}

TEST(RecoveryFile, OneGivenFileServesEveryScene) {
  const fs::path folder = scratch("given");
  const RecoveryStore store((folder / "unused").string(), (folder / "run.json").string());
  EXPECT_EQ(store.path_for("a.json"), (folder / "run.json").string());
  EXPECT_EQ(store.path_for("/elsewhere/b.json"), (folder / "run.json").string());
}

TEST(RecentFiles, MostRecentFirstUniqueBoundedAndKeptAcrossARestart) {
  const fs::path folder = scratch("recent");
  const fs::path list = folder / "state" / "recent-files";
  std::vector<std::string> scenes;
  for (int k = 0; k < 5; ++k) {
    scenes.push_back((folder / ("scene" + std::to_string(k) + ".json")).string());
    std::ofstream(scenes.back()) << "{}";
  }
  {
    RecentFiles recent(list.string(), 3);
    for (const std::string& scene : scenes) recent.add(scene);
    recent.add(scenes[3]);  // again: moves to the front, not listed twice
    EXPECT_EQ(recent.paths(), (std::vector<std::string>{scenes[3], scenes[4], scenes[2]}));
  }
  RecentFiles again(list.string(), 3);
  EXPECT_EQ(again.paths(), (std::vector<std::string>{scenes[3], scenes[4], scenes[2]}));
  fs::remove(scenes[4]);
  EXPECT_EQ(again.existing(), (std::vector<std::string>{scenes[3], scenes[2]}));
  // Relative paths are kept absolute.
  const fs::path cwd = fs::current_path();
  fs::current_path(folder);
  again.add("scene0.json");
  fs::current_path(cwd);
  EXPECT_EQ(again.paths().front(), scenes[0]);
  // A list that is not persistent never writes its file.
  RecentFiles scripted((folder / "never" / "recent-files").string(), 3, false);
  scripted.add(scenes[1]);
  EXPECT_FALSE(fs::exists(folder / "never"));
}

TEST(ViewerFiles, OutputsGoBesideTheScene) {
  EXPECT_EQ(path_beside_scene("/work/out/vault.json", ".glb", "voussoir.glb"), "/work/out/vault.glb");
  EXPECT_EQ(path_beside_scene("vault.json", ".glb", "voussoir.glb"), "vault.glb");
  EXPECT_EQ(path_beside_scene("", ".glb", "voussoir.glb"), "voussoir.glb");
  EXPECT_EQ(scene_folder("/work/out/vault.json"), "/work/out");
  EXPECT_EQ(scene_folder("vault.json"), ".");
  EXPECT_EQ(scene_folder(""), ".");
}

TEST(ViewerFiles, CompasFilesGetTheirOwnProposals) {
  EXPECT_EQ(scene_path_for_compas("/work/out/form.json"), "/work/out/form.voussoir.json");
  EXPECT_EQ(compas_export_path("/work/out/form.json"), "/work/out/form.compas.json");
  EXPECT_EQ(compas_export_path("/work/out/form.voussoir.json"), "/work/out/form.compas.json");
  EXPECT_EQ(compas_export_path(""), "form.compas.json");
}

// A scene opened from a COMPAS file is never saved over it: the save throws
// and the file keeps its bytes; the same scene saves beside it.
TEST(ViewerFiles, SaveRefusesToReplaceACompasFile) {
  const fs::path folder = scratch("compas_save");
  const fs::path form = folder / "form.json";
  fs::copy_file(std::string(VOUSSOIR_SOURCE_DIR) + "/tests/data/compas/grid_solved.json", form);
  const std::string before = read_input_file(form.string());
  EditSession session;
  session.load(open_scene_file(form.string()).scene, form.string());
  session.toggle_support(5);
  try {
    session.save(form.string());
    FAIL() << "saved over a COMPAS file";
  } catch (const InputError& error) {
    EXPECT_EQ(error.source(), form.string());
    EXPECT_NE(error.fix().find("form.voussoir.json"), std::string::npos) << error.what();
  }
  EXPECT_EQ(read_input_file(form.string()), before);
  EXPECT_TRUE(session.dirty());
  EXPECT_EQ(session.path(), form.string());
  const std::string beside = scene_path_for_compas(form.string());
  session.save(beside);
  EXPECT_FALSE(session.dirty());
  EXPECT_EQ(scene_to_json_text(read_scene(beside)), scene_to_json_text(session.scene()));
  session.save(beside);  // a scene file is saved over as usual
}

// Export COMPAS asks before it replaces an existing file, not before a new one
// (a folder is no file to replace: the export itself reports it).
TEST(ViewerFiles, ExportAsksOnlyWhenItWouldReplaceAFile) {
  const fs::path folder = scratch("export_replaces");
  const fs::path form = folder / "form.compas.json";
  EXPECT_FALSE(export_replaces_file(form.string()));
  std::ofstream(form) << "{}";
  EXPECT_TRUE(export_replaces_file(form.string()));
  EXPECT_FALSE(export_replaces_file(folder.string()));
  EXPECT_FALSE(export_replaces_file((folder / "missing" / "form.json").string()));
}

TEST(DroppedFiles, SortedByKind) {
  const DroppedFiles files = sort_dropped_files({"/a/Target.OBJ", "/a/notes.txt", "/a/one.json", "/a/two.json", "/a/b.ply"});
  EXPECT_EQ(files.scene, "/a/one.json");
  EXPECT_EQ(files.target, "/a/Target.OBJ");
  EXPECT_EQ(files.ignored, (std::vector<std::string>{"/a/notes.txt", "/a/two.json", "/a/b.ply"}));
}

// A dropped mesh: a best-fit input keeps its block with the new target; any
// other scene becomes a new input over the mesh's plan box; both read back as
// a target the best-fit reads.
TEST(DroppedFiles, AMeshBecomesTheBestFitTarget) {
  const std::string mesh = example("bestfit/dome.obj");
  Scene input = read_scene(example("bestfit/bumps.json"));
  input.target_heights = Eigen::VectorXd::Ones(input.num_vertices());
  const Scene retargeted = scene_with_dropped_target(input, mesh);
  EXPECT_EQ(retargeted.extra["bestfit"]["target"], (nlohmann::json{{"mesh", fs::absolute(mesh).lexically_normal().string()}}));
  EXPECT_EQ(retargeted.extra["bestfit"]["domain"], input.extra["bestfit"]["domain"]);
  EXPECT_EQ(retargeted.target_heights.size(), 0);

  const Scene fresh = scene_with_dropped_target(read_scene(example("square_vault.json")), mesh);
  EXPECT_EQ(fresh.num_vertices(), 0);
  const nlohmann::json& block = fresh.extra["bestfit"];
  EXPECT_EQ(block["domain"]["rectangle"], (nlohmann::json{-1.0, -1.0, 1.0, 1.0}));  // dome.obj spans [-1, 1]^2
  EXPECT_DOUBLE_EQ(block["domain"]["spacing"].get<double>(), 2.0 / 15);
  EXPECT_EQ(block["supports"]["boundary"], "all");
  const TargetSpec target = read_target_spec(block, "dropped.json");
  ASSERT_TRUE(target.target);
  EXPECT_GT(target.surface.vertices.rows(), 0);

  EXPECT_THROW(scene_with_dropped_target(input, example("bestfit/missing.obj")), InputError);
}

float width_of(const std::string& text) { return 7.0f * float(text.size()); }  // a fixed-width font

TEST(PanelLayout, FieldsKeepTheirLabelsOnTheRow) {
  // A short label: the preferred width; a longer one: narrower; too long: the label above, the field the whole row.
  FieldPlacement place = place_field(300, 70, 4, 120, 70);
  EXPECT_FLOAT_EQ(place.field_width, 120);
  EXPECT_FALSE(place.label_above);
  place = place_field(300, 200, 4, 120, 70);
  EXPECT_FLOAT_EQ(place.field_width, 96);
  EXPECT_FALSE(place.label_above);
  EXPECT_LE(place.field_width + 4 + 200, 300);
  place = place_field(300, 250, 4, 120, 70);
  EXPECT_TRUE(place.label_above);
  EXPECT_FLOAT_EQ(place.field_width, 300);
}

TEST(PanelLayout, ElidedPathsFitAndKeepTheFileName) {
  const std::string path = "/home/designer/projects/vaults/examples/power/vault_hidden_vertices.json";
  EXPECT_EQ(elide_left(path, width_of(path), width_of), path);
  for (float room : {350.0f, 200.0f, 100.0f, 30.0f}) {
    const std::string shown = elide_left(path, room, width_of);
    EXPECT_LE(width_of(shown), room) << shown;
    EXPECT_EQ(shown.rfind("...", 0), 0u);
    EXPECT_EQ(path.substr(path.size() - (shown.size() - 3)), shown.substr(3)) << "a tail of the path";
    EXPECT_GT(width_of(shown) + 7.0f, room) << "the longest tail that fits";
  }
  // Never inside a UTF-8 character.
  const std::string accented = "/chantier/vo\xC3\xBBte.json";
  for (float room = 30; room < 140; room += 7) {
    const std::string shown = elide_left(accented, room, width_of);
    EXPECT_NE(static_cast<unsigned char>(shown[3]) & 0xC0, 0x80u) << shown;
  }
}

TEST(PanelLayout, ElidedMessagesKeepTheirHeadAndTail) {
  const std::string text = "could not open: /home/designer/projects/vaults/examples/power/vault.json: line 4";
  EXPECT_EQ(elide_middle(text, width_of(text), width_of), text);
  for (float room : {400.0f, 250.0f, 120.0f}) {
    const std::string shown = elide_middle(text, room, width_of);
    EXPECT_LE(width_of(shown), room) << shown;
    EXPECT_GT(width_of(shown) + 7.0f, room) << "the longest that fits";
    const size_t dots = shown.find("...");
    ASSERT_NE(dots, std::string::npos) << shown;
    EXPECT_EQ(text.substr(0, dots), shown.substr(0, dots)) << "the head";
    const std::string tail = shown.substr(dots + 3);
    EXPECT_EQ(text.substr(text.size() - tail.size()), tail) << "the tail";
    EXPECT_LE(std::abs(int(dots) - int(tail.size())), 1) << "as much of each";
  }
}

TEST(PanelLayout, FolderListingShowsFoldersThenMatchingFiles) {
  const fs::path folder = scratch("listing");
  fs::create_directories(folder / "zeta");
  fs::create_directories(folder / "alpha");
  fs::create_directories(folder / ".hidden");
  for (const char* name : {"b.json", "A.JSON", "c.glb", "notes.txt", ".secret.json"}) std::ofstream(folder / name) << "{}";
  const std::vector<FolderEntry> entries = list_folder(folder.string(), {".json"});
  std::vector<std::string> names;
  for (const FolderEntry& entry : entries) names.push_back(entry.name + (entry.folder ? "/" : ""));
  EXPECT_EQ(names, (std::vector<std::string>{"alpha/", "zeta/", "A.JSON", "b.json"}));
  EXPECT_EQ(entries[2].path, (folder / "A.JSON").string());
  EXPECT_TRUE(list_folder((folder / "missing").string(), {".json"}).empty());
}

}  // namespace
}  // namespace voussoir::viewer
