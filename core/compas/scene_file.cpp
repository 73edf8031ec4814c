#include "core/compas/scene_file.h"

#include <filesystem>

#include "core/scene_io.h"

namespace voussoir {

bool is_compas_document(const nlohmann::json& root) { return root.is_object() && root.contains("dtype"); }

bool is_compas_file(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) return false;
  try {
    return is_compas_document(parse_json_text(read_input_file(path), path));
  } catch (const std::exception&) {
    return false;
  }
}

OpenedSceneFile open_scene_file(const std::string& path) {
  const nlohmann::json root = parse_json_text(read_input_file(path), path);
  OpenedSceneFile opened;
  opened.from_compas = is_compas_document(root);
  opened.scene = opened.from_compas ? scene_from_compas_json(root, path, &opened.compas) : scene_from_json(root, path);
  return opened;
}

}  // namespace voussoir
