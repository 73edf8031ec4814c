// Scene-level smoothing and remeshing (core/processing/processing_scene.h) on
// the example scenes: the outputs are in vertical equilibrium, keep boundary
// weights / positions and the total load, and a cancelled step leaves the
// scene unchanged (the commands: tests/cli/test_cli_processing.cpp).

#include "core/processing/processing_scene.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/input_error.h"
#include "core/scene_io.h"
#include "core/vertical_equilibrium.h"
#include "tests/support/scene_equilibrium_residual.h"

namespace voussoir {
namespace {

const std::string examples = std::string(VOUSSOIR_SOURCE_DIR) + "/examples/processing/";

using test_support::scene_equilibrium_residual;

TEST(ProcessingScene, SmoothSceneReachesCimc) {
  Scene scene = read_scene(examples + "fig5_spiky.json");
  const Scene input = scene;
  CimcSmoothingOptions options;
  options.mean_curvature = 1;
  const CimcSmoothingResult result = smooth_scene(scene, options);
  EXPECT_TRUE(result.success) << result.message;
  EXPECT_TRUE(scene.report["converged"].get<bool>());
  EXPECT_LT(scene.report["final_relative_residual"].get<double>(), 1e-6);
  EXPECT_LT(scene_equilibrium_residual(scene), 1e-9);
  for (int s : scene.supports) { EXPECT_EQ(scene.weights(s), input.weights(s)); }
  EXPECT_TRUE(scene.force_diagram.has_value());
}

TEST(ProcessingScene, CancelledStepsThrowAndLeaveTheSceneUnchanged) {
  for (const std::string name : {"fig5_spiky.json", "fig6_grid.json"}) {
    Scene scene = read_scene(examples + name);
    const std::string before = scene_to_json_text(scene);
    const ProgressCallback cancel_at_once = [](double, const std::string&) { return false; };
    if (name == "fig5_spiky.json") {
      CimcSmoothingOptions options;
      options.mean_curvature = 1;
      options.progress = cancel_at_once;
      EXPECT_THROW(smooth_scene(scene, options, false, name), NumericalFailure);
    } else {
      StressPotentialRemeshingOptions options;
      options.progress = cancel_at_once;
      EXPECT_THROW(remesh_scene(scene, options, name), NumericalFailure);
    }
    EXPECT_EQ(scene_to_json_text(scene), before) << name;
  }
}

TEST(ProcessingScene, RemeshScenePreservesLoadAndBoundary) {
  Scene scene = read_scene(examples + "fig6_grid.json");
  const Scene input = scene;
  StressPotentialRemeshingOptions options;
  options.analytic_potential = parse_quadratic_potential("fig6");
  const StressPotentialRemeshingResult result = remesh_scene(scene, options);
  EXPECT_TRUE(result.success) << result.message;
  EXPECT_NEAR(scene.loads.sum(), input.loads.sum(), 1e-9 * input.loads.sum());  // constant pressure input
  for (int s : scene.supports) { EXPECT_EQ(scene.vertices.row(s).head<2>(), input.vertices.row(s).head<2>()); }
  EXPECT_LT(scene_equilibrium_residual(scene), 1e-9);
  EXPECT_LT(scene.report["mean_interior_force_density_after"].get<double>(),
            scene.report["mean_interior_force_density_before"].get<double>());
}

}  // namespace
}  // namespace voussoir
