// `voussoir smooth | remesh | edit` (Liu et al. 2013 Sec. 4-5) run as
// commands on the processing examples: exit codes 0, 2 and 3, nothing written
// when refused, and bad faces and vertices named with the file and the fix.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/scene_io.h"
#include "tests/support/run_voussoir.h"
#include "tests/support/temp_folder.h"

namespace voussoir {
namespace {

const std::string examples = std::string(VOUSSOIR_SOURCE_DIR) + "/examples/processing/";

int run(const std::string& arguments) { return test_support::run_voussoir(arguments).exit_code; }

TEST(ProcessingCommands, SmoothRemeshEditAndRefusal) {
  const std::filesystem::path dir = test_support::test_path("");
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
  const std::filesystem::path dir = test_support::test_path("");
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
  const std::string out = test_support::test_path("out.json");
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
