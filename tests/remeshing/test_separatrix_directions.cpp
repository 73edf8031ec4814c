// Separatrices of a singular point (core/remeshing/separatrix_directions.h)
// on model fields about the origin: theta = phi / 4 (index +1/4) leaves it
// along phi = 0, 120, 240 degrees; theta = -phi / 4 (index -1/4) along
// phi = 0, 72, ..., 288 degrees (each to within 2 degrees); a wrong index or a circle that leaves the
// domain gives none.

#include "core/remeshing/separatrix_directions.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include <gtest/gtest.h>

namespace voussoir {
namespace {

// [-1, 1]^2 in n x n cells, two CCW triangles each.
PlanTriangleMesh square_grid(int n) {
  PlanTriangleMesh mesh;
  mesh.vertices.resize((n + 1) * (n + 1), 2);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) mesh.vertices.row(j * (n + 1) + i) << -1 + 2.0 * i / n, -1 + 2.0 * j / n;
  mesh.triangles.resize(2 * n * n, 3);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      mesh.triangles.row(2 * (j * n + i)) << a, b, c;
      mesh.triangles.row(2 * (j * n + i) + 1) << a, c, d;
    }
  return mesh;
}

Eigen::VectorXd angles_of(const PlanTriangleMesh& mesh, const std::function<double(double)>& theta_of_phi) {
  Eigen::VectorXd angles(mesh.triangles.rows());
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    const Eigen::Vector2d c = (mesh.vertices.row(mesh.triangles(t, 0)) + mesh.vertices.row(mesh.triangles(t, 1)) +
                               mesh.vertices.row(mesh.triangles(t, 2))).transpose() / 3;
    angles[t] = theta_of_phi(std::atan2(c.y(), c.x()));
  }
  return angles;
}

// The polar angles of `directions` in degrees, in increasing order from
// first - tolerance, each within `tolerance` of first + k * step.
void expect_spaced(const std::vector<Eigen::Vector2d>& directions, double first, double step, double tolerance) {
  std::vector<double> phis;
  for (const auto& d : directions) {
    EXPECT_NEAR(d.norm(), 1, 1e-12);
    double phi = std::atan2(d.y(), d.x()) * 180 / M_PI;
    while (phi < first - tolerance) phi += 360;
    while (phi >= first - tolerance + 360) phi -= 360;
    phis.push_back(phi);
  }
  std::sort(phis.begin(), phis.end());
  for (size_t k = 0; k < phis.size(); ++k)
    EXPECT_NEAR(phis[k], first + step * static_cast<double>(k), tolerance) << "separatrix " << k;
}

TEST(SeparatrixDirections, IndexPlusAQuarterHasThree) {
  const PlanTriangleMesh mesh = square_grid(40);
  const CrossFieldSampler field(mesh, angles_of(mesh, [](double phi) { return phi / 4; }));
  const auto directions = separatrix_directions(field, Eigen::Vector2d::Zero(), 1, 0.3);
  ASSERT_EQ(directions.size(), 3u);
  expect_spaced(directions, 0, 120, 2.0);
  EXPECT_TRUE(separatrix_directions(field, Eigen::Vector2d::Zero(), -1, 0.3).empty());
}

TEST(SeparatrixDirections, IndexMinusAQuarterHasFive) {
  const PlanTriangleMesh mesh = square_grid(40);
  const CrossFieldSampler field(mesh, angles_of(mesh, [](double phi) { return -phi / 4; }));
  const auto directions = separatrix_directions(field, Eigen::Vector2d::Zero(), -1, 0.3);
  ASSERT_EQ(directions.size(), 5u);
  expect_spaced(directions, 0, 72, 2.0);
  EXPECT_TRUE(separatrix_directions(field, Eigen::Vector2d::Zero(), 1, 0.3).empty());
}

TEST(SeparatrixDirections, NoneWhereTheCircleLeavesTheDomain) {
  const PlanTriangleMesh mesh = square_grid(40);
  const CrossFieldSampler field(mesh, angles_of(mesh, [](double phi) { return phi / 4; }));
  EXPECT_TRUE(separatrix_directions(field, Eigen::Vector2d(0.9, 0), 1, 0.3).empty());
}

}  // namespace
}  // namespace voussoir
