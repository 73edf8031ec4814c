// `voussoir equilibrium` end to end: the solved example, the help and version
// flags, and every kind of bad input (message names file and element, exit
// code 2, no output file).

#include <gtest/gtest.h>

#include <fstream>

#include "core/scene_io.h"
#include "tests/support/run_voussoir.h"
#include "core/vertical_equilibrium.h"
#include "tests/support/temp_folder.h"

namespace voussoir {
namespace {

using test_support::CommandRun;
CommandRun run(const std::string& arguments) { return test_support::run_voussoir(arguments); }

std::string temp_path(const std::string& name) { return voussoir::test_support::test_path(name); }

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = temp_path(name);
  std::ofstream(path) << text;
  return path;
}

bool exists(const std::string& path) { return std::ifstream(path).good(); }

TEST(CliEquilibrium, SolvesTheDefaultExample) {
  const std::string input = std::string(VOUSSOIR_SOURCE_DIR) + "/examples/square_vault.json";
  const std::string output = temp_path("square_solved.json");
  std::remove(output.c_str());
  const CommandRun result = run("equilibrium " + input + " -o " + output);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("wrote " + output), std::string::npos);
  const Scene solved = read_scene(output);
  EXPECT_LE(solved.report["max_relative_residual"].get<double>(), 1e-10);
  EXPECT_GE(solved.report["seconds"].get<double>(), 0.0);
  // Recompute the residual independently from the written file.
  const Eigen::VectorXd residuals = vertical_equilibrium_residuals(
      solved.edges, solved.force_densities, solved.loads, solved.vertices.col(2), solved.supported_mask());
  EXPECT_LE(residuals.cwiseAbs().maxCoeff(), 1e-10 * solved.loads.maxCoeff());
  // The vault rises above its supports (z = 0) under downward loads.
  EXPECT_GT(solved.vertices.col(2).minCoeff(), -1e-15);
  EXPECT_GT(solved.vertices.col(2).maxCoeff(), 0.1);
  EXPECT_EQ(solved.extra["description"], read_scene(input).extra["description"]);
}

TEST(CliEquilibrium, HelpAndVersion) {
  const CommandRun help = run("--help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.output.find("equilibrium"), std::string::npos);
  const CommandRun command_help = run("equilibrium --help");
  EXPECT_EQ(command_help.exit_code, 0);
  EXPECT_NE(command_help.output.find("--output"), std::string::npos);
  const CommandRun version = run("--version");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_NE(version.output.find("voussoir " VOUSSOIR_VERSION), std::string::npos);
  EXPECT_NE(run("").exit_code, 0);
  EXPECT_NE(run("no-such-command").exit_code, 0);
}

struct BadInput {
  std::string name;
  std::string text;
  std::string expected;  // must appear in the message
};

TEST(CliEquilibrium, BadInputsFailCleanly) {
  const std::string tri = R"("vertices": [[0,0,0],[1,0,0],[0,1,0],[1,1,0]], "supports": [0])";
  const std::vector<BadInput> cases = {
      {"malformed", "{\n \"vertices\": [[0,0,0]\n \"faces\": []}", "line 3, column"},
      {"index", R"({"vertices": [[0,0,0],[1,0,0]], "edges": [[0,2]], "supports": [0], "loads": [0,1], "force_densities": [1]})",
       "edges[0][1]: index 2 is out of range"},
      {"inf", R"({"vertices": [[0,0,0],[1,0,-1e999]], "edges": [[0,1]], "supports": [0], "loads": [0,1], "force_densities": [1]})",
       "number -1e999 is not finite"},
      {"negative", R"({"vertices": [[0,0,0],[1,0,0]], "edges": [[0,1]], "supports": [0], "loads": [0,1], "force_densities": [-1]})",
       "force_densities[0]: is negative"},
      {"floating", "{" + tri + R"(, "edges": [[0,1],[2,3]], "loads": [0,1,1,1], "force_densities": [1,1]})",
       "vertices[2]: is unsupported and its connected part"},
      {"empty", R"({"vertices": [], "supports": []})", "the network is empty"},
      {"duplicate", R"({"vertices": [[0,0,0],[1,0,0]], "edges": [[0,1],[1,0]], "supports": [0], "loads": [0,1], "force_densities": [1,1]})",
       "edges[1]: duplicates the edge"},
      {"loads_length", R"({"vertices": [[0,0,0],[1,0,0]], "edges": [[0,1]], "supports": [0], "loads": [1], "force_densities": [1]})",
       "loads: has 1 entries but there are 2 vertices"},
      {"densities_length", R"({"vertices": [[0,0,0],[1,0,0]], "edges": [[0,1]], "supports": [0], "loads": [0,1], "force_densities": [1,2]})",
       "force_densities: has 2 entries but there are 1 edges"},
      {"no_support", R"({"vertices": [[0,0,0],[1,0,0]], "edges": [[0,1]], "loads": [0,1], "force_densities": [1]})",
       "supports: no vertex is supported"},
  };
  for (const BadInput& bad : cases) {
    const std::string input = write_temp(bad.name + ".json", bad.text);
    const std::string output = temp_path(bad.name + "_out.json");
    std::remove(output.c_str());
    const CommandRun result = run("equilibrium " + input + " -o " + output);
    EXPECT_EQ(result.exit_code, 2) << bad.name << ": " << result.output;
    EXPECT_NE(result.output.find(input), std::string::npos) << bad.name << ": " << result.output;
    EXPECT_NE(result.output.find(bad.expected), std::string::npos) << bad.name << ": " << result.output;
    EXPECT_NE(result.output.find("fix:"), std::string::npos) << bad.name << ": " << result.output;
    EXPECT_FALSE(exists(output)) << bad.name;
  }
}

TEST(CliEquilibrium, UnwritableOutputLeavesNothing) {
  const std::string input = std::string(VOUSSOIR_SOURCE_DIR) + "/examples/square_vault.json";
  const CommandRun result = run("equilibrium " + input + " -o /nonexistent-folder/out.json");
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("/nonexistent-folder/out.json"), std::string::npos);
}

}  // namespace
}  // namespace voussoir
