#pragma once
// The default attributes of a compas_tna 0.9 FormDiagram (its constructor's
// values). COMPAS applies them over a file's own defaults when it loads a
// FormDiagram (or makes one from a Mesh), so Voussoir reads and writes with
// these values too. Internal to core/compas/.

#include <nlohmann/json.hpp>

namespace voussoir::compas_files {

inline const nlohmann::ordered_json& tna_default_vertex_attributes() {
  static const nlohmann::ordered_json defaults = {
      {"x", 0.0},  {"y", 0.0},  {"z", 0.0},  {"px", 0.0},           {"py", 0.0},        {"pz", 0.0},
      {"t", 1.0},  {"is_support", false},   {"is_fixed", false}, {"_rx", 0.0},        {"_ry", 0.0},
      {"_rz", 0.0}};
  return defaults;
}

inline const nlohmann::ordered_json& tna_default_edge_attributes() {
  static const nlohmann::ordered_json defaults = {
      {"q", 1.0},   {"lmin", 0.0}, {"lmax", 1e7}, {"hmin", 0.0},        {"hmax", 1e7},         {"_h", 0.0},
      {"_f", 0.0},  {"_l", 0.0},   {"_a", 0.0},   {"_is_edge", true},   {"_is_tension", false}};
  return defaults;
}

inline const nlohmann::ordered_json& tna_default_face_attributes() {
  static const nlohmann::ordered_json defaults = {{"_is_loaded", true}};
  return defaults;
}

// compas_tna's defaults over a file's own (as COMPAS has them after loading):
// the file's other default attributes are kept. Json: nlohmann::json or
// nlohmann::ordered_json.
template <class Json>
Json with_tna_defaults(const nlohmann::ordered_json& tna, const nlohmann::json& file) {
  Json defaults = Json(tna);
  for (auto it = file.begin(); it != file.end(); ++it)
    if (!defaults.contains(it.key())) defaults[it.key()] = Json(it.value());
  return defaults;
}

// The mapped attributes' defaults, as the reader needs them.
constexpr double kDefaultForceDensity = 1.0;
constexpr double kDefaultLoad = 0.0;
constexpr double kDefaultThickness = 1.0;

// The type names Voussoir writes and accepts.
constexpr const char* kFormDiagramType = "compas_tna.diagrams/FormDiagram";
constexpr const char* kMeshType = "compas.datastructures/Mesh";
constexpr const char* kForceDiagramType = "compas_tna.diagrams/ForceDiagram";

}  // namespace voussoir::compas_files
