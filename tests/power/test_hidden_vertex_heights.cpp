// Heights of hidden vertices (Liu et al. 2013 Sec. 3.2;
// core/power/hidden_vertex_heights.h): barycentric interpolation reproduces
// a plane exactly, so a hidden vertex under a planar network gets the plane's
// height whether its triangle is given or located; a hidden support keeps its
// height and a hidden vertex in no triangle gets 0.

#include "core/power/hidden_vertex_heights.h"

#include <gtest/gtest.h>

#include <random>

#include "tests/support/plan_lattice.h"

namespace voussoir {
namespace {

double plane(const Eigen::Vector2d& p) { return 0.3 * p.x() - 1.7 * p.y() + 2.5; }

struct HiddenCase {
  Eigen::MatrixX2d V;       // the mesh's vertices, then the hidden ones
  Eigen::MatrixX3i F;       // the mesh's triangles (no hidden vertex in them)
  std::vector<int> hidden;  // indices of the hidden vertices
  Eigen::VectorXd heights;  // the plane at the mesh's vertices, 99 at hidden ones
};

HiddenCase planar_case(int hidden_count, std::mt19937& random) {
  const test_support::PlanMesh mesh = test_support::square_grid(8, 1.0, 0.25, random);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  HiddenCase c;
  c.F = mesh.F;
  c.V.resize(mesh.V.rows() + hidden_count, 2);
  c.V.topRows(mesh.V.rows()) = mesh.V;
  c.heights = Eigen::VectorXd::Constant(c.V.rows(), 99.0);
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) c.heights(v) = plane(mesh.V.row(v).transpose());
  for (int k = 0; k < hidden_count; ++k) {
    c.V.row(mesh.V.rows() + k) << unit(random), unit(random);
    c.hidden.push_back(static_cast<int>(mesh.V.rows()) + k);
  }
  return c;
}

TEST(HiddenVertexHeights, LocatedHiddenVerticesLieOnThePlane) {
  std::mt19937 random(11);
  HiddenCase c = planar_case(40, random);
  set_hidden_vertex_heights(c.V, c.F, c.hidden, {}, std::vector<bool>(c.V.rows(), false), c.heights);
  for (int v : c.hidden) EXPECT_NEAR(c.heights(v), plane(c.V.row(v).transpose()), 1e-12) << v;
}

TEST(HiddenVertexHeights, GivenTrianglesAreUsedAndSupportsKeepTheirHeights) {
  std::mt19937 random(12);
  HiddenCase c = planar_case(4, random);
  // Triangle 0 for the first hidden vertex (extrapolating the plane: still exact), -1 for the others.
  const std::vector<int> containing = {0, -1, -1, -1};
  std::vector<bool> supported(c.V.rows(), false);
  supported[c.hidden[3]] = true;
  set_hidden_vertex_heights(c.V, c.F, c.hidden, containing, supported, c.heights);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(c.heights(c.hidden[k]), plane(c.V.row(c.hidden[k]).transpose()), 1e-12) << k;
  EXPECT_EQ(c.heights(c.hidden[3]), 99.0);
}

TEST(HiddenVertexHeights, OutsideEveryTriangleTheHeightIsZero) {
  std::mt19937 random(13);
  HiddenCase c = planar_case(1, random);
  c.V.row(c.hidden[0]) << 3.0, 3.0;
  set_hidden_vertex_heights(c.V, c.F, c.hidden, {}, std::vector<bool>(c.V.rows(), false), c.heights);
  EXPECT_EQ(c.heights(c.hidden[0]), 0.0);
}

}  // namespace
}  // namespace voussoir
