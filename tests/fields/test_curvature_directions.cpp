#include "core/fields/curvature_directions.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "core/fields/plan_mesh_of_domain.h"
#include "tests/fields/field_test_support.h"

namespace voussoir {
namespace {

using testing::FunctionTarget;

PlanTriangleMesh square_mesh(double half, int samples) {
  PlanDomain d;
  d.outer = {{-half, -half}, {half, -half}, {half, half}, {-half, half}};
  PlanMeshOptions options;
  options.min_samples = samples;
  return plan_mesh_of_domain(d, {}, options).mesh;
}

// Shape operator of the graph z = f(x, y) in plan coordinates, I^-1 II: its
// eigenvectors are the principal directions projected to plan.
struct Analytic {
  double k_min, k_max, gaussian;
  Eigen::Vector2d min_direction;
};
Analytic analytic(double fx, double fy, double fxx, double fxy, double fyy) {
  Eigen::Matrix2d first, second;
  first << 1 + fx * fx, fx * fy, fx * fy, 1 + fy * fy;
  second << fxx, fxy, fxy, fyy;
  second /= std::sqrt(1 + fx * fx + fy * fy);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> solver(second, first);
  Analytic a;
  a.k_min = solver.eigenvalues()[0];
  a.k_max = solver.eigenvalues()[1];
  a.gaussian = a.k_min * a.k_max;
  a.min_direction = solver.eigenvectors().col(0).normalized();
  return a;
}

TEST(CurvatureDirections, SaddleIsAnticlasticWithKnownDirections) {
  const PlanTriangleMesh mesh = square_mesh(0.5, 2000);
  const FunctionTarget saddle([](double x, double y) { return x * x - y * y; });
  const CurvatureDirections c = curvature_directions(mesh, saddle);
  EXPECT_EQ(c.anticlastic, mesh.triangles.rows());
  double worst_angle = 0, worst_k = 0;
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    const Eigen::Vector2d p = testing::barycentre(mesh, t);
    const Analytic a = analytic(2 * p.x(), -2 * p.y(), 2, 0, -2);
    EXPECT_LT(c.gaussian[t], 0);
    worst_k = std::max(worst_k, std::abs(c.gaussian[t] - a.gaussian) / std::abs(a.gaussian));
    const double angle = std::atan2(a.min_direction.y(), a.min_direction.x());
    worst_angle = std::max(worst_angle, std::abs(testing::angle_difference(angle, c.min_direction[t], M_PI)));
    EXPECT_GE(c.min_direction[t], 0);
    EXPECT_LT(c.min_direction[t], M_PI);
  }
  EXPECT_LT(worst_k, 0.02);
  EXPECT_LT(worst_angle, 1.0 * M_PI / 180);
  // At the centre the minimal (normal up: most negative) curvature runs along y.
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t)
    if (testing::barycentre(mesh, t).norm() < 0.05)
      EXPECT_NEAR(std::abs(testing::angle_difference(M_PI / 2, c.min_direction[t], M_PI)), 0, 0.5 * M_PI / 180);
}

TEST(CurvatureDirections, SphereCapIsSynclasticWithCurvatureOneOverRSquared) {
  const double R = 2;
  const PlanTriangleMesh mesh = square_mesh(0.8, 1000);
  const FunctionTarget cap([R](double x, double y) { return std::sqrt(R * R - x * x - y * y); });
  const CurvatureDirections c = curvature_directions(mesh, cap);
  EXPECT_EQ(c.anticlastic, 0);
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    EXPECT_NEAR(c.gaussian[t], 1 / (R * R), 1e-3);
    // Normal up, concave from below: both curvatures -1/R.
    EXPECT_NEAR(c.k_max[t], -1 / R, 1e-3);
    EXPECT_NEAR(c.k_min[t], -1 / R, 1e-3);
  }
}

TEST(CurvatureDirections, CylinderHasZeroGaussianCurvatureAndArchesAcross) {
  // z = -x^2 / 2: arches along x, straight along y.
  const PlanTriangleMesh mesh = square_mesh(0.5, 800);
  const FunctionTarget barrel([](double x, double) { return -0.5 * x * x; });
  const CurvatureDirections c = curvature_directions(mesh, barrel);
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    EXPECT_NEAR(c.gaussian[t], 0, 1e-9);
    EXPECT_NEAR(c.k_max[t], 0, 1e-9);
    EXPECT_LT(c.k_min[t], -0.3);
    EXPECT_NEAR(std::abs(testing::angle_difference(0, c.min_direction[t], M_PI)), 0, 1e-6);
  }
}

}  // namespace
}  // namespace voussoir
