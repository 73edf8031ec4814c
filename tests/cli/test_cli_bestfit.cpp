// `voussoir bestfit` run as a command (Panozzo et al. 2013): exit codes 0, 2
// and 3 with no partial output, a PNG heightmap target read with the
// documented pixel convention, the step-limit warning on stderr, and no glog
// line from a Ceres run.

#include <gtest/gtest.h>

#include <stb/stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "core/scene_io.h"
#include "tests/support/run_voussoir.h"
#include "tests/support/temp_folder.h"

namespace voussoir {
namespace {

std::string temporary(const std::string& name) { return test_support::test_path(name); }

const char* kDome = R"json({"vertices": [], "bestfit": {
  "target": {"formula": "0.5*(1 - x^2)*(1 - y^2)"},
  "domain": {"rectangle": [-1, -1, 1, 1], "spacing": 0.25},
  "supports": {"boundary": "all"}, "max_iterations": 60}})json";

void write_text(const std::string& path, const std::string& text) { std::ofstream(path.c_str()) << text; }

int run(const std::string& arguments) { return test_support::run_voussoir("bestfit " + arguments).exit_code; }

// A vault without mirror symmetry (so a flipped axis shows), below 0.5.
double dome(double x, double y) { return 0.5 * (1 - x * x) * (1 - y * y) * (0.7 + 0.2 * y + 0.1 * x); }

// A glog line ("W1213 02:04:44.020468  3276 polynomial.cc:203] ...") or glog's banner.
bool has_glog_output(const std::string& text) {
  static const std::regex glog_line(R"((^|\n)[IWEF]\d{4,8} \d\d:\d\d:\d\d\.\d+ +\d+ [^ \]]+:\d+\])");
  return std::regex_search(text, glog_line) || text.find("before InitGoogleLogging") != std::string::npos;
}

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

// A grayscale PNG heightmap (written here with stb) through the command line:
// exit 0, the documented pixel convention (pixel (0, 0) at the top-left of
// `extent`, bilinear between pixel centres, constant beyond them,
// H = offset + scale gray / 255) at every final vertex, and exit 2 with no
// output for a missing image.
TEST(SceneBestFit, PngHeightmapTargetThroughTheCommand) {
  const int width = 24, height = 20;
  const double x0 = -1, y0 = -1, x1 = 1, y1 = 1, scale = 0.6, offset = 0.1;
  std::vector<unsigned char> gray(static_cast<size_t>(width * height));
  for (int r = 0; r < height; ++r)
    for (int c = 0; c < width; ++c) {
      const double x = x0 + (c + 0.5) * (x1 - x0) / width, y = y1 - (r + 0.5) * (y1 - y0) / height;
      gray[static_cast<size_t>(r * width + c)] = static_cast<unsigned char>(std::lround(255 * 2 * dome(x, y)));
    }
  const std::string png = temporary("dome.png"), input = temporary("png_scene.json"), output = temporary("png_out.json");
  ASSERT_TRUE(stbi_write_png(png.c_str(), width, height, 1, gray.data(), width));
  auto expected = [&](double x, double y) {
    const double column = std::clamp((x - x0) / (x1 - x0) * width - 0.5, 0.0, width - 1.0);
    const double row = std::clamp((y1 - y) / (y1 - y0) * height - 0.5, 0.0, height - 1.0);
    const int c = std::min(static_cast<int>(column), width - 2), r = std::min(static_cast<int>(row), height - 2);
    const double s = column - c, t = row - r;
    auto at = [&](int rr, int cc) { return gray[static_cast<size_t>(rr * width + cc)] / 255.0; };
    const double value = (1 - t) * ((1 - s) * at(r, c) + s * at(r, c + 1)) + t * ((1 - s) * at(r + 1, c) + s * at(r + 1, c + 1));
    return offset + scale * value;
  };
  std::ostringstream json;
  json << R"json({"vertices": [], "bestfit": {"target": {"image": ")json" << png
       << R"json(", "extent": [-1, -1, 1, 1], "height_scale": 0.6, "height_offset": 0.1},
      "domain": {"rectangle": [-1, -1, 1, 1], "spacing": 0.25}, "supports": {"boundary": "all"},
      "max_iterations": 60}})json";
  write_text(input, json.str());
  std::filesystem::remove(output);
  const auto run_result = test_support::run_voussoir("bestfit " + input + " -o " + output);
  ASSERT_EQ(run_result.exit_code, 0) << run_result.output;
  const Scene written = read_scene(output);
  EXPECT_EQ(written.report["target"].get<std::string>().rfind("image ", 0), 0u);
  const Eigen::VectorXd& targets = written.target_heights;
  ASSERT_EQ(targets.size(), written.num_vertices());
  for (Eigen::Index v = 0; v < written.num_vertices(); ++v)
    EXPECT_NEAR(targets(v), expected(written.vertices(v, 0), written.vertices(v, 1)), 1e-9) << v;
  EXPECT_LT(written.report["max_relative_residual"].get<double>(), 1e-9);
  EXPECT_LT(written.report["reciprocal_max_angle_deg"].get<double>(), 0.01);
  EXPECT_LT(written.report["hausdorff_normalized"].get<double>(), 0.05);

  // A missing image is bad input: exit 2 and nothing written.
  std::filesystem::remove(png);
  std::filesystem::remove(output);
  EXPECT_EQ(run(input + " -o " + output), 2);
  EXPECT_FALSE(std::filesystem::exists(output));
  std::filesystem::remove(input);
}

