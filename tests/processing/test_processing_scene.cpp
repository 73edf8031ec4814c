// Scene-level smoothing and remeshing (core/processing/processing_scene.h) and
// the `voussoir smooth | remesh | edit` commands on the example scenes: the
// outputs are in vertical equilibrium, keep boundary weights / positions and
// the total load, and a refused edit exits with code 3 writing nothing.

#include "core/processing/processing_scene.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/input_error.h"
#include "core/scene_io.h"
#include "core/vertical_equilibrium.h"
#include "tests/support/run_voussoir.h"

namespace voussoir {
namespace {

const std::string examples = std::string(VOUSSOIR_SOURCE_DIR) + "/examples/processing/";

double equilibrium_residual(const Scene& scene) {
  const Eigen::VectorXd residual = vertical_equilibrium_residuals(scene.edges, scene.force_densities, scene.loads,
                                                                  scene.vertices.col(2), scene.supported_mask());
  return residual.cwiseAbs().maxCoeff() / scene.loads.cwiseAbs().maxCoeff();
}

TEST(ProcessingScene, SmoothSceneReachesCimc) {
  Scene scene = read_scene(examples + "fig5_spiky.json");
  const Scene input = scene;
  CimcSmoothingOptions options;
  options.mean_curvature = 1;
  const CimcSmoothingResult result = smooth_scene(scene, options);
  EXPECT_TRUE(result.success) << result.message;
  EXPECT_TRUE(scene.report["converged"].get<bool>());
  EXPECT_LT(scene.report["final_relative_residual"].get<double>(), 1e-6);
  EXPECT_LT(equilibrium_residual(scene), 1e-9);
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
  EXPECT_LT(equilibrium_residual(scene), 1e-9);
  EXPECT_LT(scene.report["mean_interior_force_density_after"].get<double>(),
            scene.report["mean_interior_force_density_before"].get<double>());
}

int run(const std::string& arguments) { return test_support::run_voussoir(arguments).exit_code; }

TEST(ProcessingCommands, SmoothRemeshEditAndRefusal) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "voussoir_processing_test";
  std::filesystem::create_directories(dir);
  const std::string out = (dir / "out.json").string();
  std::filesystem::remove(out);
  EXPECT_EQ(run("smooth " + examples + "fig5_spiky.json -o " + out + " --mean-curvature 1 -q"), 0);
  EXPECT_LT(read_scene(out).report["final_relative_residual"].get<double>(), 1e-6);
  EXPECT_EQ(run("remesh " + examples + "fig6_grid.json -o " + out), 0);
  EXPECT_EQ(run("edit " + examples + "edit_grid.json -o " + out + " --vertex 84 --change 0.02 --sigma 0.02 --keep-topology"), 0);
  EXPECT_TRUE(read_scene(out).report["topology_kept"].get<bool>());
  std::filesystem::remove(out);
  EXPECT_EQ(run("edit " + examples + "edit_grid.json -o " + out + " --vertex 84 --change -5"), 3);
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_EQ(run("remesh " + examples + "fig6_grid.json -o " + out + " --potential 1,2"), 2);
  std::filesystem::remove_all(dir);
}

// A clockwise face in the file is reported as the file's faces[k] (not as an
// internal field name), once, with the fix, by every command that reads faces.
TEST(ProcessingCommands, BadFaceNamesTheFileAndTheFaceOnce) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "voussoir_bad_face_test";
  std::filesystem::create_directories(dir);
  Scene scene = read_scene(examples + "fig5_spiky.json");
  std::swap(scene.faces[3][1], scene.faces[3][2]);
  const std::string bad = (dir / "clockwise.json").string(), out = (dir / "out.json").string();
  write_scene(scene, bad);
  for (const std::string command : {"smooth", "remesh", "fit-weights", "edit"}) {
    std::filesystem::remove(out);
    const std::string extra = command == "edit" ? " --vertex 10 --change 0.001" : "";
    const test_support::CommandRun run = test_support::run_voussoir(command + " " + bad + " -o " + out + extra);
    EXPECT_EQ(run.exit_code, 2) << command << ": " << run.output;
    EXPECT_NE(run.output.find("clockwise.json: faces[3]"), std::string::npos) << command << ": " << run.output;
    EXPECT_EQ(run.output.find("initial_triangles"), std::string::npos) << command << ": " << run.output;
    EXPECT_EQ(run.output.find("weights_from_mesh"), std::string::npos) << command << ": " << run.output;
    EXPECT_NE(run.output.find("(fix: "), std::string::npos) << command << ": " << run.output;
    EXPECT_FALSE(std::filesystem::exists(out)) << command;
  }
  std::filesystem::remove_all(dir);
}

TEST(ProcessingCommands, BadVertexNamesTheFileTheVertexAndTheRange) {
  const std::string out = (std::filesystem::temp_directory_path() / "voussoir_bad_vertex.json").string();
  std::filesystem::remove(out);
  const test_support::CommandRun too_large =
      test_support::run_voussoir("edit " + examples + "edit_grid.json -o " + out + " --vertex 99999 --change 0.1");
  EXPECT_EQ(too_large.exit_code, 2) << too_large.output;
  EXPECT_NE(too_large.output.find("edit_grid.json"), std::string::npos) << too_large.output;
  EXPECT_NE(too_large.output.find("--vertex 99999"), std::string::npos) << too_large.output;
  EXPECT_NE(too_large.output.find("fix: give a vertex index from 0 to"), std::string::npos) << too_large.output;
  for (const char* negative_index : {"-1", "-4"}) {
    const test_support::CommandRun negative = test_support::run_voussoir(
        "edit " + examples + "edit_grid.json -o " + out + " --vertex " + negative_index + " --change 0.1");
    EXPECT_EQ(negative.exit_code, 2) << negative.output;
    EXPECT_NE(negative.output.find("edit_grid.json: --vertex " + std::string(negative_index)), std::string::npos)
        << negative.output;
    EXPECT_NE(negative.output.find("fix: give a vertex index from 0 to"), std::string::npos) << negative.output;
  }
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace voussoir
