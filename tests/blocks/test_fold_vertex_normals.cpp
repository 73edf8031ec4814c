#include "core/blocks/fold_vertex_normals.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "core/blocks/block_pattern.h"
#include "core/blocks/block_validation.h"
#include "core/blocks/extrude_blocks.h"
#include "core/blocks/quad_surface_mesh.h"

namespace voussoir {
namespace {

const double kDegree = M_PI / 180;

TEST(SmallestConeAxis, ThreeDirectionsAroundZGiveZ) {
  std::vector<Eigen::Vector3d> directions;
  for (int k = 0; k < 3; ++k) {
    const double around = 2 * M_PI * k / 3;
    directions.emplace_back(std::sin(50 * kDegree) * std::cos(around), std::sin(50 * kDegree) * std::sin(around),
                            std::cos(50 * kDegree));
  }
  double worst = 0;
  const Eigen::Vector3d axis = smallest_cone_axis(directions, directions[0], worst);
  EXPECT_NEAR((axis - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(worst, std::cos(50 * kDegree), 1e-12);
}

// A strip folded along the y axis: a large flat quad (x in [-10, 0], z = 0)
// and a small one turned down by 100 degrees about the fold, two quads wide
// in y. At the fold the area-weighted normal is about 95 degrees off the
// small quad's normal, so the extrados dips below it at any thickness.
struct Fold {
  Eigen::MatrixX3d points;
  std::vector<std::vector<int>> faces;
};

Fold folded_strip(double fold_degrees) {
  const Eigen::Vector3d down(std::cos(fold_degrees * kDegree), 0, -std::sin(fold_degrees * kDegree));
  Fold fold;
  fold.points.resize(9, 3);
  for (int j = 0; j < 3; ++j) {
    const Eigen::Vector3d y(0, 0.5 * j, 0);
    fold.points.row(3 * j) = (y + Eigen::Vector3d(-10, 0, 0)).transpose();
    fold.points.row(3 * j + 1) = y.transpose();
    fold.points.row(3 * j + 2) = (y + 0.5 * down).transpose();
  }
  for (int j = 0; j < 2; ++j) {
    fold.faces.push_back({3 * j, 3 * j + 1, 3 * j + 4, 3 * j + 3});
    fold.faces.push_back({3 * j + 1, 3 * j + 2, 3 * j + 5, 3 * j + 4});
  }
  return fold;
}

TEST(FoldVertexNormals, FoldVerticesTakeTheBisectorAndOthersKeepTheirNormal) {
  const Fold fold = folded_strip(100);
  const Eigen::MatrixX3d area = area_weighted_vertex_normals(fold.points, fold.faces);
  const Eigen::Vector3d flat = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d turned(std::sin(100 * kDegree), 0, std::cos(100 * kDegree));
  const Eigen::MatrixX3d normals = fold_vertex_normals(fold.points, fold.faces, area);
  for (int j = 0; j < 3; ++j) {
    const int v = 3 * j + 1;  // on the fold
    EXPECT_LT(area.row(v).dot(turned), 0) << "the area-weighted normal is more than 90 degrees off";
    const Eigen::Vector3d n = normals.row(v).transpose();
    EXPECT_NEAR((n - (flat + turned).normalized()).norm(), 0.0, 1e-12);
    EXPECT_NEAR(n.dot(flat), std::cos(50 * kDegree), 1e-12);
    EXPECT_NEAR(n.dot(turned), std::cos(50 * kDegree), 1e-12);
    for (int away : {3 * j, 3 * j + 2}) EXPECT_EQ(normals.row(away), area.row(away)) << away;
  }
  // No fold: nothing changes.
  const Fold gentle = folded_strip(20);
  const Eigen::MatrixX3d gentle_area = area_weighted_vertex_normals(gentle.points, gentle.faces);
  EXPECT_EQ(fold_vertex_normals(gentle.points, gentle.faces, gentle_area), gentle_area);
}

TEST(FoldVertexNormals, BlocksAcrossAFoldAreClosedAndKeepTheShellVolume) {
  const Fold fold = folded_strip(100);
  const QuadMeshConnectivity c = quad_mesh_connectivity(fold.faces, 9);
  std::vector<bool> supported(9, false);
  for (int j = 0; j < 3; ++j) supported[3 * j] = true;
  const QuadSurfaceMesh mesh = make_quad_surface_mesh(fold.points, fold.faces, supported, c);
  ExtrudeBlocksOptions options;
  options.thickness = 0.1;
  const BlockAssembly blocks = extrude_blocks(mesh, c, quad_pattern(mesh, c), options);
  const BlockValidation v = validate_blocks(blocks, shell_volume(mesh, options.thickness));
  EXPECT_TRUE(v.geometry_valid) << v.first_problem;
  EXPECT_EQ(v.self_intersecting_blocks, 0);
  EXPECT_NEAR(v.volume_ratio, 1.0, 0.01);
  // With the area-weighted normals the small quads' blocks cross themselves.
  QuadSurfaceMesh plain = mesh;
  plain.normals = area_weighted_vertex_normals(fold.points, fold.faces);
  const BlockAssembly crossed = extrude_blocks(plain, c, quad_pattern(plain, c), options);
  EXPECT_FALSE(validate_blocks(crossed, shell_volume(plain, options.thickness)).geometry_valid);
}

}  // namespace
}  // namespace voussoir
