// Hostile input end to end (issue 18): one parameterised suite per class of
// failure found by the hostile corpus, each case named in the test list:
//   Crash            a segmentation fault or `internal error` (exit 4)
//   BadInputAccepted bad input that a command took and wrote a result for
//   Unsolved         a result whose own residual check fails, written as success
//   Unresolved       weight edits beyond what double precision resolves (exit 3 on main)
//   OutputPath       output paths that are not regular files, long names
//   OptionRange      option values out of range (a usage error, exit 1)
//   InputPath        an input path that is a folder
// A refused case must exit 2 (3 for Unsolved), name the file and the element,
// give a fix, and write nothing. VOUSSOIR_TEST_BINARY=PATH runs them against
// another build (e.g. main's, to see which it fails; tests/support/run_voussoir.h).

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include "tests/support/run_voussoir.h"
#include "tests/support/temp_folder.h"

namespace voussoir {
namespace {

namespace fs = std::filesystem;

// A supported square around one free vertex, with weights, loads and force
// densities, so every command below accepts it as it is; `field` adds members.
std::string square(const std::string& field = "", const std::string& force_densities = "[1,1,1,1,1,1,1,1]") {
  return R"({"vertices": [[0,0,0],[1,0,0],[1,1,0],[0,1,0],[0.5,0.5,0]],
  "faces": [[0,1,4],[1,2,4],[2,3,4],[3,0,4]], "supports": [0,1,2,3],
  "loads": [0,0,0,0,1], "force_densities": )" +
         force_densities + R"(, "weights": [0,0,0,0,0.01])" + (field.empty() ? "" : ", " + field) + "}";
}

// A best-fit scene over the unit square with `domain` and `options` (members of the block).
std::string bestfit_scene(const std::string& domain, const std::string& options = "") {
  return R"({"vertices": [], "bestfit": {"target": {"formula": "1 - x^2 - y^2"}, "supports": {"boundary": "all"},
  "domain": )" + domain + (options.empty() ? "" : ", " + options) + "}}";
}

// A scene of one boundary segment with its point (a, b), for `edit --segment-point`.
std::string segment_scene() {
  return R"({"vertices": [[0,0,0],[1,0,0],[1,1,0],[0,1,0],[0.5,0.5,0],[0.5,1,0]],
  "supports": [0,1,2,3], "loads": [0,0,0,0,1,0], "weights": [0,0,0,0,0.01,0],
  "segments": [{"vertices": [2,5,3], "a": 0.5, "b": 1.5, "h": 0}]})";
}

// The text of a file of the project (an example scene).
std::string project_file(const std::string& path) {
  std::ifstream in(std::string(VOUSSOIR_SOURCE_DIR) + "/" + path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::string nested(int depth) { return std::string(depth, '[') + std::string(depth, ']'); }

enum class Setup { None, FifoAtOutput, FolderAtInput };

struct HostileCase {
  std::string name;     // the case's name in the test list
  std::string command;  // the command, then its options; the input and -o follow
  std::string input;    // the text of the input scene
  std::string output;   // output name in the case's folder ("" for none)
  int exit_code;        // 2 bad input, 3 numerical failure, 0 success
  std::string element;  // the element the message names after "IN.json: " ("" when the file is not the culprit)
  std::string message;  // text the message must hold besides
  Setup setup = Setup::None;
};

std::ostream& operator<<(std::ostream& out, const HostileCase& c) { return out << c.name; }

std::string case_name(const testing::TestParamInfo<HostileCase>& info) { return info.param.name; }

class HostileInput : public testing::TestWithParam<HostileCase> {
 protected:
  void SetUp() override {
    dir_ = test_support::test_folder();
    unsetenv("DISPLAY");  // `view` falls back to its headless output
  }

  void run_case() {
    const HostileCase& c = GetParam();
    const std::string input = dir_ + "/in.json";
    if (c.setup == Setup::FolderAtInput) ASSERT_TRUE(fs::create_directory(input));
    else std::ofstream(input) << c.input;
    const std::string output = dir_ + "/" + c.output;
    if (c.setup == Setup::FifoAtOutput) ASSERT_EQ(mkfifo(output.c_str(), 0600), 0);
    const std::set<std::string> before = names_in_folder();
    const size_t space = c.command.find(' ');
    const std::string arguments = c.command.substr(0, space) + " " + input +
                                  (space == std::string::npos ? "" : c.command.substr(space)) +
                                  (c.output.empty() ? "" : " -o " + output);
    const test_support::CommandRun run = test_support::run_voussoir(arguments);
    EXPECT_EQ(run.exit_code, c.exit_code) << run.output;
    EXPECT_EQ(run.output.find("internal error"), std::string::npos) << run.output;
    if (!c.element.empty()) EXPECT_NE(run.output.find(input + ": " + c.element + ":"), std::string::npos) << run.output;
    if (!c.message.empty()) EXPECT_NE(run.output.find(c.message), std::string::npos) << run.output;
    if (c.exit_code == 0) {
      EXPECT_TRUE(fs::is_regular_file(output)) << run.output;
      return;
    }
    if (c.exit_code == 2) EXPECT_NE(run.output.find("fix:"), std::string::npos) << run.output;
    EXPECT_EQ(names_in_folder(), before) << "a failed run wrote a file: " << run.output;
    if (c.setup == Setup::FifoAtOutput) EXPECT_TRUE(fs::is_fifo(output));
  }

 private:
  std::set<std::string> names_in_folder() const {
    std::set<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir_)) names.insert(entry.path().filename().string());
    return names;
  }
  std::string dir_;
};

