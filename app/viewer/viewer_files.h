#pragma once
// The viewer's own files and the paths it proposes (GL-free):
//   - the state folder: $XDG_STATE_HOME/voussoir, else ~/.local/state/voussoir;
//   - one recovery file per scene (autosave of unsaved changes), named from
//     the scene's stem and a hash of its absolute path, so that reopening that
//     scene finds it again and other scenes never see it;
//   - the recent-files list (most recent first);
//   - default output paths beside the scene rather than in the working folder.

#include <string>
#include <vector>

#include "core/scene.h"

namespace voussoir::viewer {

// $XDG_STATE_HOME/voussoir, else $HOME/.local/state/voussoir, else /tmp/voussoir-state.
std::string viewer_state_directory();

// The absolute, lexically normal form of `path` (relative to the working folder).
std::string absolute_path(const std::string& path);

// "<stem>-<16 hex digits of FNV-1a of the absolute path>.json"; the same scene
// reached through another relative path gets the same name.
std::string recovery_file_name(const std::string& scene_path);

// What a start of the viewer on a scene finds in the recovery folder.
struct RecoveryOffer {
  bool found = false;
  std::string path;                  // the recovery file
  std::string written_at;            // its local modification time, "2024-05-01 14:03"
  bool scene_newer = false;          // the scene file was written after it (changed elsewhere)
};

// Per-scene recovery files in one folder, or one given file for whatever scene
// is open (`voussoir view --recovery FILE`). EditSession::autosave writes them.
class RecoveryStore {
 public:
  // directory empty: viewer_state_directory()/recovery.
  explicit RecoveryStore(std::string directory = {}, std::string file = {});
  const std::string& directory() const { return directory_; }
  std::string path_for(const std::string& scene_path) const;
  RecoveryOffer find(const std::string& scene_path) const;
  // Removes the scene's recovery file; true when there was one.
  bool remove(const std::string& scene_path) const;

 private:
  std::string directory_;
  std::string file_;
};

// Recently opened or saved scenes, most recent first, kept in a text file (one
// absolute path a line), at most `capacity` of them.
class RecentFiles {
 public:
  // file empty: viewer_state_directory()/recent-files; not persistent: read, never written.
  explicit RecentFiles(std::string file = {}, size_t capacity = 10, bool persistent = true);
  // Moves `path` (made absolute) to the front and rewrites the file atomically;
  // a file that cannot be written keeps the list in memory only.
  void add(const std::string& path);
  // The listed paths that still exist.
  std::vector<std::string> existing() const;
  const std::vector<std::string>& paths() const { return paths_; }

 private:
  std::string file_;
  size_t capacity_;
  bool persistent_;
  std::vector<std::string> paths_;
};

// FOLDER/STEM<suffix> for a scene FOLDER/STEM.json (e.g. suffix ".glb"); without a
// scene, `fallback` in the working folder.
std::string path_beside_scene(const std::string& scene_path, const std::string& suffix, const std::string& fallback);

// Where a scene opened from the COMPAS file FOLDER/STEM.json is saved:
// FOLDER/STEM.voussoir.json.
std::string scene_path_for_compas(const std::string& compas_path);

// Where Export COMPAS writes by default: FOLDER/STEM.compas.json beside the
// scene FOLDER/STEM.json or FOLDER/STEM.voussoir.json; without a scene,
// form.compas.json in the working folder.
std::string compas_export_path(const std::string& scene_path);

// An export to `path` would replace a file that exists (asked first).
bool export_replaces_file(const std::string& path);

// The folder of the scene ("." without one): where screenshots go unless told.
std::string scene_folder(const std::string& scene_path);

}  // namespace voussoir::viewer
