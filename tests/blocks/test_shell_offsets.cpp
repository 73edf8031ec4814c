// The shell's intrados and extrados: exactly -+ t/2 along the normal of a
// plane (tilted or not, per-vertex t), the blocks' own offsets at a crease,
// and a refusal, not a crash, for a vertex in no face.

#include "core/blocks/shell_offsets.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/blocks/extrude_blocks.h"

namespace voussoir {
namespace {

// A 4 x 4 grid of quads on the plane z = a x + b y.
void plane_grid(double a, double b, Eigen::MatrixX3d& points, std::vector<std::vector<int>>& faces) {
  const int n = 5;
  points.resize(n * n, 3);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) points.row(j * n + i) << i, j, a * i + b * j;
  faces.clear();
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) faces.push_back({j * n + i, j * n + i + 1, (j + 1) * n + i + 1, (j + 1) * n + i});
}

TEST(ShellOffsets, PlanesAreOffsetByHalfTheThicknessAlongTheirNormal) {
  for (const auto& [a, b] : {std::pair<double, double>{0, 0}, {0.5, -0.25}}) {
    Eigen::MatrixX3d points;
    std::vector<std::vector<int>> faces;
    plane_grid(a, b, points, faces);
    Eigen::VectorXd t(points.rows());
    for (Eigen::Index v = 0; v < t.size(); ++v) t(v) = 0.1 + 0.01 * v;
    const ShellOffsets offsets = shell_offset_surfaces(points, faces, t);
    ASSERT_TRUE(offsets.ok()) << offsets.failure;
    const Eigen::Vector3d normal = Eigen::Vector3d(-a, -b, 1).normalized();
    for (Eigen::Index v = 0; v < points.rows(); ++v) {
      const Eigen::Vector3d p = points.row(v);
      EXPECT_NEAR((Eigen::Vector3d(offsets.extrados.row(v)) - (p + 0.5 * t(v) * normal)).norm(), 0, 1e-14);
      EXPECT_NEAR((Eigen::Vector3d(offsets.intrados.row(v)) - (p - 0.5 * t(v) * normal)).norm(), 0, 1e-14);
    }
  }
}

// Two planes meeting at a ridge: the ridge's offsets are scaled as the
// blocks' are (extrusion_offset_scales), so the shell keeps its thickness.
TEST(ShellOffsets, CreasesFollowTheBlocksOffsetScales) {
  Eigen::MatrixX3d points(6, 3);
  points << 0, 0, 0, 1, 0, 1, 2, 0, 0, 0, 1, 0, 1, 1, 1, 2, 1, 0;
  const std::vector<std::vector<int>> faces{{0, 1, 4, 3}, {1, 2, 5, 4}};
  const double t = 0.2;
  const ShellOffsets offsets = shell_offset_surfaces(points, faces, Eigen::VectorXd::Constant(6, t));
  ASSERT_TRUE(offsets.ok());
  // The ridge vertex 1: n = (0, 0, 1), s = sqrt(2), so it moves t/2 sqrt(2) up:
  // exactly t/2 from both planes x - z = 0 and x + z = 2 (offset by t/2).
  EXPECT_NEAR(offsets.extrados(1, 2) - 1, 0.5 * t * std::sqrt(2.0), 1e-12);
  const Eigen::Vector3d ridge = offsets.extrados.row(1);
  EXPECT_NEAR(std::abs(ridge.x() - ridge.z()) / std::sqrt(2.0), 0.5 * t, 1e-12);
  EXPECT_NEAR(std::abs(ridge.x() + ridge.z() - 2) / std::sqrt(2.0), 0.5 * t, 1e-12);
}

TEST(ShellOffsets, AVertexInNoFaceIsRefusedNotCrashed) {
  Eigen::MatrixX3d points;
  std::vector<std::vector<int>> faces;
  plane_grid(0, 0, points, faces);
  points.conservativeResize(points.rows() + 1, 3);
  points.row(points.rows() - 1) << 9, 9, 0;
  const ShellOffsets offsets = shell_offset_surfaces(points, faces, Eigen::VectorXd::Constant(points.rows(), 0.1));
  EXPECT_FALSE(offsets.ok());
  EXPECT_NE(offsets.failure.find("vertex 25"), std::string::npos) << offsets.failure;
  EXPECT_FALSE(shell_offset_surfaces(points, faces, Eigen::VectorXd()).ok());
}

}  // namespace
}  // namespace voussoir