TEST_P(HostileInput, RefusedOrSolvedAsStated) { run_case(); }

// Segmentation faults and exit 4 on main.
std::vector<HostileCase> crash_cases() {
  const std::string deep = R"("deep": )" + nested(100000);
  std::string object_chain;
  for (int k = 0; k < 3000; ++k) object_chain += R"({"a": )";
  object_chain += "1" + std::string(3000, '}');
  const std::string nesting = "nest deeper than 1024 levels";
  return {
      {"DeepArrayEquilibrium", "equilibrium", square(deep), "out.json", 2, "line 3, column 1121", nesting},
      {"DeepArrayFromWeights", "from-weights", square(deep), "out.json", 2, "line 3, column 1121", nesting},
      {"DeepArrayRender", "render", square(deep), "out.png", 2, "line 3, column 1121", nesting},
      {"DeepObjectEquilibrium", "equilibrium", square(R"("deep": )" + object_chain), "out.json", 2, "line 3, column 6236",
       nesting},
      {"DeepReportEquilibrium", "equilibrium", square(R"("report": {"x": )" + nested(5000) + "}"), "out.json", 2,
       "line 3, column 1128", nesting},
      {"EditSegmentPointNoCoordinates", "edit --segment-point 0:", segment_scene(), "out.json", 2, "",
       "--segment-point: 0:: needs at least 1 point"},
      {"EditSegmentPointNoCoordinatesKeepTopology", "edit --keep-topology --segment-point 0:", segment_scene(),
       "out.json", 2, "", "--segment-point: 0:: needs at least 1 point"},
      {"EditSegmentPointIndexText", "edit --segment-point x:0,0", segment_scene(), "out.json", 2, "",
       "is not K:A,B with K a segment index"},
      {"EditSegmentPointIndexBeyondInt", "edit --segment-point 99999999999:0,0", segment_scene(), "out.json", 2, "",
       "is not K:A,B with K a segment index"},
      {"EditSegmentPointThreeCoordinates", "edit --segment-point 0:1,2,3", segment_scene(), "out.json", 2, "",
       "'1,2,3' is not a point 'x,y'"},
      {"RenderSize16384Square", "render --size 16384x16384", square(), "out.png", 2, "",
       "more than 134217728 pixels"},
      {"DeepArrayImportCompas", "import-compas",
       R"({"dtype": "compas_tna.diagrams/FormDiagram", "data": )" + nested(100000) + "}", "out.json", 2,
       "line 1, column 1077", nesting},
      {"ViewHeadlessFallbackUncreatable", "view --headless-fallback /proc/voussoir-none/views", square(), "", 2, "",
       "/proc/voussoir-none/views: --headless-fallback: cannot be made a folder"},
  };
}
INSTANTIATE_TEST_SUITE_P(Crash, HostileInput, testing::ValuesIn(crash_cases()), case_name);

