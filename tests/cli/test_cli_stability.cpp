// `voussoir stand` and `voussoir simulate` end to end on generated block
// scenes: verdicts, the `stand` field round trip, the animated glTF (node per
// block, Khronos validator when available), and bad input (exit 2, nothing
// written).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>

#include "core/scene_io.h"
#include "core/stability/block_assembly_generators.h"
#include "tests/support/run_voussoir.h"
#include "tests/support/temp_folder.h"

namespace voussoir {
namespace {

using test_support::CommandRun;
CommandRun run(const std::string& arguments) { return test_support::run_voussoir(arguments); }
std::string temp_path(const std::string& name) { return voussoir::test_support::test_path(name); }
bool exists(const std::string& path) { return std::ifstream(path).good(); }

std::string write_blocks(const std::string& name, const BlockAssembly& blocks) {
  Scene scene;
  scene.blocks = blocks;
  const std::string path = temp_path(name);
  write_scene(scene, path);
  return path;
}

TEST(CliStability, StandWritesForcesThatBalanceTheBox) {
  const BlockAssembly box = box_on_support(1.0, 1.0, 0.5, 2000);
  const std::string input = write_blocks("box.json", box), output = temp_path("box_stand.json");
  std::remove(output.c_str());
  const CommandRun result = run("stand " + input + " -o " + output + " --load-block 1 --load 1000,0,0");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const Scene scene = read_scene(output);
  ASSERT_TRUE(scene.stand);
  EXPECT_TRUE(scene.stand->stands);
  ASSERT_EQ(scene.stand->interfaces.size(), 1u);
  const double weight = box.blocks[1].mass * 9.81;
  EXPECT_NEAR(scene.stand->interfaces[0].resultant.z(), weight, 1e-8 * weight);
  // Sliding under a horizontal load at mu W (tipping would need 2 W).
  EXPECT_NEAR(scene.stand->load_factor * 1000, 0.7 * weight, 1e-8 * weight);
  EXPECT_EQ(scene.stand->load_status, "bounded");
  EXPECT_EQ(scene.stand->smallest_friction >= 0, true);
  EXPECT_LT(scene.stand->smallest_friction, 1e-3);  // a box on a level support needs no friction
  EXPECT_TRUE(scene.report["stand"]["max_relative_residual"].get<double>() < 1e-9);
  // The field survives a read and a write.
  write_scene(scene, temp_path("box_again.json"));
  const Scene again = read_scene(temp_path("box_again.json"));
  EXPECT_EQ(again.stand->interfaces[0].corner_forces, scene.stand->interfaces[0].corner_forces);
}

// The inscribed pyramid (|f_t1| + |f_t2| <= mu f_n) lies inside the square
// one: a diagonal horizontal load slides the box at mu W / sqrt(2) instead
// of sqrt(2) mu W, and the report says which pyramid.
TEST(CliStability, InscribedPyramidIsTheStricterOne) {
  const BlockAssembly box = box_on_support(1.0, 1.0, 0.5, 2000);
  const std::string input = write_blocks("box.json", box);
  const double weight = box.blocks[1].mass * 9.81;
  for (const bool inscribed : {false, true}) {
    const std::string output = temp_path(inscribed ? "inscribed.json" : "square.json");
    const CommandRun result = run("stand " + input + " -o " + output + " --load-block 1 --load 1000,1000,0" +
                                  (inscribed ? " --inscribed-pyramid" : ""));
    ASSERT_EQ(result.exit_code, 0) << result.output;
    const Scene scene = read_scene(output);
    const double sliding = scene.stand->load_factor * 1000 * std::sqrt(2.0);
    EXPECT_NEAR(sliding, (inscribed ? 0.7 / std::sqrt(2.0) : 0.7 * std::sqrt(2.0)) * weight, 1e-7 * weight);
    EXPECT_EQ(scene.report["stand"]["friction_pyramid"], inscribed ? "inscribed" : "square");
  }
}

TEST(CliStability, NotStandingIsAResult) {
  const std::string input = write_blocks("slope.json", stack_on_slope(std::atan(0.8), 2));
  const std::string output = temp_path("slope_stand.json");
  const CommandRun result = run("stand " + input + " -o " + output + " --friction 0.7");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const Scene scene = read_scene(output);
  EXPECT_FALSE(scene.stand->stands);
  EXPECT_FALSE(scene.stand->failing_blocks.empty());
  EXPECT_NEAR(scene.stand->smallest_friction, 0.8, 2e-4);
}

TEST(CliStability, SimulateWritesAnAnimatedGlb) {
  const std::string input = write_blocks("overhang.json", overhanging_stack(3, 1.2 / 3));
  const std::string output = temp_path("overhang.glb");
  std::remove(output.c_str());
  const CommandRun result = run("simulate " + input + " -o " + output + " --seconds 1");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("falls"), std::string::npos);
  std::ifstream file(output, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 12u);
  EXPECT_EQ(bytes.substr(0, 4), "glTF");
  EXPECT_NE(bytes.find("block_0001"), std::string::npos);
  EXPECT_NE(bytes.find("block_0004"), std::string::npos);
  EXPECT_NE(bytes.find("\"rotation\""), std::string::npos);
  const std::string validator = std::string(std::getenv("HOME") ? std::getenv("HOME") : "") +
                                "/.cache/voussoir-node/validate-gltf.cjs";
  if (exists(validator)) EXPECT_EQ(std::system(("node " + validator + " " + output + " > /dev/null").c_str()), 0);
}

// The same point load as `stand --load-block 1 --load 1000,0,0` (factor mu W
// / 1000, sliding): below that factor the box holds, above it it slides.
TEST(CliStability, SimulatePointLoadSlidesTheBoxPastStandsFactor) {
  const BlockAssembly assembly = box_on_support();
  const double factor = 0.7 * assembly.blocks[1].mass * 9.81 / 1000;
  const std::string input = write_blocks("pushed_box.json", assembly);
  const std::string output = temp_path("pushed_box.glb");
  for (double share : {0.8, 1.2}) {
    const CommandRun result = run("simulate " + input + " -o " + output + " -q --seconds 1 --load-block 1 --load 1000,0,0 " +
                                  "--load-factor " + std::to_string(share * factor));
    ASSERT_EQ(result.exit_code, 0) << result.output;
    EXPECT_NE(result.output.find(share < 1 ? "simulate: stands" : "simulate: falls"), std::string::npos) << result.output;
    EXPECT_NE(result.output.find("on block 1"), std::string::npos) << result.output;
  }
}

TEST(CliStability, BadInputExitsTwoAndWritesNothing) {
  Scene empty;
  empty.vertices.resize(0, 3);
  const std::string no_blocks = temp_path("no_blocks.json");
  write_scene(empty, no_blocks);
  const std::string output = temp_path("never.json"), glb = temp_path("never.glb");
  std::remove(output.c_str());
  std::remove(glb.c_str());
  CommandRun result = run("stand " + no_blocks + " -o " + output);
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.output.find("voussoir blocks"), std::string::npos) << result.output;
  result = run("simulate " + no_blocks + " -o " + glb);
  EXPECT_EQ(result.exit_code, 2);
  const std::string box = write_blocks("box2.json", box_on_support());
  // An option's error is said of "options", a scene's error of its file.
  for (const char* mu : {"0", "-1"}) {
    for (const std::string& command : {"stand " + box + " -o " + output, "simulate " + box + " -o " + glb}) {
      result = run(command + " --friction " + mu);
      EXPECT_EQ(result.exit_code, 2);
      EXPECT_NE(result.output.find("options: friction"), std::string::npos) << result.output;
      EXPECT_EQ(result.output.find(box + ":"), std::string::npos) << result.output;
    }
  }
  // A load on the support, or half a load.
  for (const char* load : {" --load-block 0 --load 1,0,0", " --load 1,0,0", " --load-block 1 --load 1,0",
                           " --load-block 1 --load 1,0,0,", " --load-block 1 --load 1,0,0,2"}) {
    result = run("simulate " + box + " -o " + glb + load);
    EXPECT_EQ(result.exit_code, 2) << load;
    EXPECT_NE(result.output.find("load"), std::string::npos) << result.output;
  }
  BlockAssembly floating = box_on_support();
  floating.interfaces.clear();
  const std::string floating_path = write_blocks("floating.json", floating);
  result = run("stand " + floating_path + " -o " + output);
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.output.find(floating_path + ": blocks.blocks[1]"), std::string::npos) << result.output;
  BlockAssembly sunk = box_on_support();
  for (int p = 8; p < 16; ++p) sunk.points(p, 2) -= 0.2;
  result = run("simulate " + write_blocks("sunk.json", sunk) + " -o " + glb);
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.output.find("overlap"), std::string::npos) << result.output;
  EXPECT_FALSE(exists(output));
  EXPECT_FALSE(exists(glb));
}

