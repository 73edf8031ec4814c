// Height targets: formula, mesh (arrays and OBJ / OFF through OpenMesh),
// grayscale PNG, all through one interface.

#include "core/bestfit/height_target.h"

#include <gtest/gtest.h>
#include <stb/stb_image_write.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

#include "core/bestfit/form_diagram_grid.h"
#include "core/input_error.h"
#include "tests/support/temp_folder.h"

namespace voussoir {
namespace {

std::string temporary(const std::string& name) {
  return voussoir::test_support::test_path(name);
}

TEST(HeightTarget, FormulaEvaluates) {
  const auto target = make_formula_target("0.3*(1 - x^2 - y^2) + sin(pi*x)", "test");
  for (double x : {-0.7, 0.0, 0.4})
    for (double y : {-0.2, 0.9})
      EXPECT_NEAR(target->height(x, y), 0.3 * (1 - x * x - y * y) + std::sin(M_PI * x), 1e-14);
}

TEST(HeightTarget, BadFormulaIsAnInputError) {
  EXPECT_THROW(make_formula_target("1 + z", "test.json"), InputError);
  EXPECT_THROW(make_formula_target("1 + (x", "test.json"), InputError);
}

TEST(HeightTarget, MeshInterpolatesLinearFunctionsExactly) {
  PlanDomain domain;
  domain.outer = circle_polygon({0, 0}, 2, 24);
  const FormDiagram diagram = triangulate_domain(domain, 0.4);
  Eigen::MatrixX3d vertices(diagram.vertices.rows(), 3);
  auto linear = [](double x, double y) { return 0.5 + 2 * x - 0.7 * y; };
  for (Eigen::Index v = 0; v < vertices.rows(); ++v)
    vertices.row(v) << diagram.vertices(v, 0), diagram.vertices(v, 1), linear(diagram.vertices(v, 0), diagram.vertices(v, 1));
  Eigen::MatrixX3i triangles(static_cast<Eigen::Index>(diagram.faces.size()), 3);
  for (size_t f = 0; f < diagram.faces.size(); ++f) triangles.row(f) << diagram.faces[f][0], diagram.faces[f][1], diagram.faces[f][2];
  const auto target = make_mesh_target(vertices, triangles, "arrays");
  std::mt19937 random(1);
  std::uniform_real_distribution<double> uniform(-1.3, 1.3);
  for (int k = 0; k < 200; ++k) {
    const double x = uniform(random), y = uniform(random);
    if (x * x + y * y > 1.6) continue;
    EXPECT_NEAR(target->height(x, y), linear(x, y), 1e-12);
  }
  // Mesh vertices are reproduced exactly.
  for (Eigen::Index v = 0; v < vertices.rows(); ++v)
    EXPECT_NEAR(target->height(vertices(v, 0), vertices(v, 1)), vertices(v, 2), 1e-12);
}

TEST(HeightTarget, ObjAndOffFilesThroughOpenMesh) {
  // Two triangles over the unit square, H = x + 2 y.
  const std::string obj = temporary("square.obj"), off = temporary("square.off");
  std::ofstream(obj) << "v 0 0 0\nv 1 0 1\nv 1 1 3\nv 0 1 2\nf 1 2 3\nf 1 3 4\n";
  std::ofstream(off) << "OFF\n4 1 0\n0 0 0\n1 0 1\n1 1 3\n0 1 2\n4 0 1 2 3\n";
  for (const std::string& path : {obj, off}) {
    const auto target = make_mesh_file_target(path);
    EXPECT_NEAR(target->height(0.25, 0.5), 0.25 + 1.0, 1e-12) << path;
    EXPECT_NEAR(target->height(0.9, 0.1), 0.9 + 0.2, 1e-12) << path;
  }
  std::remove(obj.c_str());
  std::remove(off.c_str());
  EXPECT_THROW(make_mesh_file_target(temporary("missing.obj")), InputError);
}

// OpenMesh takes an OFF file's counts from the tokens after the header line,
// whatever that line holds: those must fit in the file too, before it reserves.
TEST(HeightTarget, OffCountsAfterTheHeaderLineAreCheckedBeforeReading) {
  auto message = [](const std::string& name, const std::string& text) {
    const std::string path = temporary(name);
    std::ofstream(path, std::ios::binary) << text;
    std::string what;
    try {
      make_mesh_file_target(path);
    } catch (const InputError& error) {
      what = error.what();
    }
    std::remove(path.c_str());
    return what;
  };
  // A garbled header line, then a count beyond unsigned range (found by fuzz_target_readers: a 17 GB reserve).
  EXPECT_NE(message("garbled.off", "OFF\x8a" "4 2\n" + std::string(60, '6') + "\n0 0 0\n").find("OFF keyword"),
            std::string::npos);
  EXPECT_NE(message("huge.off", "OFF\n" + std::string(60, '6') + "\n0 0 0\n").find("announces elements"), std::string::npos);
  // Counts on the header line: OpenMesh reads the first coordinates (-1) as counts.
  EXPECT_NE(message("same_line.off", "OFF 3 1 0\n-1 -1 0\n1 -1 0\n0 1 0\n3 0 1 2\n").find("followed by negative numbers"),
            std::string::npos);
  // No counts after the header line (found by fuzz_target_readers: OpenMesh reserved an uninitialised count).
  EXPECT_NE(message("no_counts.off", "OFF\x02" "5 2sinh \xcd 3\n").find("OFF keyword"), std::string::npos);
  EXPECT_NE(message("no_counts_after.off", "OFF 0 0 0\n").find("has no vertex count"), std::string::npos);
  EXPECT_NE(message("fractional.off", "OFF\n3.0 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n").find("has no vertex count"),
            std::string::npos);
  // OpenMesh finds the keyword past leading whitespace (found by fuzz_target_readers: a PLY header it read for ever).
  EXPECT_NE(message("leading_space.ply", "\x0c\x0cply\nformat ascii 1.0\nelemenloat y\n").find("is not \"ply\""),
            std::string::npos);
  EXPECT_NE(message("leading_space.off", " OFF\n3 1 0\n").find("OFF keyword"), std::string::npos);
  EXPECT_NE(message("no_edges.off", "OFF\n1 0        \n").find("has no edge count"), std::string::npos);
}

TEST(HeightTarget, GrayscalePngWithExtentAndScale) {
  // 4 x 2 image, gray = 0, 85, 170, 255 along x on both rows.
  const std::string png = temporary("ramp.png");
  const unsigned char pixels[8] = {0, 85, 170, 255, 0, 85, 170, 255};
  ASSERT_TRUE(stbi_write_png(png.c_str(), 4, 2, 1, pixels, 4));
  const auto target = make_image_target(png, Eigen::Vector4d(0, 0, 4, 2), 2.0, 0.5);
  // Pixel centres at x = 0.5, 1.5, 2.5, 3.5.
  EXPECT_NEAR(target->height(0.5, 1.0), 0.5, 1e-12);
  EXPECT_NEAR(target->height(3.5, 0.3), 0.5 + 2.0, 1e-12);
  EXPECT_NEAR(target->height(2.0, 1.0), 0.5 + 2.0 * 127.5 / 255, 1e-12);  // halfway between 85 and 170
  EXPECT_NEAR(target->height(-5, 1.0), 0.5, 1e-12);  // extended constantly
  std::remove(png.c_str());
  EXPECT_THROW(make_image_target(temporary("missing.png"), Eigen::Vector4d(0, 0, 1, 1), 1, 0), InputError);
}

}  // namespace
}  // namespace voussoir
