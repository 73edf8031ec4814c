#include "app/viewer/viewer_files.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>

#include "core/scene_io.h"

namespace voussoir::viewer {
namespace fs = std::filesystem;

std::string viewer_state_directory() {
  const char* state = std::getenv("XDG_STATE_HOME");
  if (state && *state) return (fs::path(state) / "voussoir").string();
  const char* home = std::getenv("HOME");
  if (home && *home) return (fs::path(home) / ".local" / "state" / "voussoir").string();
  return "/tmp/voussoir-state";
}

std::string absolute_path(const std::string& path) {
  if (path.empty()) return path;
  std::error_code error;
  const fs::path absolute = fs::absolute(fs::path(path), error);
  return (error ? fs::path(path) : absolute).lexically_normal().string();
}

std::string recovery_file_name(const std::string& scene_path) {
  const std::string absolute = absolute_path(scene_path);
  std::uint64_t hash = 14695981039346656037ull;  // FNV-1a, 64 bits
  for (unsigned char c : absolute) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  char digits[17];
  std::snprintf(digits, sizeof digits, "%016llx", static_cast<unsigned long long>(hash));
  std::string stem = fs::path(absolute).stem().string();
  if (stem.empty()) stem = "scene";
  return stem + "-" + digits + ".json";
}

RecoveryStore::RecoveryStore(std::string directory, std::string file)
    : directory_(directory.empty() ? (fs::path(viewer_state_directory()) / "recovery").string() : std::move(directory)),
      file_(std::move(file)) {}

std::string RecoveryStore::path_for(const std::string& scene_path) const {
  return file_.empty() ? (fs::path(directory_) / recovery_file_name(scene_path)).string() : file_;
}

namespace {
std::string local_time_text(fs::file_time_type time) {
  // file_clock -> system_clock by the offset of "now" on both (C++17 has no clock_cast).
  const auto system = std::chrono::time_point_cast<std::chrono::system_clock::duration>(
      time - fs::file_time_type::clock::now() + std::chrono::system_clock::now());
  const std::time_t seconds = std::chrono::system_clock::to_time_t(system);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S", std::localtime(&seconds));
  return text;
}
}  // namespace

RecoveryOffer RecoveryStore::find(const std::string& scene_path) const {
  RecoveryOffer offer;
  if (scene_path.empty()) return offer;
  const std::string path = path_for(scene_path);
  std::error_code error;
  if (!fs::is_regular_file(path, error)) return offer;
  const fs::file_time_type written = fs::last_write_time(path, error);
  if (error) return offer;
  offer.found = true;
  offer.path = path;
  offer.written_at = local_time_text(written);
  const fs::file_time_type scene_written = fs::last_write_time(scene_path, error);
  offer.scene_newer = !error && scene_written > written;
  return offer;
}

bool RecoveryStore::remove(const std::string& scene_path) const {
  if (scene_path.empty()) return false;
  std::error_code error;
  return fs::remove(path_for(scene_path), error);
}

RecentFiles::RecentFiles(std::string file, size_t capacity, bool persistent)
    : file_(file.empty() ? (fs::path(viewer_state_directory()) / "recent-files").string() : std::move(file)),
      capacity_(capacity),
      persistent_(persistent) {
  std::ifstream in(file_);
  std::string line;
  while (paths_.size() < capacity_ && std::getline(in, line))
    if (!line.empty()) paths_.push_back(line);
}

void RecentFiles::add(const std::string& path) {
  const std::string absolute = absolute_path(path);
  if (absolute.empty()) return;
  std::vector<std::string> paths{absolute};
  for (const std::string& other : paths_)
    if (other != absolute && paths.size() < capacity_) paths.push_back(other);
  paths_ = std::move(paths);
  if (!persistent_) return;
  std::string text;
  for (const std::string& p : paths_) text += p + "\n";
  try {
    fs::create_directories(fs::path(file_).parent_path());
    write_file_atomically(file_, text);
  } catch (const std::exception&) {
    // The list is a convenience: a read-only state folder must not stop the viewer.
  }
}

std::vector<std::string> RecentFiles::existing() const {
  std::vector<std::string> out;
  std::error_code error;
  for (const std::string& p : paths_)
    if (fs::is_regular_file(p, error)) out.push_back(p);
  return out;
}

std::string path_beside_scene(const std::string& scene_path, const std::string& suffix, const std::string& fallback) {
  if (scene_path.empty()) return fallback;
  const fs::path scene(scene_path);
  return (scene.parent_path() / (scene.stem().string() + suffix)).string();
}

std::string scene_path_for_compas(const std::string& compas_path) {
  return path_beside_scene(compas_path, ".voussoir.json", "scene.voussoir.json");
}

bool export_replaces_file(const std::string& path) {
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  return !error && fs::exists(status) && !fs::is_directory(status);
}

std::string compas_export_path(const std::string& scene_path) {
  if (scene_path.empty()) return "form.compas.json";
  const fs::path scene(scene_path);
  fs::path stem = scene.stem();
  if (stem.extension() == ".voussoir") stem = stem.stem();
  return (scene.parent_path() / (stem.string() + ".compas.json")).string();
}

std::string scene_folder(const std::string& scene_path) {
  const fs::path folder = fs::path(scene_path).parent_path();
  return scene_path.empty() || folder.empty() ? std::string(".") : folder.string();
}

}  // namespace voussoir::viewer
