#pragma once
// Reading a COMPAS 2 compas_tna 0.9 `ForceDiagram` (as compas.json_dump writes
// it) into the scene's `force_diagram` (Gamma*: Panozzo et al. 2013 Sec. 3,
// Panozzo Eq. 6; core/bestfit/force_diagram.h), for the scene import-compas made from
// its form diagram. compas_tna keys each force vertex by its form face and
// pairs the form edge (u, v) with the force edge between the faces left and
// right of u -> v (core/compas/compas_force_keys.h): Voussoir's dual of form
// face f is the force vertex keyed scene.compas.face_keys[f], of a chain of
// open edges the one keyed by the unloaded face outside it; positions are
// turned by +90 degrees (compas_tna leaves its force diagram turned by -90).
// Faces of the form that are beside no edge of Gamma (no force vertex in
// compas_tna) keep their barycentre, turned (Panozzo Sec. 5.1's start).

#include <nlohmann/json.hpp>
#include <string>

#include "core/scene.h"

namespace voussoir {

struct CompasForceImportSummary {
  int vertices = 0;          // force vertices read
  int edges = 0;             // force edges, one per edge of Gamma
  double max_angle_deg = 0;  // largest angle between a form edge and its dual (0 = parallel)
};

// scene: what scene_from_compas_json made of the form file (its `compas`
// record names the form's keys). Throws InputError naming `source` and the
// element for a file of another type, a force vertex or edge that is the
// dual of nothing in the form (`data.vertex.7`, `data.face.4`), a form edge
// whose dual is missing, a chain of open edges with no face outside it
// (run compas_tna's update_boundaries before from_formdiagram), a coordinate
// that is not finite or beyond +-1e60.
ForceDiagram force_diagram_from_compas_json(const Scene& scene, const nlohmann::json& root, const std::string& source,
                                            CompasForceImportSummary* summary = nullptr);

// The same conversion of JSON `text`, parsed by simdjson (nlohmann when
// simdjson refuses the text, so that a syntax error is named with its place),
// as parse_compas_form_diagram reads the form.
ForceDiagram parse_compas_force_diagram(const Scene& scene, const std::string& text, const std::string& source,
                                        CompasForceImportSummary* summary = nullptr);

// Reads the file at `path` (read_input_file, parse_compas_force_diagram).
ForceDiagram read_compas_force_diagram(const Scene& scene, const std::string& path,
                                       CompasForceImportSummary* summary = nullptr);

}  // namespace voussoir
