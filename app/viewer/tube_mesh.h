#pragma once
// Line segments as tube meshes (GL-free), so that networks exported to glTF
// show in Blender and three.js, which draw LINES one pixel wide or not at
// all. Each segment becomes an open prism of `sides` quads around its axis,
// each point a small octahedron, each plan circle a flat ring.

#include <glm/glm.hpp>
#include <vector>

namespace voussoir::viewer {

struct TubeMesh {
  std::vector<glm::vec3> positions;   // #S sides x 2 per segment (6 per point for markers)
  std::vector<glm::vec3> normals;     // unit, away from the axis (from the centre for markers)
  std::vector<unsigned> indices;      // triangles, 3 per entry
  std::vector<int> source;            // per position: the segment or point it belongs to
};

// Segment k from points[2k] to points[2k + 1] with radius radii[k] (> 0);
// segments of zero length are left out.
TubeMesh tube_mesh(const std::vector<glm::vec3>& points, const std::vector<float>& radii, int sides = 6);

// An octahedron of radius radii[k] at every centres[k].
TubeMesh marker_mesh(const std::vector<glm::vec3>& centres, const std::vector<float>& radii);

// Circle k of radius radii[k] around centres[k] in its horizontal plane as a
// flat ring from radii[k] - width to radii[k] + width (normals +z), with
// `segments` quads; circles of radius <= 0 are left out.
TubeMesh ring_mesh(const std::vector<glm::vec3>& centres, const std::vector<float>& radii, float width,
                   int segments = 32);

}  // namespace voussoir::viewer
