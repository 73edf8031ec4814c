#pragma once
// Writing a scene as a COMPAS 2 form diagram: the JSON compas.json_dump
// writes for a compas_tna 0.9 `FormDiagram`, which compas.json_load reads
// back. The inverse of core/compas/compas_form_import.h (docs/compas.md):
//   vertices -> x, y, z; supports -> is_support; loads - self_weight_loads
//   (the fixed loads) -> pz (pz > 0 is downward, as compas_tna's vertical
//   solvers read it: Panozzo et al. 2013 Eq. 4 with F = pz; they add the
//   self-weight of t themselves); thickness -> t; faces -> faces with
//   _is_loaded true; every face side
//   -> an edge, _is_edge true with q = its force density when it is a scene
//   edge, false otherwise.
// A COMPAS mesh stores edges only as face sides: scene edges on no face that
// form trees (an arch, a tie) get the face COMPAS itself builds around a tree
// of lines (walking each edge both ways, like compas_tna's create_arch).
// When scene.compas still fits the scene (one key per vertex and face), the
// file's keys, its unloaded faces and its other attributes are written back;
// otherwise keys are the indices and the record is left out.

#include <string>

#include "core/scene.h"

namespace voussoir {

struct CompasExportSummary {
  int vertices = 0;
  int faces = 0;        // loaded faces (the scene's)
  int other_faces = 0;  // faces with _is_loaded false and tree faces
  int tree_faces = 0;   // faces made around scene edges on no face
  int edges = 0;        // sides with _is_edge true
  int non_edges = 0;    // sides with _is_edge false
  // scene.compas was used (keys, unloaded faces, attributes kept); false when
  // there was none or it no longer fits the scene.
  bool kept_record = false;
};

// scene.compas applies: it names every vertex and face once (as import-compas
// wrote it), so its keys, unloaded faces and attributes are written back.
bool compas_record_fits(const Scene& scene);

// Throws InputError naming `source` and the element when the scene is no
// COMPAS mesh: scene edges on no face that close a loop, or two faces that
// walk the same side in the same direction (faces not consistently oriented).
// Returns the JSON text (vertices, faces and edges in ascending key order,
// as COMPAS writes them).
std::string compas_text_from_scene(const Scene& scene, const std::string& source,
                                   CompasExportSummary* summary = nullptr);

// compas_text_from_scene, then the file written atomically (nothing is
// written when the conversion fails or a number is not finite).
void write_compas_form_diagram(const Scene& scene, const std::string& path, CompasExportSummary* summary = nullptr);

}  // namespace voussoir
