// The typed network fields (`force_diagram`, `boundary`, `segments`,
// `initial_triangles`, `target_heights`; core/scene_fields.h) end to end:
// a wrong type or size in any of them is refused by every command that reads
// the scene, with exit code 2, the file and the element named, and nothing
// written.

#include <gtest/gtest.h>

#include <fstream>

#include "tests/support/run_voussoir.h"
#include "tests/support/temp_folder.h"

namespace voussoir {
namespace {

using test_support::CommandRun;

std::string temp_path(const std::string& name) { return voussoir::test_support::test_path(name); }

// A supported square around one free vertex, with weights, loads and force
// densities, so every command below accepts it as it is.
std::string scene_with(const std::string& field) {
  return R"({"vertices": [[0,0,0],[1,0,0],[1,1,0],[0,1,0],[0.5,0.5,0]],
  "faces": [[0,1,4],[1,2,4],[2,3,4],[3,0,4]], "supports": [0,1,2,3],
  "loads": [0,0,0,0,1], "force_densities": [1,1,1,1,1,1,1,1], "weights": [0,0,0,0,0.01], )" +
         field + "}";
}

TEST(CliSceneFields, WrongTypesExitTwoNamingTheElement) {
  const std::vector<std::pair<std::string, std::string>> fields = {
      {R"("force_diagram": [1, 2])", "force_diagram"},
      {R"("force_diagram": {"vertices": [[0, 0]], "edges": [[0, 0]]})", "force_diagram.edges"},
      {R"("boundary": {"outer": "all"})", "boundary.outer"},
      {R"("segments": [{"vertices": [0, 1], "a": "up", "b": 0, "h": 0}])", "segments[0].a"},
      {R"("segments": {"vertices": [0, 1]})", "segments"},
      {R"("initial_triangles": [[0, 1, 99]])", "initial_triangles[0][2]"},
      {R"("target_heights": [1, 2])", "target_heights"},
  };
  const std::vector<std::string> commands = {"equilibrium", "from-weights", "weights-from-reciprocal", "horizontal",
                                             "render"};
  for (size_t k = 0; k < fields.size(); ++k) {
    const std::string input = temp_path("bad_" + std::to_string(k) + ".json");
    std::ofstream(input) << scene_with(fields[k].first);
    for (const std::string& command : commands) {
      SCOPED_TRACE(command + " on " + fields[k].first);
      const std::string output = temp_path("out" + std::string(command == "render" ? ".png" : ".json"));
      std::remove(output.c_str());
      const CommandRun result = test_support::run_voussoir(command + " " + input + " -o " + output);
      EXPECT_EQ(result.exit_code, 2) << result.output;
      EXPECT_NE(result.output.find(input + ": " + fields[k].second + ":"), std::string::npos) << result.output;
      EXPECT_NE(result.output.find("fix:"), std::string::npos) << result.output;
      EXPECT_FALSE(std::ifstream(output).good());
    }
  }
}

}  // namespace
}  // namespace voussoir
