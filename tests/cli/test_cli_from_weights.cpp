// `voussoir from-weights` (Liu et al. 2013 Sec. 3.4) run as a command: every
// power example writes a scene with its report and force diagram, a rerun on
// the output reproduces it, bad input exits 2 writing nothing, a huge index
// is out of range, and hidden vertices are warned about.

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "core/scene_io.h"
#include "tests/support/run_voussoir.h"
#include "tests/support/param_name.h"
#include "tests/support/temp_folder.h"

namespace voussoir {
namespace {

const std::string examples = std::string(VOUSSOIR_SOURCE_DIR) + "/examples/power/";

int run(const std::string& command) { return std::system((command + " > /dev/null 2>&1").c_str()); }

class FromWeightsCommandOnExample : public testing::TestWithParam<const char*> {};

TEST_P(FromWeightsCommandOnExample, WritesTheMeshItsReportAndForceDiagram) {
  const std::string binary = test_support::voussoir_binary();
  const std::string name = std::string(GetParam()) + ".json";
  const std::string output = test_support::test_path("from_weights_" + name);
  ASSERT_EQ(run(binary + " from-weights " + examples + name + " -o " + output), 0) << name;
  const Scene scene = read_scene(output);
  EXPECT_EQ(scene.edges.rows(), scene.force_densities.size());
  EXPECT_FALSE(scene.faces.empty());
  for (const char* field : {"hidden_vertices", "non_regular_edges", "max_relative_residual", "edge_flips", "seconds"})
    EXPECT_TRUE(scene.report.contains(field)) << field;
  EXPECT_LT(scene.report["max_relative_residual"].get<double>(), 1e-9);
  ASSERT_TRUE(scene.force_diagram);
  EXPECT_EQ(scene.force_diagram->edges.rows(), scene.edges.rows());
  EXPECT_GE(scene.force_diagram->vertices.rows(), static_cast<Eigen::Index>(scene.faces.size()));
}

INSTANTIATE_TEST_SUITE_P(Examples, FromWeightsCommandOnExample,
                         testing::Values("convex_vault", "vault_supported_hole", "vault_unsupported_concave_segment",
                                         "vault_hidden_vertices"),
                         test_support::ParamName());

TEST(MeshFromWeights, CommandLineRerunAndBadInput) {
  const std::string binary = test_support::voussoir_binary();
  // Re-running on an output reproduces it (fitted tuples are not re-imposed; the weights are the ones used).
  {
    const std::string first = test_support::test_path("first.json");
    ASSERT_EQ(run(binary + " from-weights " + examples + "vault_unsupported_concave_segment.json -o " + first), 0);
    const std::string again = test_support::test_path("from_weights_again.json");
    ASSERT_EQ(run(binary + " from-weights " + first + " -o " + again), 0);
    const Scene a = read_scene(first), b = read_scene(again);
    EXPECT_LT((a.vertices - b.vertices).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_EQ(a.faces, b.faces);
  }
  // Bad input: exit code 2, no output written.
  const std::string bad = test_support::test_path("from_weights_bad.json");
  Scene scene = read_scene(examples + "convex_vault.json");
  scene.supports.erase(scene.supports.begin());
  write_scene(scene, bad);
  const std::string output = test_support::test_path("from_weights_bad_out.json");
  std::remove(output.c_str());
  EXPECT_EQ(WEXITSTATUS(run(binary + " from-weights " + bad + " -o " + output)), 2);
  EXPECT_FALSE(std::ifstream(output).good());
}

// An index beyond int range in "initial_triangles" is out of range, not a
// wrapped-around small index that happens to be valid.
TEST(MeshFromWeights, CommandLineRejectsHugeInitialTriangleIndices) {
  Scene scene = read_scene(examples + "convex_vault.json");
  const long long wraps_to_zero = 4294967296LL;  // 2^32: as a 32-bit int it would be vertex 0
  nlohmann::json root = nlohmann::json::parse(scene_to_json_text(scene));
  root["initial_triangles"] = nlohmann::json::array({nlohmann::json::array({wraps_to_zero, 1, 2})});
  const std::string bad = test_support::test_path("from_weights_huge_index.json");
  const std::string output = test_support::test_path("from_weights_huge_index_out.json");
  write_file_atomically(bad, root.dump());
  std::remove(output.c_str());
  const test_support::CommandRun result =
      test_support::run_voussoir("from-weights " + bad + " -o " + output);
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("initial_triangles[0][0]"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("4294967296"), std::string::npos) << result.output;
  EXPECT_FALSE(std::ifstream(output).good());
}

// A weight far too large hides most vertices: the output is still written
// (hidden vertices are holes, Sec. 3.2), and a warning names the count, the
// first hidden vertices and the vertex with the largest weight.
TEST(MeshFromWeights, CommandLineWarnsAboutHiddenVertices) {
  Scene scene = read_scene(examples + "convex_vault.json");
  scene.faces.clear();
  scene.edges.resize(0, 2);
  scene.force_densities.resize(0);
  scene.force_diagram.reset();
  scene.initial_triangles.reset();
  int interior = -1;
  const std::vector<bool> supported = scene.supported_mask();
  for (int i = 0; i < scene.num_vertices() && interior < 0; ++i)
    if (!supported[i]) interior = i;
  ASSERT_GE(interior, 0);
  scene.weights[interior] = 1e6;
  const std::string input = test_support::test_path("from_weights_huge_weight.json");
  const std::string output = test_support::test_path("from_weights_huge_weight_out.json");
  write_scene(scene, input);
  const test_support::CommandRun result = test_support::run_voussoir("from-weights " + input + " -o " + output);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const Scene written = read_scene(output);
  const size_t hidden = written.report["hidden_vertices"].size();
  EXPECT_GT(hidden, 0u);
  EXPECT_NE(result.output.find("warning: " + input + ": " + std::to_string(hidden) + " of " +
                               std::to_string(scene.num_vertices()) + " vertices are hidden"),
            std::string::npos)
      << result.output;
  EXPECT_NE(result.output.find("at vertex " + std::to_string(interior)), std::string::npos) << result.output;
  // An ordinary run says nothing of the kind.
  const test_support::CommandRun plain =
      test_support::run_voussoir("from-weights " + examples + "convex_vault.json -o " + output);
  EXPECT_EQ(plain.output.find("hidden (empty power cells"), std::string::npos) << plain.output;
}

}  // namespace
}  // namespace voussoir
