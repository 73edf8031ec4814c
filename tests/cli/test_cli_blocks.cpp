// `voussoir blocks` end to end on the barrel vault example: both patterns
// written with their sliding-chain counts, and bad input (exit code 2, the
// fix in the message, no output file).

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "core/scene_io.h"
#include "tests/support/run_voussoir.h"
#include "tests/support/temp_folder.h"

namespace voussoir {
namespace {

const std::string kExample = std::string(VOUSSOIR_SOURCE_DIR) + "/examples/blocks/barrel_vault.json";

std::string temp_path(const std::string& name) { return voussoir::test_support::test_path(name); }
bool exists(const std::string& path) { return std::ifstream(path).good(); }

TEST(CliBlocks, WritesBothPatternsOfTheBarrelVault) {
  for (const std::string pattern : {"staggered", "quads"}) {
    const std::string output = temp_path(pattern + ".json");
    std::remove(output.c_str());
    const auto run = test_support::run_voussoir("blocks " + kExample + " -o " + output + " --quads form-diagram --thickness 0.2 --pattern " +
                                                pattern + " --density 2.4");
    ASSERT_EQ(run.exit_code, 0) << run.output;
    const Scene scene = read_scene(output);
    ASSERT_TRUE(scene.blocks.has_value());
    EXPECT_EQ(scene.blocks->pattern, pattern);
    EXPECT_DOUBLE_EQ(scene.blocks->thickness, 0.2);
    const auto& report = scene.report["blocks"];
    EXPECT_EQ(report["blocks"].get<int>(), static_cast<int>(scene.blocks->blocks.size()));
    EXPECT_NEAR(report["volume_ratio"].get<double>(), 1.0, 0.01);
    double mass = 0;
    for (const auto& block : scene.blocks->blocks) mass += block.mass;
    EXPECT_NEAR(mass, 2.4 * report["total_volume"].get<double>(), 1e-9);
    EXPECT_EQ(report["sliding_chains"].get<int>(), pattern == "staggered" ? 0 : 14);
    EXPECT_NE(run.output.find("sliding chains"), std::string::npos);
  }
}

TEST(CliBlocks, BadInputExitsTwoAndWritesNothing) {
  const std::string output = temp_path("bad.json");
  std::remove(output.c_str());
  struct Case {
    std::string arguments, expected;
  };
  const std::string flat = std::string(VOUSSOIR_SOURCE_DIR) + "/examples/circular_vault.json";
  for (const Case& c : {Case{kExample + " --thickness 0", "> 0"}, Case{kExample + " --thickness -1", "> 0"},
                        Case{kExample + " --thickness 4", "use a thickness <= "},
                        Case{flat, "run `voussoir bestfit`"}}) {
    const auto run = test_support::run_voussoir("blocks " + c.arguments + " -o " + output);
    EXPECT_EQ(run.exit_code, 2) << c.arguments << "\n" << run.output;
    EXPECT_NE(run.output.find(c.expected), std::string::npos) << run.output;
    EXPECT_FALSE(exists(output)) << c.arguments;
  }
}

}  // namespace
}  // namespace voussoir
