#include "core/compas/scene_file.h"

#include <filesystem>

#include "core/scene_io.h"
#include "core/scene_simdjson.h"
#include "core/simdjson_view.h"

namespace voussoir {
namespace {

template <class Json>
bool has_dtype(const Json& root) {
  return root.is_object() && root.contains("dtype");
}

}  // namespace

bool is_compas_document(const nlohmann::json& root) { return has_dtype(root); }

bool is_compas_file(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) return false;
  try {
    const std::string text = read_input_file(path);
    simdjson::dom::parser parser;
    simdjson::dom::element root;
    if (parser.parse(text).get(root) == simdjson::SUCCESS) return has_dtype(scene_reading::SimdValue(root));
    return is_compas_document(parse_json_text(text, path));
  } catch (const std::exception&) {
    return false;
  }
}

OpenedSceneFile open_scene_file(const std::string& path) {
  const std::string text = read_input_file(path);
  OpenedSceneFile opened;
  simdjson::dom::parser parser;
  simdjson::dom::element root;
  if (parser.parse(text).get(root) == simdjson::SUCCESS) {
    opened.from_compas = has_dtype(scene_reading::SimdValue(root));
    opened.scene = opened.from_compas ? scene_from_compas_simdjson(root, path, &opened.compas)
                                      : scene_reading::scene_from_simdjson_document(root, path);
    return opened;
  }
  // Text simdjson refuses: nlohmann names the place of a syntax error, and
  // reads what only it accepts (an integer literal beyond 64 bits).
  const nlohmann::json document = parse_json_text(text, path);
  opened.from_compas = is_compas_document(document);
  opened.scene = opened.from_compas ? scene_from_compas_json(document, path, &opened.compas)
                                    : scene_from_json(document, path);
  return opened;
}

}  // namespace voussoir
