#pragma once
// What the mouse points at in each view (GL-free), for linked hovering and
// the edits: an element of the form diagram (vertex, edge, face) named by
// its index, so every view can highlight its counterpart (view_builder.h).

#include <glm/glm.hpp>

#include "app/viewer/scene_geometry.h"
#include "app/viewer/view_builder.h"

namespace voussoir::viewer {

// Form view: the vertex nearest to `world` within `tolerance` (world units),
// else the edge within 0.6 tolerance, else the face containing `world`.
Hover pick_form(const SceneGeometry& geometry, glm::dvec2 world, double tolerance);

// Force view: dual vertices (-> faces), then dual edges (-> edges).
Hover pick_force(const SceneGeometry& geometry, glm::dvec2 world, double tolerance);

// The power circle whose ring or centre is within `tolerance` of `world`
// (nearest ring first); -1 when none.
int pick_power_circle(const SceneGeometry& geometry, glm::dvec2 world, double tolerance);

// 3D view, in screen space. view_projection: world -> clip (OpenGL
// conventions); width, height: viewport pixels; pixel: cursor, origin at the
// viewport's top-left, y down. The front-most surface triangle under the
// cursor decides what is visible: a vertex within vertex_pixels or an edge
// within edge_pixels of the cursor is picked only if it is not behind that
// triangle; otherwise the triangle's face. None when nothing is near.
Hover pick_surface(const SceneGeometry& geometry, const glm::dmat4& view_projection, int width, int height,
                   glm::dvec2 pixel, double vertex_pixels = 8.0, double edge_pixels = 5.0);

// Blocks view (Panozzo Sec. 6 assemblies), in screen space as pick_surface:
// the block whose surface the ray through `pixel` meets first, each block
// where `placements` puts it (#B, block_placements; empty: at rest).
// -1 when the ray meets no block.
int pick_block(const BlockGeometry& blocks, const std::vector<Eigen::Affine3d>& placements,
               const glm::dmat4& view_projection, int width, int height, glm::dvec2 pixel);

}  // namespace voussoir::viewer
