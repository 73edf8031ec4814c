#pragma once
// The anticlastic parts of a target on the plan mesh M: the triangles with
// K < -threshold, joined across M's edges into connected parts, each with its
// largest k_max / |k_min|. Panozzo et al. 2013 Sec. 4.1, heuristic 2, speaks
// of "anticlastic parts" and asks for "the transition between these regions
// and the rest of the surface [to] be smooth, to allow the force to flow
// until a supporting vertex is reached"; Fig. 5 is why a part needs the
// constraint at all: a cross turned wrongly there may have no arching
// family. A cross turned by d from the principal directions has an arching
// family of curvature k_min cos^2 d + k_max sin^2 d, at worst (d = 45
// degrees) (1 - R) / 2 of the best, R = k_max / |k_min|; so a part whose R
// stays small everywhere arches on any orientation of the cross.
// force_flow_constraints (option anticlastic_part_ratio) keeps or frees each
// part whole, so the field meets no hole in the constraints inside a part.

#include <vector>

#include "core/fields/curvature_directions.h"
#include "core/fields/mesh_edges.h"

namespace voussoir {

struct AnticlasticParts {
  std::vector<int> part_of_triangle;  // #T: the part's index, -1 where K >= -threshold
  struct Part {
    int triangles = 0;
    double largest_ratio = 0;  // largest k_max / |k_min| over its triangles
  };
  std::vector<Part> parts;  // in the order of their lowest triangle
};

// Inputs: M's edges (faces either side), the curvature of every triangle,
// and the threshold K must be below (>= 0). Output: the parts.
AnticlasticParts anticlastic_parts(const MeshEdges& edges, const CurvatureDirections& curvature, double threshold);

}  // namespace voussoir
