// `voussoir fit-weights` (Liu et al. 2013 Sec. 3.4, the QP of
// weights_from_mesh.h) run as a command: from-weights of its output gives the
// input's faces and heights, with and without --from-zero; bad input exits 2
// writing nothing.

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "core/scene_io.h"
#include "tests/support/run_voussoir.h"
#include "tests/support/temp_folder.h"

namespace voussoir {
namespace {

double bounding_box_diagonal(const Eigen::MatrixX3d& vertices) {
  return (vertices.colwise().maxCoeff() - vertices.colwise().minCoeff()).norm();
}

// The CLI on the concave-segment example: from-weights -> fit-weights (from
// the file's weights, and --from-zero) -> from-weights gives the same faces and z.
TEST(WeightsFromMesh, CommandLineRoundTripWithConcaveSegment) {
  const std::string binary = test_support::voussoir_binary();
  const std::string input = std::string(VOUSSOIR_SOURCE_DIR) + "/examples/power/vault_unsupported_concave_segment.json";
  const std::string mesh_path = test_support::test_path("segment_mesh.json");
  ASSERT_EQ(std::system((binary + " from-weights " + input + " -o " + mesh_path + " > /dev/null").c_str()), 0);
  const Scene mesh = read_scene(mesh_path);
  const double diagonal = bounding_box_diagonal(mesh.vertices);
  for (const std::string flags : {"", " --from-zero"}) {
    SCOPED_TRACE("fit-weights" + flags);
    const std::string fitted = test_support::test_path("segment_fitted.json"), rebuilt = test_support::test_path("segment_rebuilt.json");
    std::remove(fitted.c_str());
    ASSERT_EQ(std::system((binary + " fit-weights " + mesh_path + flags + " -o " + fitted + " > /dev/null").c_str()), 0);
    const Scene fitted_scene = read_scene(fitted);
    EXPECT_EQ(fitted_scene.report["num_segments"].get<int>(), 1);
    EXPECT_LE(fitted_scene.report["max_segment_plane_misfit"].get<double>(), 1e-12);
    for (int e = 0; e < fitted_scene.num_edges(); ++e) EXPECT_GE(fitted_scene.force_densities(e), 0.0);
    ASSERT_EQ(std::system((binary + " from-weights " + fitted + " -o " + rebuilt + " > /dev/null").c_str()), 0);
    const Scene rebuilt_scene = read_scene(rebuilt);
    EXPECT_EQ(rebuilt_scene.faces, mesh.faces);
    EXPECT_LT((rebuilt_scene.vertices.col(2) - mesh.vertices.col(2)).lpNorm<Eigen::Infinity>(), 1e-8 * diagonal);
  }
}

// The CLI on the example: fit-weights writes weights whose from-weights mesh
// is the input mesh.
TEST(WeightsFromMesh, CommandLineRoundTrip) {
  const std::string binary = test_support::voussoir_binary(), input = std::string(VOUSSOIR_SOURCE_DIR) + "/examples/power/fit_weights_input.json";
  const std::string fitted = test_support::test_path("fit_weights_output.json"), rebuilt = test_support::test_path("fit_weights_rebuilt.json");
  ASSERT_EQ(std::system((binary + " fit-weights " + input + " -o " + fitted + " > /dev/null").c_str()), 0);
  const Scene input_scene = read_scene(input), fitted_scene = read_scene(fitted);
  ASSERT_EQ(fitted_scene.weights.size(), input_scene.num_vertices());
  EXPECT_GE(fitted_scene.report["min_hodge_star"].get<double>(), 0.0);
  EXPECT_EQ(fitted_scene.report["constraint_violation"].get<double>(), 0.0);
  EXPECT_LT(fitted_scene.report["reproduced_max_height_difference_over_diagonal"].get<double>(), 1e-8);
  for (int e = 0; e < fitted_scene.num_edges(); ++e) EXPECT_GE(fitted_scene.force_densities(e), 0.0);
  ASSERT_EQ(std::system((binary + " from-weights " + fitted + " -o " + rebuilt + " > /dev/null").c_str()), 0);
  const Scene rebuilt_scene = read_scene(rebuilt);
  const double diagonal = bounding_box_diagonal(input_scene.vertices);
  EXPECT_LT((rebuilt_scene.vertices.col(2) - input_scene.vertices.col(2)).lpNorm<Eigen::Infinity>(), 1e-8 * diagonal);
  EXPECT_EQ(rebuilt_scene.faces.size(), input_scene.faces.size());
  // Bad input: exit code 2, no output written.
  const std::string bad = test_support::test_path("fit_weights_bad.json"), never = test_support::test_path("fit_weights_never.json");
  std::ofstream(bad) << R"({"vertices":[[0,0,0],[1,0,0],[0,1,0],[1,1,1]],"faces":[[0,1,3],[0,3,2]],"supports":[0,1,2],"loads":[1,1,1,1]})";
  std::remove(never.c_str());
  EXPECT_EQ(WEXITSTATUS(std::system((binary + " fit-weights " + bad + " -o " + never + " 2> /dev/null").c_str())), 2);
  EXPECT_FALSE(std::ifstream(never).good());
}

}  // namespace
}  // namespace voussoir
