// The surface files of `voussoir export` (app/viewer/surface_export.h): a
// scene with nothing to write is refused naming what to run, and the command
// picks the format from the extension, refuses unknown ones and glTF-only
// options with exit 2, and writes nothing then.

#include "app/viewer/surface_export.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "app/viewer/scene_geometry.h"
#include "core/input_error.h"
#include "core/scene_io.h"
#include "tests/support/run_voussoir.h"
#include "tests/support/temp_folder.h"

namespace voussoir {
namespace {

using namespace viewer;

TEST(SurfaceExport, NothingToWriteIsRefusedAndTheCommandWritesNothing) {
  const std::string target = std::string(VOUSSOIR_SOURCE_DIR) + "/examples/bestfit/bumps.json";
  const SceneGeometry unsolved = build_scene_geometry(read_scene(target), target);
  const std::string out = test_support::test_path("none");
  for (SurfaceFileFormat format : {SurfaceFileFormat::Obj, SurfaceFileFormat::Stl, SurfaceFileFormat::Csv}) {
    try {
      write_surface_file(unsolved, format, out + ".obj");
      ADD_FAILURE() << "no InputError";
    } catch (const InputError& error) {
      EXPECT_NE(error.fix().find("voussoir bestfit"), std::string::npos) << error.what();
    }
  }
  // Edges without force densities have no CSV.
  const SceneGeometry plain = build_scene_geometry(
      parse_scene(R"({"vertices": [[0,0],[1,0],[0,1]], "faces": [[0,1,2]]})", "plain.json"), "plain.json");
  EXPECT_THROW(write_surface_file(plain, SurfaceFileFormat::Csv, out + ".csv"), InputError);
  EXPECT_FALSE(std::filesystem::exists(out + ".obj") || std::filesystem::exists(out + ".csv"));

  // Through the command: format from the extension, unknown extensions and glTF-only options refused (exit 2).
  const std::string vault = std::string(VOUSSOIR_SOURCE_DIR) + "/examples/circular_vault.json";
  for (const char* extension : {"obj", "stl", "csv"}) {
    const std::string file = out + "_vault." + extension;
    std::filesystem::remove(file);
    EXPECT_EQ(test_support::run_voussoir("export '" + vault + "' -o '" + file + "'").exit_code, 0) << extension;
    EXPECT_GT(std::filesystem::file_size(file), 100u) << extension;
  }
  for (const std::string& arguments : {"-o '" + out + ".ply'", "-o '" + out + ".obj' --tubes",
                                       "-o '" + out + ".obj' --content blocks", "--format csv -o '" + out + ".obj'"}) {
    const auto run = test_support::run_voussoir("export '" + vault + "' " + arguments);
    EXPECT_EQ(run.exit_code, 2) << arguments << "\n" << run.output;
  }
  EXPECT_EQ(test_support::run_voussoir("export '" + target + "' -o '" + out + ".stl'").exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(out + ".ply") || std::filesystem::exists(out + ".obj") ||
               std::filesystem::exists(out + ".stl"));
}

}  // namespace
}  // namespace voussoir