// Bad input that main accepted (exit 0, a result written) or refused as a numerical failure.
std::vector<HostileCase> accepted_cases() {
  const std::string square_outer = "[[-1,-1],[1,-1],[1,1],[-1,1]]";
  return {
      {"BestfitRectangleInverted", "bestfit", bestfit_scene(R"({"rectangle": [1, 1, -1, -1], "spacing": 0.5})"),
       "out.json", 2, "bestfit.domain.rectangle", "needs x0 < x1 and y0 < y1"},
      {"BestfitToleranceNegative", "bestfit",
       bestfit_scene(R"({"rectangle": [-1, -1, 1, 1], "spacing": 0.5})", R"("tolerance_deg": -1)"), "out.json", 2,
       "bestfit.tolerance_deg", "must be > 0"},
      {"BestfitOuterCollinear", "bestfit", bestfit_scene(R"({"outer": [[0,0],[1,0],[2,0]], "spacing": 0.25})"),
       "out.json", 2, "bestfit.domain.outer", "has no area"},
      {"FromWeightsBoundaryCollinear", "from-weights", square(R"("boundary": {"outer": [0, 4, 2]})"), "out.json", 2,
       "boundary.outer", "has no area"},
      {"FromWeightsBoundarySelfIntersecting", "from-weights", square(R"("boundary": {"outer": [0, 2, 1, 3]})"),
       "out.json", 2, "boundary.outer", "crosses itself"},
      {"FromWeightsHoleIsOuterLoop", "from-weights", square(R"("boundary": {"outer": [0,1,2,3], "holes": [[0,1,2,3]]})"),
       "out.json", 2, "boundary.outer and boundary.holes[0]", "cross or touch"},
      {"FromWeightsHoleOutside",
       "from-weights",
       R"({"vertices": [[0,0,0],[1,0,0],[1,1,0],[0,1,0],[0.5,0.5,0],[5,5,0],[6,5,0],[6,6,0]],
       "supports": [0,1,2,3], "loads": [0,0,0,0,1,0,0,0], "weights": [0,0,0,0,0,0,0,0],
       "boundary": {"outer": [0,1,2,3], "holes": [[5,6,7]]}})",
       "out.json", 2, "boundary.holes[0]", "lies outside boundary.outer"},
      // A convex outer loop that leaves a vertex out: CGAL triangulated the whole hull and wrote this loop.
      {"FromWeightsConvexOuterLeavesVertexOut", "from-weights", square(R"("boundary": {"outer": [0, 1, 2]})"),
       "out.json", 2, "vertices[3]", "lies outside the domain"},
      {"EditFeatureOnePoint", "edit --feature 0.5,0.5 --change 0.01", square(), "out.json", 2, "",
       "--feature: 0.5,0.5: needs at least 2 point(s)"},
      {"WeightsFromReciprocalCircumcenterNan", "weights-from-reciprocal --circumcenter nan 0", square(), "out.json", 2,
       "--circumcenter", "is not two finite numbers"},
      {"WeightsFromReciprocalFixedVertexOutOfRange", "weights-from-reciprocal --fixed-vertex 99", square(), "out.json",
       2, "--fixed-vertex", "give a vertex index from 0 to 4"},
      {"RenderSizeTrailingText", "render --size 64x64junk", square(), "out.png", 2, "", "is not WIDTHxHEIGHT"},
      // Weight changes beyond 1e3 x the squared plan diagonal (2 here): taken on main.
      {"EditChange1e100", "edit --vertex 4 --change 1e100", square(), "out.json", 2, "--change",
       "1e+100 is beyond +-2000"},
      {"EditChange1e10KeepTopology", "edit --vertex 4 --change 1e10 --keep-topology", square(), "out.json", 2,
       "--change", "is beyond +-2000"},
      {"EditFeatureChangeMinus1e10", "edit --feature '0.2,0.5;0.8,0.5' --change -1e10", square(), "out.json", 2,
       "--change", "give --change within +-2000"},
      // The image's plan rectangle inverted: the message names the scene, where the extent is.
      {"BestfitImageExtentInverted", "bestfit",
       R"({"vertices": [], "bestfit": {"target": {"image": "h.png", "extent": [1, 1, 0, 0]},
       "supports": {"boundary": "all"}, "domain": {"rectangle": [0, 0, 1, 1], "spacing": 0.25}}})",
       "out.json", 2, "bestfit.target.extent", "needs x0 < x1 and y0 < y1"},
      {"BestfitImageExtentFlat", "bestfit",
       R"({"vertices": [], "bestfit": {"target": {"image": "h.png", "extent": [0, 0, 1, 0]},
       "supports": {"boundary": "all"}, "domain": {"rectangle": [0, 0, 1, 1], "spacing": 0.25}}})",
       "out.json", 2, "bestfit.target.extent", "needs x0 < x1 and y0 < y1"},
  };
}
INSTANTIATE_TEST_SUITE_P(BadInputAccepted, HostileInput, testing::ValuesIn(accepted_cases()), case_name);

