#include "app/viewer/dropped_files.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "core/bestfit/bestfit_spec.h"

namespace voussoir::viewer {

DroppedFiles sort_dropped_files(const std::vector<std::string>& paths) {
  DroppedFiles sorted;
  for (const std::string& path : paths) {
    std::string extension = std::filesystem::path(path).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    const bool scene = extension == ".json";
    const bool target = extension == ".obj" || extension == ".ply" || extension == ".off";
    if (scene && sorted.scene.empty()) sorted.scene = path;
    else if (target && sorted.target.empty()) sorted.target = path;
    else sorted.ignored.push_back(path);
  }
  return sorted;
}

Scene scene_with_dropped_target(const Scene& scene, const std::string& mesh_path) {
  const bool bestfit_input = scene.extra.contains("bestfit") && scene.extra["bestfit"].is_object();
  nlohmann::json block = bestfit_block_with_mesh_target(scene, mesh_path);
  Scene result = bestfit_input ? scene : Scene();
  result.extra["bestfit"] = std::move(block);
  result.extra.erase("target_heights");
  return result;
}

}  // namespace voussoir::viewer