// The simulation's times out of range: exit 2, the option and its range named,
// nothing written. A step longer than the time simulated ran one step of
// it; one so short that the run takes more than 1e7 steps ran for hours (its
// time stops advancing below the step's round-off). Times <= 0 the command
// line's parser refuses, naming the option: a usage error (exit 1, docs/cli.md).
TEST(CliStability, SimulateTimesOutOfRangeAreRefused) {
  const std::string box = write_blocks("box_times.json", box_on_support()), glb = temp_path("never_times.glb");
  std::remove(glb.c_str());
  for (const char* times : {"--seconds 1 --time-step 2", "--seconds 3 --time-step 1e-9", "--time-step 1e-300"}) {
    const CommandRun result = run("simulate " + box + " -o " + glb + " -q " + times);
    EXPECT_EQ(result.exit_code, 2) << times << ": " << result.output;
    EXPECT_NE(result.output.find("options: time step: "), std::string::npos) << times << ": " << result.output;
    EXPECT_NE(result.output.find("--time-step"), std::string::npos) << times << ": " << result.output;
    EXPECT_FALSE(exists(glb)) << times;
  }
  for (const char* times : {"--time-step 0", "--time-step -1", "--seconds 0", "--seconds -2"}) {
    const CommandRun result = run("simulate " + box + " -o " + glb + " -q " + times);
    EXPECT_EQ(result.exit_code, 1) << times << ": " << result.output;
    const std::string option = std::string(times).substr(0, std::string(times).find(' '));
    EXPECT_NE(result.output.find(option), std::string::npos) << times << ": " << result.output;
    EXPECT_FALSE(exists(glb)) << times;
  }
  // The scene's thickness below 0 (0: the thinnest block's extent).
  BlockAssembly thin = box_on_support();
  thin.thickness = -0.1;
  const std::string thin_path = write_blocks("negative_thickness.json", thin);
  const CommandRun result = run("simulate " + thin_path + " -o " + glb + " -q");
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find(thin_path + ": blocks.thickness: is -0.1"), std::string::npos) << result.output;
  EXPECT_FALSE(exists(glb));
}

}  // namespace
}  // namespace voussoir
