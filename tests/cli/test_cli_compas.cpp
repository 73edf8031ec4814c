// `voussoir import-compas`, `export-compas` and `pattern` end to end: a file
// written by compas_tna, solved by `equilibrium` to COMPAS's own heights and
// written back; bad files and options exit 2 (or 1 for usage) with nothing written.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/compas/compas_form_import.h"
#include "core/scene_io.h"
#include "tests/support/run_voussoir.h"
#include "tests/support/temp_folder.h"

namespace voussoir {
namespace {

using nlohmann::json;
using test_support::CommandRun;
CommandRun run(const std::string& arguments) { return test_support::run_voussoir(arguments); }

std::string temp_path(const std::string& name) { return voussoir::test_support::test_path(name); }
std::string data_path(const std::string& name) { return std::string(VOUSSOIR_SOURCE_DIR) + "/tests/data/compas/" + name; }
bool exists(const std::string& path) { return std::ifstream(path).good(); }
json read_json(const std::string& path) { return parse_json_text(read_input_file(path), path); }

TEST(CliCompas, ImportSolveExportGivesCompasHeights) {
  const std::string scene = temp_path("dome.json"), solved = temp_path("dome_solved.json"),
                    form = temp_path("dome_form.json");
  for (const auto& path : {scene, solved, form}) std::remove(path.c_str());
  const CommandRun imported = run("import-compas " + data_path("dome_oculus_solved.json") + " -o " + scene);
  ASSERT_EQ(imported.exit_code, 0) << imported.output;
  EXPECT_NE(imported.output.find("1 other faces kept"), std::string::npos) << imported.output;
  const CommandRun equilibrium = run("equilibrium " + scene + " -o " + solved);
  ASSERT_EQ(equilibrium.exit_code, 0) << equilibrium.output;
  const CommandRun exported = run("export-compas " + solved + " -o " + form);
  ASSERT_EQ(exported.exit_code, 0) << exported.output;

  // COMPAS's z (vertical_from_q, density 0) is in the original file, by key.
  const json original = read_json(data_path("dome_oculus_solved.json"));
  const json written = read_json(form);
  EXPECT_EQ(written["dtype"], "compas_tna.diagrams/FormDiagram");
  for (auto it = original["data"]["vertex"].begin(); it != original["data"]["vertex"].end(); ++it)
    EXPECT_NEAR(written["data"]["vertex"][it.key()]["z"].get<double>(), it.value()["z"].get<double>(), 1e-9)
        << "vertex " << it.key();
  EXPECT_EQ(written["data"]["face"], original["data"]["face"]);
}

TEST(CliCompas, CompasWorkflowHorizontalVerticalExport) {
  // A compas_tna file (supported boundary edges _is_edge false) through
  // horizontal, vertical to a height with self-weight, and back to COMPAS.
  const std::string scene = temp_path("grid.json"), horizontal = temp_path("grid_h.json"),
                    vertical = temp_path("grid_v.json"), form = temp_path("grid_form.json");
  ASSERT_EQ(run("import-compas " + data_path("grid_solved.json") + " -o " + scene).exit_code, 0);
  const CommandRun h = run("horizontal " + scene + " -o " + horizontal);
  ASSERT_EQ(h.exit_code, 0) << h.output;
  EXPECT_LE(read_scene(horizontal).report["horizontal"]["max_angle_deg"].get<double>(), 0.01);
  const CommandRun v = run("vertical " + horizontal + " -o " + vertical + " --zmax 3 --self-weight 1");
  ASSERT_EQ(v.exit_code, 0) << v.output;
  const CommandRun e = run("export-compas " + vertical + " -o " + form);
  ASSERT_EQ(e.exit_code, 0) << e.output;
  const json written = read_json(form);
  double zmax = 0;
  for (const auto& [key, attributes] : written["data"]["vertex"].items()) zmax = std::max(zmax, attributes["z"].get<double>());
  EXPECT_NEAR(zmax, 3.0, 1e-9);
}

// A compas_tna file with a thickness t: vertical to a height with self-weight
// (RHO the density), run again on its own output, gives the same file (the
// self-weight is added once), and export-compas writes t and the fixed pz back.
TEST(CliCompas, ThicknessSelfWeightTwiceAndBack) {
  const std::string scene = temp_path("thick.json"), first = temp_path("thick_v1.json"),
                    second = temp_path("thick_v2.json"), form = temp_path("thick_form.json");
  ASSERT_EQ(run("import-compas " + data_path("grid_thickness_solved.json") + " -o " + scene).exit_code, 0);
  for (const auto& [in, out] : {std::pair{scene, first}, std::pair{first, second}}) {
    const CommandRun v = run("vertical " + in + " -o " + out + " --zmax 2 --self-weight 2");
    ASSERT_EQ(v.exit_code, 0) << v.output;
  }
  const Scene a = read_scene(first), b = read_scene(second);
  EXPECT_LE((a.vertices - b.vertices).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LE((a.loads - b.loads).cwiseAbs().maxCoeff(), 1e-8 * a.loads.maxCoeff());
  EXPECT_LE((a.force_densities - b.force_densities).cwiseAbs().maxCoeff(), 1e-8 * a.force_densities.maxCoeff());
  EXPECT_EQ(a.report["self_weight"]["thickness"], "per vertex");

  ASSERT_EQ(run("export-compas " + second + " -o " + form).exit_code, 0);
  const json original = read_json(data_path("grid_thickness_solved.json"));
  const json written = read_json(form);
  for (auto it = original["data"]["vertex"].begin(); it != original["data"]["vertex"].end(); ++it) {
    const json& back = written["data"]["vertex"][it.key()];
    EXPECT_EQ(back["t"], it.value()["t"]) << "vertex " << it.key();
    EXPECT_NEAR(back["pz"].get<double>(), it.value()["pz"].get<double>(), 1e-14) << "vertex " << it.key();
  }
}

TEST(CliCompas, BadFilesExitTwoAndWriteNothing) {
  const std::string output = temp_path("never.json");
  std::remove(output.c_str());
  const CommandRun force = run("import-compas " + data_path("force_diagram.json") + " -o " + output);
  EXPECT_EQ(force.exit_code, 2) << force.output;
  EXPECT_NE(force.output.find("force_diagram.json: dtype: is \"compas_tna.diagrams/ForceDiagram\""), std::string::npos);
  EXPECT_FALSE(exists(output));

  const std::string scene = std::string(VOUSSOIR_SOURCE_DIR) + "/examples/square_vault.json";
  const CommandRun not_compas = run("import-compas " + scene + " -o " + output);
  EXPECT_EQ(not_compas.exit_code, 2);
  EXPECT_NE(not_compas.output.find("is a Voussoir scene"), std::string::npos);
  EXPECT_FALSE(exists(output));

  const std::string loop = temp_path("loop.json");
  std::ofstream(loop) << R"({"vertices": [[0,0],[1,0],[0,1]], "edges": [[0,1],[1,2],[2,0]], "supports": [0]})";
  const CommandRun no_face = run("export-compas " + loop + " -o " + output);
  EXPECT_EQ(no_face.exit_code, 2);
  EXPECT_NE(no_face.output.find("edges[2]: lies on no face"), std::string::npos) << no_face.output;
  EXPECT_FALSE(exists(output));
}

TEST(CliCompas, PatternWritesScenesThatSolve) {
  const std::string fan = temp_path("fan.json"), solved = temp_path("fan_solved.json");
  std::remove(fan.c_str());
  const CommandRun made = run("pattern fan --fans 6 --hoops 4 --x-span 0,12 --y-span 0,8 -o " + fan);
  ASSERT_EQ(made.exit_code, 0) << made.output;
  const Scene scene = read_scene(fan);
  EXPECT_EQ(scene.num_vertices(), 4 + 4 * 7 * 1 + 13);
  EXPECT_EQ(scene.report["pattern"]["kind"], "fan");
  EXPECT_DOUBLE_EQ(scene.vertices.col(0).maxCoeff(), 12.0);
  const CommandRun solve = run("equilibrium " + fan + " --load-density 1 -o " + solved);
  ASSERT_EQ(solve.exit_code, 0) << solve.output;
  EXPECT_GT(read_scene(solved).vertices.col(2).maxCoeff(), 0.1);
  const CommandRun arch = run("pattern arch --n 11 --rise 0.5 --span 4 -o " + temp_path("arch.json"));
  EXPECT_EQ(arch.exit_code, 0) << arch.output;
  EXPECT_EQ(read_scene(temp_path("arch.json")).num_edges(), 10);
}

TEST(CliCompas, PatternOptionsAreChecked) {
  const std::string output = temp_path("bad_pattern.json");
  std::remove(output.c_str());
  const CommandRun odd = run("pattern cross --n 7 -o " + output);
  EXPECT_EQ(odd.exit_code, 2);
  EXPECT_NE(odd.output.find("pattern cross: --n: is 7, which is odd"), std::string::npos) << odd.output;
  const CommandRun wrong_kind = run("pattern ortho --parallels 8 -o " + output);
  EXPECT_EQ(wrong_kind.exit_code, 1);
  EXPECT_NE(wrong_kind.output.find("does not apply to the ortho pattern"), std::string::npos) << wrong_kind.output;
  const CommandRun spacing = run("pattern arch --spacing sphere -o " + output);
  EXPECT_EQ(spacing.exit_code, 1);
  const CommandRun kind = run("pattern spiral -o " + output);
  EXPECT_EQ(kind.exit_code, 1);
  const CommandRun nan = run("pattern circular --radius nan -o " + output);
  EXPECT_EQ(nan.exit_code, 1);
  EXPECT_FALSE(exists(output));
}

TEST(CliCompas, ForceDiagramThroughCompasAndBack) {
  // A Voussoir pattern (open sides between the corners) through horizontal,
  // out as a COMPAS form and force pair and back: the same force_diagram.
  const std::string pattern = temp_path("force_pattern.json"), horizontal = temp_path("force_h.json"),
                    form = temp_path("force_form.json"), force = temp_path("force_force.json"),
                    back = temp_path("force_back.json");
  ASSERT_EQ(run("pattern fan --fans 4 --hoops 4 -o " + pattern).exit_code, 0);
  ASSERT_EQ(run("horizontal " + pattern + " -o " + horizontal).exit_code, 0);
  const CommandRun exported = run("export-compas " + horizontal + " -o " + form + " --force " + force);
  ASSERT_EQ(exported.exit_code, 0) << exported.output;
  EXPECT_NE(exported.output.find("4 unloaded faces added"), std::string::npos) << exported.output;
  EXPECT_EQ(read_json(force)["dtype"], "compas_tna.diagrams/ForceDiagram");
  const CommandRun imported = run("import-compas " + form + " --force " + force + " -o " + back);
  ASSERT_EQ(imported.exit_code, 0) << imported.output;
  EXPECT_EQ(read_json(back)["force_diagram"], read_json(horizontal)["force_diagram"]);
}

TEST(CliCompas, ForceExportWithoutForceDiagramWritesNothing) {
  const std::string scene = temp_path("noforce.json"), form = temp_path("noforce_form.json"),
                    force = temp_path("noforce_force.json");
  for (const auto& path : {form, force}) std::remove(path.c_str());
  ASSERT_EQ(run("import-compas " + data_path("grid_solved.json") + " -o " + scene).exit_code, 0);
  const CommandRun exported = run("export-compas " + scene + " -o " + form + " --force " + force);
  EXPECT_EQ(exported.exit_code, 2) << exported.output;
  EXPECT_NE(exported.output.find("voussoir horizontal"), std::string::npos) << exported.output;
  EXPECT_FALSE(exists(form));
  EXPECT_FALSE(exists(force));
}

// The form and force files are written as one: when the force file cannot be
// written (its folder is missing) the form file is not left behind either.
TEST(CliCompas, ForceExportThatCannotWriteOneFileWritesNeither) {
  const std::string pattern = temp_path("pair_pattern.json"), horizontal = temp_path("pair_h.json"),
                    form = temp_path("pair_form.json"), force = temp_path("no_such_folder/pair_force.json");
  std::remove(form.c_str());
  ASSERT_EQ(run("pattern fan --fans 4 --hoops 4 -o " + pattern).exit_code, 0);
  ASSERT_EQ(run("horizontal " + pattern + " -o " + horizontal).exit_code, 0);
  const CommandRun exported = run("export-compas " + horizontal + " -o " + form + " --force " + force);
  EXPECT_EQ(exported.exit_code, 2) << exported.output;
  EXPECT_NE(exported.output.find("pair_force.json"), std::string::npos) << exported.output;
  EXPECT_FALSE(exists(form));
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(form).parent_path()))
    EXPECT_NE(entry.path().filename().string().rfind("pair_form.json.tmp", 0), 0u)
        << "a temporary file was left: " << entry.path();
}

TEST(CliCompas, ForceImportOfAnotherFormWritesNothing) {
  const std::string scene = temp_path("wrongforce.json");
  std::remove(scene.c_str());
  const CommandRun imported =
      run("import-compas " + data_path("grid_solved.json") + " --force " + data_path("force_diagram.json") + " -o " +
          scene);
  EXPECT_EQ(imported.exit_code, 2) << imported.output;
  EXPECT_NE(imported.output.find("data.vertex."), std::string::npos) << imported.output;
  EXPECT_FALSE(exists(scene));
}

}  // namespace
}  // namespace voussoir
