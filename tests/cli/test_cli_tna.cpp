// `voussoir horizontal` and `voussoir vertical` end to end: the COMPAS TNA
// steps on a corner-supported grid (relaxed openings, horizontal, vertical to
// a height with self-weight), and each bad input (exit 2, the element named,
// nothing written) or non-convergence (exit 3, the angle reached).

#include <gtest/gtest.h>

#include <fstream>

#include "core/scene_io.h"
#include "core/vertical_equilibrium.h"
#include "tests/support/run_voussoir.h"
#include "tests/support/tna_grids.h"
#include "tests/support/temp_folder.h"

namespace voussoir {
namespace {

using test_support::CommandRun;
using test_support::GridSupports;
using test_support::ortho_grid_scene;

std::string temp_path(const std::string& name) { return voussoir::test_support::test_path(name); }
bool exists(const std::string& path) { return std::ifstream(path).good(); }

std::string write_grid(const std::string& name, Scene scene) {
  const std::string path = temp_path(name + ".json");
  write_scene(scene, path);
  return path;
}

CommandRun run(const std::string& arguments) { return test_support::run_voussoir(arguments); }

TEST(CliTna, HorizontalThenVerticalToAHeightWithSelfWeight) {
  Scene grid = ortho_grid_scene(10, 10, false, GridSupports::Corners);
  grid.force_densities.resize(0);
  const std::string form = write_grid("form", grid);
  const std::string horizontal = temp_path("horizontal.json"), vertical = temp_path("vertical.json");
  const CommandRun h = run("horizontal " + form + " -o " + horizontal + " --relax-openings 0.1 --tolerance-deg 0.001");
  ASSERT_EQ(h.exit_code, 0) << h.output;
  const Scene relaxed = read_scene(horizontal);
  EXPECT_LE(relaxed.report["horizontal"]["max_angle_deg"].get<double>(), 0.001);
  EXPECT_TRUE(relaxed.force_diagram.has_value());
  for (int v : relaxed.supports) EXPECT_EQ(relaxed.vertices.row(v), grid.vertices.row(v));

  const CommandRun v = run("vertical " + horizontal + " -o " + vertical + " --zmax 2.5 --self-weight 1");
  ASSERT_EQ(v.exit_code, 0) << v.output;
  const Scene solved = read_scene(vertical);
  EXPECT_NEAR(solved.vertices.col(2).maxCoeff(), 2.5, 1e-12);
  EXPECT_LE(solved.report["self_weight"]["load_residual"].get<double>(), 1e-9);
  const Eigen::VectorXd residuals = vertical_equilibrium_residuals(
      solved.edges, solved.force_densities, solved.loads, solved.vertices.col(2), solved.supported_mask());
  EXPECT_LE(residuals.cwiseAbs().maxCoeff(), 1e-10 * solved.loads.maxCoeff());
}

TEST(CliTna, EquilibriumWithSelfWeight) {
  const std::string input = write_grid("tri", ortho_grid_scene(20, 10, true, GridSupports::Corners));
  const std::string output = temp_path("tri_out.json");
  std::remove(output.c_str());
  const CommandRun plain = run("equilibrium " + input + " -o " + output + " --self-weight 1 --self-weight-method plain");
  EXPECT_EQ(plain.exit_code, 3) << plain.output;  // the period-2 cycle
  EXPECT_NE(plain.output.find("did not converge"), std::string::npos) << plain.output;
  EXPECT_FALSE(exists(output));
  const CommandRun newton = run("equilibrium " + input + " -o " + output + " --self-weight 1");
  ASSERT_EQ(newton.exit_code, 0) << newton.output;
  EXPECT_LE(read_scene(output).report["self_weight"]["load_residual"].get<double>(), 1e-9);
}

struct BadRun {
  std::string name, command, expected;
  int exit_code;
};

TEST(CliTna, BadInputsAndFailuresWriteNothing) {
  // Supported at the middle of each side: the corners are free with two edges at a right angle.
  Scene middles = ortho_grid_scene(4, 4, false, GridSupports::Corners);
  middles.supports = {2, 10, 14, 22};
  Scene parts = ortho_grid_scene(2, 2, false, GridSupports::Boundary);
  parts.vertices.conservativeResize(13, 3);
  parts.vertices.bottomRows<4>() << 5, 0, 0, 6, 0, 0, 6, 1, 0, 5, 1, 0;
  parts.faces.push_back({9, 10, 11, 12});
  parts.edges = edges_from_faces(parts.faces);
  parts.loads = Eigen::VectorXd::Zero(13);
  parts.force_densities.resize(0);
  const std::string grid = write_grid("grid", ortho_grid_scene(4, 4, false, GridSupports::Boundary));
  const std::string tri = write_grid("tri_corners", ortho_grid_scene(6, 6, true, GridSupports::Corners));
  const std::vector<BadRun> cases = {
      {"degree_two", "horizontal " + write_grid("middles", middles), "vertices[0]: is a free vertex with 2 edges", 2},
      {"alpha", "horizontal " + grid + " --alpha 150", "--alpha: is 150", 2},
      {"no_support", "horizontal " + write_grid("parts", parts), "vertices[9]: is in a part of the form diagram with no support", 2},
      {"fixed", "horizontal " + grid + " --fixed 3,99", "--fixed[1]: vertex 99 is out of range", 2},
      {"zmax", "vertical " + grid + " --zmax -1", "--zmax: is -1, below the support vertices[0]", 2},
      {"not_parallel", "horizontal " + tri + " --max-iterations 100", "the largest angle between corresponding edges is", 3},
  };
  for (const BadRun& bad : cases) {
    const std::string output = temp_path(bad.name + "_out.json");
    std::remove(output.c_str());
    const CommandRun result = run(bad.command + " -o " + output);
    EXPECT_EQ(result.exit_code, bad.exit_code) << bad.name << ": " << result.output;
    EXPECT_NE(result.output.find(bad.expected), std::string::npos) << bad.name << ": " << result.output;
    EXPECT_FALSE(exists(output)) << bad.name;
  }
  EXPECT_EQ(run("vertical " + grid + " -o " + temp_path("neither.json")).exit_code, 1);  // --zmax or --scale
}

// A second run starts from the first's force diagram (it is one of this form
// diagram) and keeps it: no iteration, the same force densities and plan.
// `--start dual` and a force diagram of another topology start from the dual.
TEST(CliTna, HorizontalContinuesFromTheScenesForceDiagram) {
  const std::string form = write_grid("restart_form", ortho_grid_scene(8, 10, false, GridSupports::Corners));
  const std::string first = temp_path("restart_first.json"), second = temp_path("restart_second.json");
  const CommandRun a = run("horizontal " + form + " -o " + first + " --relax-openings 0.1");
  ASSERT_EQ(a.exit_code, 0) << a.output;
  const Scene one = read_scene(first);
  EXPECT_EQ(one.report["horizontal"]["start"], "dual");
  const CommandRun b = run("horizontal " + first + " -o " + second);
  ASSERT_EQ(b.exit_code, 0) << b.output;
  const Scene two = read_scene(second);
  EXPECT_EQ(two.report["horizontal"]["start"], "force_diagram");
  EXPECT_EQ(two.report["horizontal"]["iterations"], 0);
  EXPECT_EQ(two.vertices, one.vertices);
  EXPECT_LE((two.force_densities - one.force_densities).cwiseAbs().maxCoeff(),
            1e-9 * one.force_densities.cwiseAbs().maxCoeff());

  const std::string dual = temp_path("restart_dual.json"), fresh = temp_path("restart_fresh.json");
  Scene without = one;
  without.force_diagram.reset();
  const std::string stripped = write_grid("restart_stripped", without);
  ASSERT_EQ(run("horizontal " + first + " -o " + dual + " --start dual").exit_code, 0);
  ASSERT_EQ(run("horizontal " + stripped + " -o " + fresh).exit_code, 0);
  const Scene from_dual = read_scene(dual), from_fresh = read_scene(fresh);
  EXPECT_EQ(from_dual.report["horizontal"]["start"], "dual");
  EXPECT_EQ(from_dual.vertices, from_fresh.vertices);
  EXPECT_EQ(from_dual.force_densities, from_fresh.force_densities);

  // from-weights' power diagram has a dual for edges between two supports: not Gamma*'s.
  const std::string power = temp_path("restart_power.json");
  ASSERT_EQ(run("horizontal " + std::string(VOUSSOIR_SOURCE_DIR) + "/examples/square_vault.json -o " + power).exit_code, 0);
  EXPECT_EQ(read_scene(power).report["horizontal"]["start"], "dual");
}

}  // namespace
}  // namespace voussoir
