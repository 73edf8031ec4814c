// Best-fit's last pass (core/bestfit/settle_loads.h, issue 17 item 3): loads
// that follow the surface settle with the default mixed Voronoi cells where
// the plain fixed point cycles, and "do not settle" is said only when they
// diverge, with the figures of both methods.

#include "core/bestfit/settle_loads.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "core/bestfit/scene_bestfit.h"
#include "core/compas/scene_file.h"
#include "core/network.h"
#include "core/scene_io.h"
#include "tests/support/temp_folder.h"

namespace voussoir {
namespace {

// COMPAS's self-weight surface of a 20 x 20 grid (tests/data/compas), its quads split into triangles.
Scene triangulated_compas_grid() {
  Scene scene = open_scene_file(VOUSSOIR_SOURCE_DIR "/tests/data/compas/grid20_self_weight.json").scene;
  std::vector<std::vector<int>> triangles;
  for (const auto& f : scene.faces)
    for (size_t k = 1; k + 1 < f.size(); ++k) triangles.push_back({f[0], f[k], f[k + 1]});
  scene.faces = triangles;
  scene.edges = edges_from_faces(triangles);
  return scene;
}

void write_obj(const Scene& scene, const std::string& path) {
  std::ofstream out(path);
  out.precision(17);
  for (Eigen::Index v = 0; v < scene.vertices.rows(); ++v)
    out << "v " << scene.vertices(v, 0) << " " << scene.vertices(v, 1) << " " << scene.vertices(v, 2) << "\n";
  for (const auto& f : scene.faces) out << "f " << f[0] + 1 << " " << f[1] + 1 << " " << f[2] + 1 << "\n";
}

// Heights that hold the loads of their own surface: sum_j q_ij (z_i - z_j) = rho A_i(z) at unsupported i.
double relative_load_residual(const Scene& scene, const Eigen::VectorXd& q, double density) {
  const Eigen::VectorXd loads =
      area_loads(scene.vertices, scene.faces, density, DualArea::Voronoi, AreaMeasure::Surface);
  Eigen::VectorXd net = Eigen::VectorXd::Zero(scene.num_vertices());
  for (Eigen::Index e = 0; e < scene.edges.rows(); ++e) {
    const int a = scene.edges(e, 0), b = scene.edges(e, 1);
    const double force = q(e) * (scene.vertices(a, 2) - scene.vertices(b, 2));
    net(a) += force;
    net(b) -= force;
  }
  const std::vector<bool> supported = scene.supported_mask();
  double worst = 0;
  for (Eigen::Index v = 0; v < net.size(); ++v)
    if (!supported[v]) worst = std::max(worst, std::abs(net(v) - loads(v)));
  return worst / loads.maxCoeff();
}

// Best-fit of the surface on the triangulated grid (exit 3 before: the plain loop cycled).
Scene fitted_grid() {
  Scene scene = triangulated_compas_grid();
  const std::string folder = test_support::test_folder();
  write_obj(scene, folder + "/grid.obj");
  scene.extra["bestfit"] = {{"target", {{"mesh", folder + "/grid.obj"}}}};
  solve_scene_bestfit(scene, folder + "/grid.json");
  return scene;
}

SettleLoadsResult settle(Scene& scene, const Eigen::VectorXd& q, const SettleLoadsOptions& options) {
  const std::vector<bool> supported = scene.supported_mask();
  FitObjective objective(scene.num_vertices(), scene.edges, supported);
  Eigen::MatrixX2d plan = scene.vertices.leftCols<2>();
  Eigen::VectorXd heights = scene.vertices.col(2);
  const Eigen::VectorXd support_z = heights;
  const SettleLoadsResult result = settle_loads(
      objective, scene.faces, q, supported, [&](const Eigen::MatrixX2d&) { return support_z; }, plan, heights,
      options);
  scene.vertices.leftCols<2>() = plan;
  scene.vertices.col(2) = heights;
  return result;
}

TEST(SettleLoads, BestFitOfATriangulatedSelfWeightGridFitsWithDefaults) {
  Scene scene;
  ASSERT_NO_THROW(scene = fitted_grid());
  ASSERT_EQ(scene.num_vertices(), 437);
  EXPECT_LT(scene.report["hausdorff_normalized"].get<double>(), 1e-3);
  EXPECT_LT(relative_load_residual(scene, scene.force_densities, 1.0), 1e-8);
  EXPECT_LT(scene.report["max_relative_residual"].get<double>(), 1e-8);
}

// The fit's own w, from the grid's original surface: the plain loop alone
// cycles and does not settle; with Newton the loads settle to round-off.
TEST(SettleLoads, NewtonSettlesWhereThePlainLoopCycles) {
  const Scene fitted = fitted_grid();
  Scene plain_scene = triangulated_compas_grid(), scene = triangulated_compas_grid();
  SettleLoadsOptions plain_only;
  plain_only.newton = false;
  const SettleLoadsResult plain = settle(plain_scene, fitted.force_densities, plain_only);
  EXPECT_FALSE(plain.settled);
  EXPECT_GT(plain.plain_change, 1e-6);
  EXPECT_NE(plain.message.find("do not settle"), std::string::npos);
  const SettleLoadsResult result = settle(scene, fitted.force_densities, {});
  ASSERT_TRUE(result.settled) << result.message;
  EXPECT_TRUE(result.newton);
  EXPECT_LT(result.newton_residual, 1e-9);
  EXPECT_LT(relative_load_residual(scene, fitted.force_densities, 1.0), 1e-9);
  std::printf("plain: %d rounds, change %.3g; Newton: %d solves, residual %.3g\n", plain.plain_rounds,
              plain.plain_change, result.newton_solves, result.newton_residual);
}

TEST(SettleLoads, DivergingLoadsAreReportedWithTheFiguresOfBothMethods) {
  Scene scene = triangulated_compas_grid();
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(scene.edges.rows(), 0.05);  // far too little force for its weight
  const SettleLoadsResult result = settle(scene, q, {});
  ASSERT_FALSE(result.settled);
  EXPECT_TRUE(result.newton);
  EXPECT_GT(result.newton_residual, 1e-3);
  EXPECT_NE(result.message.find("plain loop ended at a relative change of"), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("Newton-Krylov at a residual of"), std::string::npos) << result.message;
}

}  // namespace
}  // namespace voussoir
