#pragma once
// How compas_tna 0.9 names a force diagram: ForceDiagram.from_formdiagram
// (FormDiagram.dual_diagram) keys each force vertex by its form face and each
// force face by its free form vertex, and ForceDiagram.uv_index pairs the form
// edge (u, v) with the force edge (halfedge[u][v], halfedge[v][u]): the face
// left of u -> v to the face on its right. Voussoir's Gamma* (Panozzo et al.
// 2013 Sec. 3, Panozzo Eq. 6; core/bestfit/force_diagram.h) has that orientation, one
// vertex per face and one per chain of open edges, which in compas_tna is the
// unloaded face update_boundaries adds outside the chain. Internal to
// core/compas/.

#include <Eigen/Core>
#include <vector>

#include "core/bestfit/force_diagram.h"
#include "core/scene.h"

namespace voussoir::compas_files {

// compas_tna's force diagram lies rotated by -90 degrees from Voussoir's (its
// horizontal_nodal turns it back clockwise after making the pairs parallel).
inline Eigen::RowVector2d compas_force_xy(const Eigen::RowVector2d& voussoir) { return {voussoir(1), -voussoir(0)}; }
inline Eigen::RowVector2d voussoir_dual_xy(double x, double y) { return {-y, x}; }

// The form's face keys of Gamma*'s vertices, #D (record: scene.compas, which
// must fit the scene): face f -> record.face_keys[f]; chain c -> the key of the
// record's other face that has the chain's edges as sides, or -1 if none.
std::vector<long long> dual_vertex_face_keys(const Scene& scene, const CompasDiagramRecord& record,
                                             const ForceDiagramTopology& topology);

// The vertex walk of the face outside chain c, opposite to the scene's faces
// (as update_boundaries adds it: from one supported end to the other, or
// around a loop from its support, if any). Scene vertex indices.
std::vector<int> chain_outer_walk(const Scene& scene, const ForceDiagramTopology& topology, int chain);

// The topology of the scene's form diagram (its faces, edges, supports).
ForceDiagramTopology scene_force_topology(const Scene& scene);

}  // namespace voussoir::compas_files
