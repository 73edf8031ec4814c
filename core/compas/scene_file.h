#pragma once
// Opening a file that is either a Voussoir scene (docs/scene-format.md) or a
// COMPAS 2 FormDiagram (docs/compas.md), told apart by content: compas.json_dump
// writes a top-level "dtype" ("compas_tna.diagrams/FormDiagram"), a scene has
// none. A COMPAS file is converted by compas_form_import.h's reader (the
// conversion `import-compas` uses, on simdjson's document), so its loads are
// compas_tna's pz as the F of Panozzo et al. 2013 Eq. 4. The viewer opens
// every file through this.

#include <nlohmann/json.hpp>
#include <string>

#include "core/compas/compas_form_import.h"
#include "core/scene.h"

namespace voussoir {

// True for a JSON object with a "dtype" field: what COMPAS writes (any dtype,
// so that a ForceDiagram or a COMPAS 1 file gets import's explanation).
bool is_compas_document(const nlohmann::json& root);

// True when `path` is a readable JSON file that is_compas_document; false for
// a missing or unreadable file, text that is not JSON, or a scene.
bool is_compas_file(const std::string& path);

struct OpenedSceneFile {
  Scene scene;
  bool from_compas = false;     // the file was a COMPAS document, converted
  CompasImportSummary compas;   // the conversion's counts (from_compas only)
};

// Reads `path` once and parses it once, with simdjson (nlohmann for the text
// simdjson refuses, as parse_scene): a COMPAS document through the reader of
// compas_form_import.h, anything else as a scene. Throws InputError naming
// the file and the element as read_scene and read_compas_form_diagram do.
OpenedSceneFile open_scene_file(const std::string& path);

}  // namespace voussoir
