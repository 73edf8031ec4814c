#pragma once
// The power diagram of a weighted plan triangulation and its Hodge stars, as
// the viewer needs them to draw the form and force diagrams and to edit
// weights live (Liu et al. 2013, Sec. 3.1-3.4, Eq. 3-5). GL-free.
//
// It works on the scene's own faces (polygons) and edge order, which the
// triangle-only core/power/hodge_star.h does not, and uses that header's
// weighted_circumcenters of polygons. It keeps the given triangulation (no edge
// flips, no hidden vertices), so it is exact while the triangulation stays
// regular and reports the edges where it does not.

#include <Eigen/Core>
#include <vector>

#include "core/power/hodge_star.h"

namespace voussoir::viewer {

// For every edge a->b (row of `edges`), the face that has a->b in its CCW
// boundary (left of the edge) and the face that has b->a (right); -1 for none.
//   faces: polygons, CCW in plan; edges: #E by 2
//   returns #E by 2 (left face, right face)
Eigen::MatrixX2i edge_adjacent_faces(const std::vector<std::vector<int>>& faces, const Eigen::MatrixX2i& edges);

// The weighted circumcentre of each face is core/power/hodge_star.h's
// weighted_circumcenters on polygons.

// Signed Hodge star of every edge (Liu Eq. 4, core/power/hodge_star.h's
// signed_dual_ratio on the scene's own edges and faces); positive on a
// regular triangulation (= the edge's force density), negative where the
// triangulation is not regular. NaN on edges with fewer than two faces.
Eigen::VectorXd hodge_stars(const Eigen::MatrixX2d& plan, const Eigen::MatrixX2i& edges,
                            const Eigen::MatrixX2i& edge_faces, const Eigen::MatrixX2d& circumcenters);

// (x, y) -> (-y, x): the power diagram rotated by +90 degrees is the
// reciprocal (force) diagram.
Eigen::MatrixX2d rotate_plus_90(const Eigen::MatrixX2d& points);

}  // namespace voussoir::viewer