// Results whose own residual check fails: exit 3 with the residual reached.
std::vector<HostileCase> unsolved_cases() {
  const std::string close_points = R"({"vertices": [[0,0,0],[1,0,0],[1,1,0],[0,1,0],[0.5,0.5,0],
  [0.500000000000001,0.5,0],[0.5,0.500000000000001,0]], "supports": [0,1,2,3], "loads": [0,0,0,0,1,1,1],
  "weights": [0,0,0,0,0,0,0]})";
  const std::string residual = "the solved heights do not balance the loads: max relative residual";
  return {
      {"EquilibriumForceDensities1e308BesideTiny", "equilibrium",
       square("", "[1e308,1e-300,1e308,1e-300,1e308,1e-300,1e308,1e-300]"), "out.json", 3, "", residual},
      {"FromWeightsPoints1e15Apart", "from-weights", close_points, "out.json", 3, "", residual},
      {"EquilibriumUniformForceDensity1e308", "equilibrium --uniform-force-density 1e308", square(), "out.json", 3, "",
       residual},
      {"VerticalScale1e308", "vertical --scale 1e308", square(), "out.json", 3, "", residual},
  };
}
INSTANTIATE_TEST_SUITE_P(Unsolved, HostileInput, testing::ValuesIn(unsolved_cases()), case_name);

// A weight change that main took in range and ended in exit 3 with negative
// Hodge stars (double precision no longer resolves the power diagram): now
// refused as input, naming the scene's range (its squared plan diagonal is 2).
std::vector<HostileCase> out_of_range_edit_cases() {
  const std::string grid = project_file("examples/processing/edit_grid.json");
  return {
      {"EditGridChange1e6", "edit --vertex 84 --change 1e6", grid, "out.json", 2, "--change", "is beyond +-2000"},
      {"EditGridChange1e6Falloff", "edit --vertex 84 --change 1e6 --sigma 0.02", grid, "out.json", 2, "--change",
       "is beyond +-2000"},
  };
}
INSTANTIATE_TEST_SUITE_P(Unresolved, HostileInput, testing::ValuesIn(out_of_range_edit_cases()), case_name);

// Output paths: a FIFO is not replaced by a file; a 250-byte name (valid on
// the file system) is written.
std::vector<HostileCase> output_path_cases() {
  return {
      {"FifoAtOutputEquilibrium", "equilibrium", square(), "fifo.json", 2, "", "is a FIFO (named pipe)",
       Setup::FifoAtOutput},
      {"FifoAtOutputRender", "render --size 64x64", square(), "fifo.png", 2, "", "is a FIFO (named pipe)",
       Setup::FifoAtOutput},
      {"EmptyOutputPath", "equilibrium -o ''", square(), "", 2, "", "command line: -o: the output path is empty"},
      {"OutputIsCurrentFolder", "equilibrium -o .", square(), "", 2, "", ".: is a folder"},
      {"Name250Bytes", "equilibrium", square(), std::string(245, 'n') + ".json", 0, "", ""},
  };
}
INSTANTIATE_TEST_SUITE_P(OutputPath, HostileInput, testing::ValuesIn(output_path_cases()), case_name);

// Option values out of range: a usage error (exit 1) naming the option and the range.
std::vector<HostileCase> option_range_cases() {
  return {
      {"SmoothIterationsBeyondInt", "smooth --iterations 5000000000", square(), "out.json", 1, "",
       "--iterations: must be a whole number from 0 to 2147483647, got 5000000000"},
      {"HorizontalMaxIterations1e300", "horizontal --max-iterations 1e300", square(), "out.json", 1, "",
       "--max-iterations: must be a whole number from 1 to 2147483647, got 1e300"},
      {"HorizontalMaxIterationsNegative", "horizontal --max-iterations -1", square(), "out.json", 1, "",
       "--max-iterations: must be a whole number from 1 to 2147483647, got -1"},
      {"EditChange1e308", "edit --vertex 4 --change 1e308", square(), "out.json", 1, "",
       "--change: must be a finite number within +-1e120"},
  };
}
INSTANTIATE_TEST_SUITE_P(OptionRange, HostileInput, testing::ValuesIn(option_range_cases()), case_name);

// An input that is a folder: bad input naming it (exit 2), not CLI11's usage error.
std::vector<HostileCase> input_path_cases() {
  const std::string folder = "is a folder, not a regular file";
  return {
      {"InputFolderEquilibrium", "equilibrium", "", "out.json", 2, "", folder, Setup::FolderAtInput},
      {"InputFolderRender", "render --size 64x64", "", "out.png", 2, "", folder, Setup::FolderAtInput},
      {"InputFolderImportCompas", "import-compas", "", "out.json", 2, "", folder, Setup::FolderAtInput},
      {"InputFolderEdit", "edit --vertex 4 --change 0.1", "", "out.json", 2, "", folder, Setup::FolderAtInput},
  };
}
INSTANTIATE_TEST_SUITE_P(InputPath, HostileInput, testing::ValuesIn(input_path_cases()), case_name);

}  // namespace
}  // namespace voussoir
