#include "core/fields/curvature_directions.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "core/fields/plan_mesh_of_domain.h"
#include "core/input_error.h"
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

CurvatureOptions with(CurvatureMethod method) {
  CurvatureOptions options;
  options.method = method;
  return options;
}

class CurvatureDirectionsBy : public ::testing::TestWithParam<CurvatureMethod> {};

TEST_P(CurvatureDirectionsBy, SaddleIsAnticlasticWithKnownDirections) {
  const PlanTriangleMesh mesh = square_mesh(0.5, 2000);
  const FunctionTarget saddle([](double x, double y) { return x * x - y * y; });
  const CurvatureDirections c = curvature_directions(mesh, saddle, with(GetParam()));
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

TEST_P(CurvatureDirectionsBy, SphereCapIsSynclasticWithCurvatureOneOverRSquared) {
  const double R = 2;
  const PlanTriangleMesh mesh = square_mesh(0.8, 1000);
  const FunctionTarget cap([R](double x, double y) { return std::sqrt(R * R - x * x - y * y); });
  const CurvatureDirections c = curvature_directions(mesh, cap, with(GetParam()));
  EXPECT_EQ(c.anticlastic, 0);
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    EXPECT_NEAR(c.gaussian[t], 1 / (R * R), 1e-3);
    // Normal up, concave from below: both curvatures -1/R.
    EXPECT_NEAR(c.k_max[t], -1 / R, 1e-3);
    EXPECT_NEAR(c.k_min[t], -1 / R, 1e-3);
  }
}

TEST_P(CurvatureDirectionsBy, CylinderHasZeroGaussianCurvatureAndArchesAcross) {
  // z = -x^2 / 2: arches along x, straight along y. The plan jet of a
  // quadratic is exact; CGAL's PCA frame is tilted, where it is not.
  const double tolerance = GetParam() == CurvatureMethod::PlanJet ? 1e-9 : 1e-4;
  const PlanTriangleMesh mesh = square_mesh(0.5, 800);
  const FunctionTarget barrel([](double x, double) { return -0.5 * x * x; });
  const CurvatureDirections c = curvature_directions(mesh, barrel, with(GetParam()));
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    ASSERT_NEAR(c.gaussian[t], 0, tolerance);
    ASSERT_NEAR(c.k_max[t], 0, tolerance);
    const double x = testing::barycentre(mesh, t).x();
    ASSERT_NEAR(c.k_min[t], -1 / std::pow(1 + x * x, 1.5), 1e3 * tolerance);
    ASSERT_NEAR(std::abs(testing::angle_difference(0, c.min_direction[t], M_PI)), 0, 1e3 * tolerance);
  }
}

INSTANTIATE_TEST_SUITE_P(Methods, CurvatureDirectionsBy,
                         ::testing::Values(CurvatureMethod::PlanJet, CurvatureMethod::CgalMonge));

TEST(CurvatureDirections, BothMethodsAgreeOnAWavyTarget) {
  const PlanTriangleMesh mesh = square_mesh(1, 600);
  const FunctionTarget wavy([](double x, double y) { return 0.3 * std::sin(2 * x) * std::cos(1.5 * y) + 0.1 * x * y; });
  const CurvatureDirections plan = curvature_directions(mesh, wavy, with(CurvatureMethod::PlanJet));
  const CurvatureDirections cgal = curvature_directions(mesh, wavy, with(CurvatureMethod::CgalMonge));
  int compared = 0;
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    EXPECT_NEAR(plan.k_min[t], cgal.k_min[t], 0.02);
    EXPECT_NEAR(plan.k_max[t], cgal.k_max[t], 0.02);
    if (plan.k_max[t] - plan.k_min[t] > 0.2) {  // away from umbilics the directions are defined
      ++compared;
      EXPECT_NEAR(testing::angle_difference(plan.min_direction[t], cgal.min_direction[t], M_PI), 0, 2 * M_PI / 180);
    }
  }
  EXPECT_GT(compared, mesh.triangles.rows() / 2);
}

TEST(CurvatureDirections, DegreesOutOfRangeAreInputErrors) {
  const PlanTriangleMesh mesh = square_mesh(1, 50);
  const FunctionTarget flat([](double, double) { return 0.0; });
  CurvatureOptions options;
  options.jet_degree = 5;
  EXPECT_THROW(curvature_directions(mesh, flat, options), InputError);
  options.jet_degree = 2;
  options.monge_degree = 3;
  EXPECT_THROW(curvature_directions(mesh, flat, options), InputError);
}

}  // namespace
}  // namespace voussoir
