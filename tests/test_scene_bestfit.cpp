// The `voussoir bestfit` job and command: output fields, report figures,
// failures as exit codes with no output file.

#include "core/bestfit/scene_bestfit.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "core/input_error.h"
#include "core/scene_io.h"
#include "tests/support/run_voussoir.h"

namespace voussoir {
namespace {

std::string temporary(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("voussoir_test_scene_bestfit_" + name)).string();
}

const char* kDome = R"json({"vertices": [], "bestfit": {
  "target": {"formula": "0.5*(1 - x^2)*(1 - y^2)"},
  "domain": {"rectangle": [-1, -1, 1, 1], "spacing": 0.25},
  "supports": {"boundary": "all"}, "max_iterations": 60}})json";

TEST(SceneBestFit, WritesSurfaceDiagramsAndReport) {
  Scene scene = parse_scene(kDome, "dome.json");
  const BestFitResult result = solve_scene_bestfit(scene, "dome.json");
  ASSERT_TRUE(result.success);
  EXPECT_EQ(scene.force_densities.size(), scene.num_edges());
  EXPECT_EQ(scene.extra["target_heights"].size(), static_cast<size_t>(scene.num_vertices()));
  const auto& diagram = scene.extra["force_diagram"];
  EXPECT_EQ(diagram["edges"].size(), static_cast<size_t>(scene.num_edges()));
  for (Eigen::Index e = 0; e < scene.num_edges(); ++e) {
    const bool supported_edge = std::count(scene.supports.begin(), scene.supports.end(), scene.edges(e, 0)) &&
                                std::count(scene.supports.begin(), scene.supports.end(), scene.edges(e, 1));
    EXPECT_EQ(diagram["edges"][e][0].get<int>() < 0, supported_edge);
    EXPECT_GE(scene.force_densities(e), 0);
  }
  for (const char* key : {"hausdorff_normalized", "max_relative_residual", "reciprocal_max_angle_deg", "iterations", "seconds"})
    EXPECT_TRUE(scene.report.contains(key)) << key;
  EXPECT_LT(scene.report["hausdorff_normalized"].get<double>(), 0.02);
  EXPECT_LT(scene.report["max_relative_residual"].get<double>(), 1e-8);
  // Round trip through the file format.
  const Scene again = parse_scene(scene_to_json_text(scene), "out.json");
  EXPECT_EQ(again.num_vertices(), scene.num_vertices());
}

TEST(SceneBestFit, MissingBlockAndBadTargetAreInputErrors) {
  Scene plain = parse_scene(R"json({"vertices": []})json", "plain.json");
  EXPECT_THROW(solve_scene_bestfit(plain, "plain.json"), InputError);
  Scene bad = parse_scene(R"json({"vertices": [], "bestfit": {"target": {"formula": "x +"},
      "domain": {"rectangle": [0, 0, 1, 1], "spacing": 0.3}, "supports": {"boundary": "all"}}})json", "bad.json");
  EXPECT_THROW(solve_scene_bestfit(bad, "bad.json"), InputError);
}

void write_text(const std::string& path, const std::string& text) { std::ofstream(path.c_str()) << text; }

int run(const std::string& arguments) { return test_support::run_voussoir("bestfit " + arguments).exit_code; }

TEST(SceneBestFit, CommandExitCodesAndNoPartialOutput) {
  const std::string input = temporary("dome.json"), output = temporary("dome_out.json");
  write_text(input, kDome);
  std::filesystem::remove(output);
  EXPECT_EQ(run(input + " -o " + output), 0);
  EXPECT_TRUE(std::filesystem::exists(output));
  const Scene written = read_scene(output);
  EXPECT_GT(written.num_vertices(), 0);

  // No support at all: bad input (2), nothing written.
  const std::string unsupported = temporary("unsupported.json"), unsupported_out = temporary("unsupported_out.json");
  write_text(unsupported, R"json({"vertices": [], "bestfit": {"target": {"formula": "0.3"},
      "domain": {"rectangle": [0, 0, 1, 1], "spacing": 0.3}}})json");
  std::filesystem::remove(unsupported_out);
  EXPECT_EQ(run(unsupported + " -o " + unsupported_out), 2);
  EXPECT_FALSE(std::filesystem::exists(unsupported_out));

  // A hanging target (below its supports) cannot stand in compression: 3.
  const std::string hanging = temporary("hanging.json"), hanging_out = temporary("hanging_out.json");
  write_text(hanging, R"json({"vertices": [], "bestfit": {"target": {"formula": "-0.5*(1-x^2)*(1-y^2)"},
      "domain": {"rectangle": [-1, -1, 1, 1], "spacing": 0.3}, "supports": {"boundary": "all"}}})json");
  std::filesystem::remove(hanging_out);
  EXPECT_EQ(run(hanging + " -o " + hanging_out), 3);
  EXPECT_FALSE(std::filesystem::exists(hanging_out));
  // A straight, level open edge between two supports (y = 1 of a square held
  // on its other three sides): exit 3 and no output by default; with
  // --allow-approximate the closest surface is written, labelled approximate.
  const std::string straight = temporary("straight.json"), straight_out = temporary("straight_out.json");
  write_text(straight, R"json({"vertices": [], "bestfit": {"target": {"formula": "0.5*(1-x^2)*(1-y^2)"},
      "domain": {"rectangle": [-1, -1, 1, 1], "cells": [6, 6]}, "max_iterations": 60,
      "supports": {"segments": [[[-1, 1], [-1, -1], [1, -1], [1, 1]]]}}})json");
  std::filesystem::remove(straight_out);
  EXPECT_EQ(run(straight + " -o " + straight_out), 3);
  EXPECT_FALSE(std::filesystem::exists(straight_out));
  EXPECT_EQ(run(straight + " -o " + straight_out + " --allow-approximate"), 0);
  ASSERT_TRUE(std::filesystem::exists(straight_out));
  const Scene approximate = read_scene(straight_out);
  EXPECT_EQ(approximate.report["status"].get<std::string>().rfind("approximate: target cannot stand", 0), 0u);
  EXPECT_EQ(approximate.report["straight_open_edge_vertices"].get<int>(), 5);
  for (const auto& path : {input, output, unsupported, hanging, straight, straight_out}) std::filesystem::remove(path);
}

}  // namespace
}  // namespace voussoir