TEST(DescentStop, CommandSaysOnStderrWhenTheStepLimitWasHit) {
  const std::string input = test_support::test_path("dome.json"), output = test_support::test_path("dome_out.json");
  std::ofstream(input) << R"json({"vertices": [], "bestfit": {"target": {"formula": "0.5*(1 - x^2)*(1 - y^2)"},
      "domain": {"rectangle": [-1, -1, 1, 1], "spacing": 0.25}, "supports": {"boundary": "all"}}})json";
  const auto limited = test_support::run_voussoir("bestfit " + input + " -o " + output + " --max-iterations 2");
  ASSERT_EQ(limited.exit_code, 0) << limited.output;
  EXPECT_NE(limited.output.find("bestfit: warning: stopped at the step limit after"), std::string::npos)
      << limited.output;
  const Scene written = read_scene(output);
  EXPECT_FALSE(written.report["converged"].get<bool>());
  EXPECT_EQ(written.report["stop_reason"].get<std::string>(), "step_limit");
  std::filesystem::remove(input);
  std::filesystem::remove(output);
}

// d_H's sampling: the default is 400 divisions of the diagonal; with N the
// sampled distance lies within diagonal / N below the true one, so two
// samplings differ by at most the coarser spacing.
TEST(HausdorffDivisions, DefaultIs400AndCoarserStaysWithinItsSpacing) {
  const std::string input = temporary("divisions.json");
  write_text(input, kDome);
  auto fit = [&](const std::string& options, const std::string& name) {
    const std::string output = temporary(name);
    const auto run = test_support::run_voussoir("bestfit " + input + " -o " + output + " --max-iterations 2 " + options);
    EXPECT_EQ(run.exit_code, 0) << run.output;
    return read_scene(output).report["hausdorff_normalized"].get<double>();
  };
  const double by_default = fit("", "default.json"), fine = fit("--hausdorff-divisions 400", "d400.json");
  const double coarse = fit("--hausdorff-divisions 20", "d20.json");
  EXPECT_EQ(by_default, fine);
  EXPECT_GT(coarse, 0);
  EXPECT_LE(std::abs(coarse - fine), 1.0 / 20 * 1.05);  // the surfaces' diagonals are within 5 % of the target's
  const std::string refused = temporary("d5.json");
  EXPECT_EQ(run(input + " -o " + refused + " --hausdorff-divisions 5"), 1);
  EXPECT_FALSE(std::filesystem::exists(refused));
}

TEST(CeresDescent, CommandLineCeresRunPrintsNoGlogLines) {
  const std::string scene = std::string(VOUSSOIR_SOURCE_DIR) + "/examples/bestfit/spiral.json";
  const std::string output = test_support::test_path("ceres_descent_spiral.json");
  const test_support::CommandRun run =
      test_support::run_voussoir("bestfit '" + scene + "' -o '" + output + "' --method ceres");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_FALSE(has_glog_output(run.output)) << run.output;
  std::remove(output.c_str());
}

}  // namespace
}  // namespace voussoir
