#pragma once
// Writing a scene's force diagram (`force_diagram`, Gamma*: Panozzo et al.
// 2013 Sec. 3, Panozzo Eq. 6) as a COMPAS 2 compas_tna 0.9 `ForceDiagram`, beside its
// form diagram (core/compas/compas_form_export.h), named as compas_tna's
// ForceDiagram.from_formdiagram names it (core/compas/compas_force_keys.h):
// one vertex per form face, keyed by the face (x, y = Voussoir's position
// turned by -90 degrees, as compas_tna's horizontal_nodal leaves it; z = 0),
// one face per unsupported form vertex, keyed by the vertex (its dual
// polygon, clockwise as compas_tna makes it), and on each force edge the
// attributes horizontal_nodal writes: _l (its length) and _a (its angle to
// the form edge in degrees). docs/compas.md.
// Chains of open edges get the unloaded face compas_tna's update_boundaries
// adds outside them, in the form file too, so the two files are a pair.

#include <string>

#include "core/compas/compas_form_export.h"
#include "core/scene.h"

namespace voussoir {

struct CompasForceExportSummary {
  int vertices = 0;        // force vertices (form faces beside a dual edge)
  int faces = 0;           // force faces (unsupported form vertices)
  int edges = 0;           // force edges (form edges with an unsupported end)
  int boundary_faces = 0;  // unloaded faces added to the form outside chains of open edges
  double max_angle_deg = 0;  // largest angle between a form edge and its dual (Voussoir's orientation)
};

struct CompasFormAndForceTexts {
  std::string form, force;
};

// Throws InputError naming `source` and the element when the scene has no
// force_diagram (run `voussoir horizontal` first), when its force_diagram is
// not the dual of the scene's form diagram (the scene changed since), and for
// everything compas_text_from_scene refuses.
CompasFormAndForceTexts compas_texts_with_force(const Scene& scene, const std::string& source,
                                                CompasExportSummary* form_summary = nullptr,
                                                CompasForceExportSummary* force_summary = nullptr);

// compas_texts_with_force (errors name `source`, the scene's file), then both
// files written atomically (neither is written when the conversion fails or a
// number is not finite).
void write_compas_form_and_force(const Scene& scene, const std::string& source, const std::string& form_path,
                                 const std::string& force_path,
                                 CompasExportSummary* form_summary = nullptr,
                                 CompasForceExportSummary* force_summary = nullptr);

}  // namespace voussoir
