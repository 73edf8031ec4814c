#pragma once
// Two-sided Hausdorff distance between two triangle meshes, by dense sampling
// (the d_H figure of Panozzo et al. 2013 Table 1, there normalised by the
// target's bounding-box diagonal).
// Each triangle of one mesh is sampled on a regular barycentric lattice with
// k = ceil(longest edge / spacing) intervals per edge (corners, edge points
// and interior points included), and the exact point-to-triangle distance to
// the other mesh is taken for every sample (nearest triangle found through a
// uniform plan grid of triangle bounding boxes, searched ring by ring until
// the ring is farther than the best distance). The result is
//     max( max_{a in samples(A)} d(a, B), max_{b in samples(B)} d(b, A) ),
// which underestimates the true distance by at most the sample spacing.

#include <Eigen/Core>
#include <vector>

namespace voussoir {

struct TriangleMesh {
  Eigen::MatrixX3d vertices;
  Eigen::MatrixX3i triangles;
};

// Fan-triangulates polygons.
TriangleMesh triangle_mesh(const Eigen::MatrixX3d& vertices, const std::vector<std::vector<int>>& faces);

// spacing <= 0: 1/400 of the larger bounding-box diagonal.
double hausdorff_distance(const TriangleMesh& first, const TriangleMesh& second, double spacing = 0);

// Bounding-box diagonal of a mesh.
double bounding_box_diagonal(const TriangleMesh& mesh);

}  // namespace voussoir
