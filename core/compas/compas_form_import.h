#pragma once
// Reading a COMPAS 2 form diagram, as compas.json_dump writes a compas_tna 0.9
// `FormDiagram` (or a plain `compas.datastructures/Mesh`), into a scene.
//
// compas_tna's vertical solvers solve C_i^T Q C z = pz at the free vertices,
// which is the scene's sum_j q_ij (z_i - z_j) = F_i (Panozzo et al. 2013
// Panozzo Eq. 4) with F = pz: pz > 0 is a downward load in both (compas_tna adds its
// self-weight to pz with a positive sign). The mapping (docs/compas.md):
//   vertex keys, ascending    -> vertex indices 0..#V-1 (keys may have gaps)
//   x, y, z                   -> vertices
//   is_support                -> supports
//   pz                        -> loads (the fixed loads: compas_tna adds
//                                its self-weight to them at every solve)
//   t                         -> thickness (when a vertex gives it; the
//                                others take COMPAS's default 1)
//   faces, _is_loaded true    -> faces (in ascending key order)
//   face sides, _is_edge true -> edges (each once, (min, max), in face order)
//   q                         -> force_densities
// Faces with _is_loaded false (boundary and opening faces) and faces that
// walk a vertex twice (COMPAS's face around a tree of lines, e.g. an arch)
// carry no load and stay out of `faces`; they, the keys and every other
// attribute go to scene.compas, so core/compas/compas_form_export.h writes
// the diagram back. Attributes missing from a vertex, edge or face take
// compas_tna's FormDiagram defaults, as COMPAS itself does on loading.

#include <nlohmann/json.hpp>
#include <string>

#include "core/scene.h"

namespace simdjson::dom {
class element;
}

namespace voussoir {

struct CompasImportSummary {
  int vertices = 0;
  int faces = 0;        // loaded faces, the scene's faces
  int other_faces = 0;  // faces kept in scene.compas only
  int edges = 0;        // face sides with _is_edge true
  int non_edges = 0;    // face sides with _is_edge false
  int supports = 0;
  // The faces ran clockwise in plan (negative total signed area) and were
  // reversed, the faces kept in scene.compas too.
  bool reversed = false;
};

// root: a parsed COMPAS JSON document. Throws InputError naming `source`,
// the element (`data.vertex.12.pz`, `data.edgedata.(3, 4).q`) and the fix
// for a file of another type or COMPAS version, a face naming a missing
// vertex, an attribute of the wrong type, a negative q (tension), a
// coordinate beyond +-1e60.
Scene scene_from_compas_json(const nlohmann::json& root, const std::string& source,
                             CompasImportSummary* summary = nullptr);

// The same conversion of a document simdjson parsed.
Scene scene_from_compas_simdjson(const simdjson::dom::element& root, const std::string& source,
                                 CompasImportSummary* summary = nullptr);

// The same conversion of JSON `text`, parsed by simdjson (nlohmann when
// simdjson refuses the text, so that a syntax error is named with its place).
Scene parse_compas_form_diagram(const std::string& text, const std::string& source,
                                CompasImportSummary* summary = nullptr);

// Reads the file at `path` (read_input_file, parse_compas_form_diagram).
Scene read_compas_form_diagram(const std::string& path, CompasImportSummary* summary = nullptr);

}  // namespace voussoir
