// Height targets: formula, mesh (arrays and OBJ / OFF through OpenMesh),
// grayscale PNG, all through one interface.

#include "core/bestfit/height_target.h"

#include <gtest/gtest.h>
#include <stb/stb_image_write.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

#include "core/bestfit/form_diagram_grid.h"
#include "core/input_error.h"
#include "tests/support/temp_folder.h"

namespace voussoir {
namespace {

using test_support::test_path;

TEST(HeightTarget, FormulaEvaluates) {
  const auto target = make_formula_target("0.3*(1 - x^2 - y^2) + sin(pi*x)", "test");
  for (double x : {-0.7, 0.0, 0.4})
    for (double y : {-0.2, 0.9})
      EXPECT_NEAR(target->height(x, y), 0.3 * (1 - x * x - y * y) + std::sin(M_PI * x), 1e-14);
}

// Many points go to two threads with parsers of their own, and repeated calls
// are remembered: the heights must be the ones height() gives, bit for bit,
// on the signed zeros where atan2 jumps too.
TEST(HeightTarget, FormulaHeightsOfManyPointsEqualHeightBitForBit) {
  const auto target = make_formula_target(
      "0.8*(1 - (hypot(x,y)/(1 + 0.4*cos(3*atan2(y,x))))^2) + 0.1*sin(x)*sin(x) + exp(-y)*tan(0.1*x) + 0.05*atan2(y,x)", "test");
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(-1.5, 1.5);
  Eigen::MatrixXd points(10000, 2);
  for (Eigen::Index i = 0; i < points.rows(); ++i) points.row(i) << coordinate(random), coordinate(random);
  points.row(10) << -1, 0.0;
  points.row(11) << -1, -0.0;  // atan2(-0, -1) = -pi after atan2(+0, -1) = pi
  points.row(12) = points.row(13) = points.row(14);  // the same point again
  const Eigen::VectorXd heights = target->heights(points);
  ASSERT_EQ(heights.size(), points.rows());
  // The same formula written out with the std functions, not through the remembered calls: a stale
  // remembered value would be far off.
  auto written_out = [](double x, double y) {
    return 0.8 * (1 - std::pow(std::hypot(x, y) / (1 + 0.4 * std::cos(3 * std::atan2(y, x))), 2)) +
           0.1 * std::sin(x) * std::sin(x) + std::exp(-y) * std::tan(0.1 * x) + 0.05 * std::atan2(y, x);
  };
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    EXPECT_EQ(heights[i], target->height(points(i, 0), points(i, 1))) << i;
    EXPECT_NEAR(heights[i], written_out(points(i, 0), points(i, 1)), 1e-12 * (1 + std::abs(heights[i]))) << i;
  }
  EXPECT_NE(heights[10], heights[11]);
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

TEST(HeightTarget, ObjAndOffFiles) {
  // Two triangles over the unit square, H = x + 2 y.
  const std::string obj = test_path("square.obj"), off = test_path("square.off");
  std::ofstream(obj) << "v 0 0 0\nv 1 0 1\nv 1 1 3\nv 0 1 2\nf 1 2 3\nf 1 3 4\n";
  std::ofstream(off) << "OFF\n4 1 0\n0 0 0\n1 0 1\n1 1 3\n0 1 2\n4 0 1 2 3\n";
  for (const std::string& path : {obj, off}) {
    const auto target = make_mesh_file_target(path);
    EXPECT_NEAR(target->height(0.25, 0.5), 0.25 + 1.0, 1e-12) << path;
    EXPECT_NEAR(target->height(0.9, 0.1), 0.9 + 0.2, 1e-12) << path;
  }
  std::remove(obj.c_str());
  std::remove(off.c_str());
  EXPECT_THROW(make_mesh_file_target(test_path("missing.obj")), InputError);
}

// PLY headers that OpenMesh's reader crashed or hung on are refused (each
// found by fuzz_target_readers; PLY and OFF files have their own readers,
// tests/bestfit/test_ply_mesh.cpp and test_off_mesh.cpp).
TEST(HeightTarget, PlyHeadersOpenMeshCouldNotReadAreRefused) {
  auto message = [](const std::string& name, const std::string& text) {
    const std::string path = test_path(name);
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
  const std::string vertices = "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n";
  EXPECT_NE(message("leading_space.ply", "\x0c\x0cply\nformat ascii 1.0\nelemenloat y\n").find("is not \"ply\""),
            std::string::npos);
  EXPECT_NE(message("version.ply", "ply\nformat ascii 2.0\n" + vertices + "end_header\n").find("line 2: is not \"format"),
            std::string::npos);
  EXPECT_NE(message("nul.ply", std::string("ply\nformat ascii \xcc\0\0001.0\n", 25) + vertices + "end_header\n")
                .find("has the control byte 0x0"),
            std::string::npos);
  EXPECT_NE(message("huge.ply", "ply\nformat ascii 1.0\nelement vertex 99999999999\nend_header\n").find("announces elements"),
            std::string::npos);
  // The same header with sane counts reads.
  const std::string good = test_path("good.ply");
  std::ofstream(good, std::ios::binary) << "ply\r\nformat ascii 1.0\r\n" << vertices
                                        << "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
                                           "0 0 0\n1 0 1\n0 1 2\n3 0 1 2\n";
  EXPECT_NEAR(make_mesh_file_target(good)->height(0.25, 0.25), 0.25 + 0.5, 1e-12);
  std::remove(good.c_str());
}

TEST(HeightTarget, GrayscalePngWithExtentAndScale) {
  // 4 x 2 image, gray = 0, 85, 170, 255 along x on both rows.
  const std::string png = test_path("ramp.png");
  const unsigned char pixels[8] = {0, 85, 170, 255, 0, 85, 170, 255};
  ASSERT_TRUE(stbi_write_png(png.c_str(), 4, 2, 1, pixels, 4));
  const auto target = make_image_target(png, Eigen::Vector4d(0, 0, 4, 2), 2.0, 0.5);
  // Pixel centres at x = 0.5, 1.5, 2.5, 3.5.
  EXPECT_NEAR(target->height(0.5, 1.0), 0.5, 1e-12);
  EXPECT_NEAR(target->height(3.5, 0.3), 0.5 + 2.0, 1e-12);
  EXPECT_NEAR(target->height(2.0, 1.0), 0.5 + 2.0 * 127.5 / 255, 1e-12);  // halfway between 85 and 170
  EXPECT_NEAR(target->height(-5, 1.0), 0.5, 1e-12);  // extended constantly
  std::remove(png.c_str());
  EXPECT_THROW(make_image_target(test_path("missing.png"), Eigen::Vector4d(0, 0, 1, 1), 1, 0), InputError);
}

}  // namespace
}  // namespace voussoir
