// The libFuzzer harnesses (tests/fuzz/) run in the ordinary build on every
// input they have failed on (tests/fuzz/regressions/<harness>/, one file per
// finding, named after what it found) and on their seeds (every scene in
// examples/ and tests/data/; the mesh and image targets there): each input
// must parse or be refused with InputError, and parsed scenes must write and
// read back to the same text. A harness aborts on anything else; that the
// hostile mesh headers (huge counts) here are refused, not allocated, is
// issue 18's size check. The commands' harness runs in process under
// libFuzzer; here its inputs run through the voussoir executable, which must
// end with exit code 0-3 (never 4, an internal error, nor a signal).

#define VOUSSOIR_FUZZ_NO_ENTRY
#include "tests/fuzz/fuzz_scene_reader.cpp"
#include "tests/fuzz/fuzz_target_readers.cpp"
#include "tests/fuzz/fuzz_compas_reader.cpp"
#include "tests/fuzz/command_input.h"
#include "tests/support/run_voussoir.h"
#include "tests/support/temp_folder.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

namespace {

namespace fs = std::filesystem;
const fs::path kRoot = VOUSSOIR_SOURCE_DIR;

std::vector<uint8_t> bytes_of(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<fs::path> files_in(const fs::path& folder, const std::vector<std::string>& extensions, bool recursive) {
  std::vector<fs::path> files;
  if (!fs::is_directory(folder)) return files;
  auto take = [&](const fs::directory_entry& entry) {
    if (!entry.is_regular_file()) return;
    const std::string extension = entry.path().extension().string();
    if (extensions.empty() || std::find(extensions.begin(), extensions.end(), extension) != extensions.end())
      files.push_back(entry.path());
  };
  if (recursive)
    for (const auto& entry : fs::recursive_directory_iterator(folder)) take(entry);
  else
    for (const auto& entry : fs::directory_iterator(folder)) take(entry);
  std::sort(files.begin(), files.end());
  return files;
}

TEST(FuzzRegressions, SceneReaderOnSeedsAndFindings) {
  std::vector<fs::path> inputs = files_in(kRoot / "examples", {".json"}, true);
  for (const auto& path : files_in(kRoot / "tests" / "data", {".json"}, false)) inputs.push_back(path);
  const size_t seeds = inputs.size();
  for (const auto& path : files_in(kRoot / "tests" / "fuzz" / "regressions" / "scene_reader", {}, false))
    inputs.push_back(path);
  ASSERT_GT(seeds, 20u);
  for (const auto& path : inputs) {
    SCOPED_TRACE(path.string());
    const std::vector<uint8_t> data = bytes_of(path);
    EXPECT_EQ(fuzz_scene_reader(data.data(), data.size()), 0);
  }
}

TEST(FuzzRegressions, TargetReadersOnSeedsAndFindings) {
  // Seeds carry the reader byte first: 0 OBJ, 1 PLY, 2 OFF, 3 PNG, 4 formula.
  std::vector<std::vector<uint8_t>> inputs;
  const std::vector<std::pair<std::string, uint8_t>> readers = {{".obj", 0}, {".ply", 1}, {".off", 2}, {".png", 3}};
  for (const auto& path : files_in(kRoot / "tests" / "data", {".obj", ".ply", ".off", ".png"}, true))
    for (const auto& [extension, byte] : readers)
      if (path.extension() == extension) {
        std::vector<uint8_t> data = bytes_of(path);
        data.insert(data.begin(), byte);
        inputs.push_back(std::move(data));
      }
  const std::vector<std::pair<uint8_t, std::string>> meshes = {
      {0, "v 0 0 0\nv 1 0 0\nv 1 1 1\nv 0 1 0\nf 1 2 3\nf 1 3 4\n"},
      {0, "v 0 0 0\nv 1 0 0\nf 1 2 7\n"},
      {1, "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
          "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 1\n3 0 1 2\n"},
      {1, "ply\nformat ascii 1.0\nelement vertex 99999999999\nend_header\n"},
      {2, "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 1\n0 1 0\n3 0 1 2\n3 0 2 3\n"},
      {2, "OFF\n2000000000 2000000000 0\n"},
      {3, "\x89PNG\r\n\x1a\n"}};
  for (const auto& [reader, text] : meshes) {
    std::vector<uint8_t> data{reader};
    data.insert(data.end(), text.begin(), text.end());
    inputs.push_back(std::move(data));
  }
  for (const std::string formula : {"1 - x^2 - y^2", "sin(x) * cos(y)", "x +", "z", "1/0", "sqrt(-1)"}) {
    std::vector<uint8_t> data{4};
    data.insert(data.end(), formula.begin(), formula.end());
    inputs.push_back(std::move(data));
  }
  for (const auto& path : files_in(kRoot / "tests" / "fuzz" / "regressions" / "target_readers", {}, false))
    inputs.push_back(bytes_of(path));
  for (const auto& data : inputs) EXPECT_EQ(fuzz_target_readers(data.data(), data.size()), 0);
}

TEST(FuzzRegressions, CompasReaderOnSeedsAndFindings) {
  std::vector<fs::path> inputs = files_in(kRoot / "tests" / "data" / "compas", {".json"}, false);
  ASSERT_GT(inputs.size(), 8u);
  for (const auto& path : files_in(kRoot / "tests" / "fuzz" / "regressions" / "compas_reader", {}, false))
    inputs.push_back(path);
  for (const auto& path : inputs) {
    SCOPED_TRACE(path.string());
    const std::vector<uint8_t> data = bytes_of(path);
    EXPECT_EQ(fuzz_compas_reader(data.data(), data.size()), 0);
  }
}

// The seeds of fuzz_commands (tests/fuzz/command_seeds.txt) as fuzz inputs.
std::vector<std::pair<std::string, std::vector<uint8_t>>> command_seeds() {
  std::vector<std::pair<std::string, std::vector<uint8_t>>> seeds;
  std::ifstream list(kRoot / "tests" / "fuzz" / "command_seeds.txt");
  std::string line;
  while (std::getline(list, line)) {
    if (line.empty() || line[0] == '#') continue;
    const size_t bar = line.find('|'), second = line.find('|', bar + 1);
    const std::string name = line.substr(0, bar), options = line.substr(bar + 1, second - bar - 1);
    const std::string scene = line.substr(second + 1);
    const int index = voussoir::fuzz::command_index(name);
    EXPECT_GE(index, 0) << line;
    std::vector<uint8_t> data{static_cast<uint8_t>(index)};
    data.insert(data.end(), options.begin(), options.end());
    data.push_back(0);
    if (!scene.empty()) {
      const std::vector<uint8_t> bytes = bytes_of(kRoot / scene);
      EXPECT_FALSE(bytes.empty()) << scene;
      data.insert(data.end(), bytes.begin(), bytes.end());
    }
    seeds.emplace_back(line, std::move(data));
  }
  return seeds;
}

// The harness's caps: fuzzed counts replaced, large scenes skipped.
TEST(FuzzRegressions, CommandInputsAreCapped) {
  auto decode = [](const std::string& command, const std::string& options, const std::string& scene) {
    std::string bytes(1, static_cast<char>(voussoir::fuzz::command_index(command)));
    bytes += options + '\0' + scene;
    return voussoir::fuzz::decode_command_input(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(), "in.json",
                                                "out");
  };
  const auto bestfit = decode("bestfit", "--hausdorff-divisions 4000 --max-iterations=900 --measure plan", "{}");
  ASSERT_NE(bestfit.command, nullptr);
  EXPECT_EQ(bestfit.words, (std::vector<std::string>{"bestfit", "in.json", "-o", "out/out.json", "--measure", "plan",
                                                      "--max-iterations", "2", "--spacing", "0.5",
                                                      "--hausdorff-divisions", "20"}));
  auto grid = [](const std::string& cells) {
    return R"({"bestfit": {"domain": {"rectangle": [0, 0, 1, 1], "cells": [)" + cells + "]}}}";
  };
  EXPECT_NE(decode("bestfit", "", grid("16, 16")).command, nullptr);
  EXPECT_EQ(decode("bestfit", "", grid("17, 16")).command, nullptr);
  EXPECT_EQ(decode("bestfit", "", R"({"bestfit": {"domain": {"rectangle": [0, 0, 13, 1], "spacing": 0.5}}})").command,
            nullptr);
  std::string vertices = "[0,0,0]";
  for (int v = 1; v < 501; ++v) vertices += ",[0,0,0]";
  EXPECT_EQ(decode("equilibrium", "", R"({"vertices": [)" + vertices + "]}").command, nullptr);
  EXPECT_NE(decode("equilibrium", "", std::string(100000, '[')).command, nullptr);  // not JSON: run as it is
}

TEST(FuzzRegressions, CommandsOnSeedsAndFindings) {
  std::vector<std::pair<std::string, std::vector<uint8_t>>> inputs = command_seeds();
  ASSERT_GT(inputs.size(), 20u);
  for (const auto& path : files_in(kRoot / "tests" / "fuzz" / "regressions" / "commands", {}, false))
    inputs.emplace_back(path.string(), bytes_of(path));
  const std::string folder = voussoir::test_support::test_folder();
  const std::string input = folder + "/in.json", log = folder + "/log.txt";
  int succeeded = 0;
  for (const auto& [name, data] : inputs) {
    const voussoir::fuzz::DecodedInput decoded =
        voussoir::fuzz::decode_command_input(data.data(), data.size(), input, folder);
    ASSERT_NE(decoded.command, nullptr) << name;
    std::ofstream(input, std::ios::binary) << decoded.scene;
    const int code = voussoir::test_support::wait_voussoir(voussoir::test_support::start_voussoir(decoded.words, log));
    std::ifstream in(log);
    const std::string output{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    EXPECT_TRUE(code >= 0 && code <= 3) << name << ": exit " << code << "\n" << output;
    succeeded += code == 0;
  }
  // Most seeds are commands that work: the fuzzer starts from real runs.
  EXPECT_GE(succeeded, 18) << "of " << inputs.size();
}

}  // namespace
