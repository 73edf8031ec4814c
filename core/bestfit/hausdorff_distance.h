#pragma once
// Two-sided Hausdorff distance between two triangle meshes, by dense sampling
// (the d_H figure of Panozzo et al. 2013 Table 1, there normalised by the
// target's bounding-box diagonal).
// Each triangle of one mesh is sampled on a regular barycentric lattice with
// k = ceil(longest edge / spacing) intervals per edge (corners, edge points
// and interior points included), and the exact point-to-triangle distance to
// the other mesh is taken for every sample (nearest triangle found through a
// hierarchy of 3D triangle bounding boxes, so a query costs O(log #T) also
// for a surface far from the other, e.g. the state a failed fit reached).
// The result is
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

// What a measurement cost: sample points, and point-to-triangle distances taken.
struct HausdorffWork {
  long samples = 0;
  long triangle_tests = 0;
};

// Where the distance is: the farthest sample, and on which mesh it lies (to
// find what limits a fit, e.g. a support or an open edge).
struct HausdorffWorst {
  Eigen::Vector3d sample = Eigen::Vector3d::Zero();
  bool on_first = true;  // the sample lies on `first` (else on `second`)
};

// spacing <= 0: 1/divisions of the larger bounding-box diagonal. work
// (optional) adds what it cost; worst (optional) gets the farthest sample
// (left as it was when the distance is 0 or a mesh is empty: no sample is farthest).
double hausdorff_distance(const TriangleMesh& first, const TriangleMesh& second, double spacing = 0,
                          HausdorffWork* work = nullptr, int divisions = 400, HausdorffWorst* worst = nullptr);

// Bounding-box diagonal of a mesh.
double bounding_box_diagonal(const TriangleMesh& mesh);

}  // namespace voussoir
