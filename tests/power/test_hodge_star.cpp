// Identities of the Hodge star (Liu et al. 2013 Eq. 4, 5, 7) on jittered
// grid triangulations with random weights, at several scales.

#include "core/power/hodge_star.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "tests/support/plan_lattice.h"
#include "tests/support/random_point.h"

namespace voussoir {
namespace {

using test_support::PlanMesh;
using test_support::square_grid;  // n x n squares, interior corners jittered, random diagonals

// #V weights drawn uniformly from [-amplitude, amplitude].
Eigen::VectorXd random_weights(Eigen::Index count, double amplitude, std::mt19937& random) {
  std::uniform_real_distribution<double> weight(-amplitude, amplitude);
  Eigen::VectorXd w(count);
  for (Eigen::Index i = 0; i < count; ++i) w(i) = weight(random);
  return w;
}

TEST(HodgeStar, WeightedCircumcenterHasEqualPower) {
  std::mt19937 random(2);
  std::uniform_real_distribution<double> coordinate(-1, 1), weight(-0.3, 0.3);
  for (int trial = 0; trial < 1000; ++trial) {
    const Eigen::Vector2d a = test_support::random_point(coordinate, random), b = test_support::random_point(coordinate, random),
                          c = test_support::random_point(coordinate, random);
    if (std::abs((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x()) < 1e-2) continue;
    const double wa = weight(random), wb = weight(random), wc = weight(random);
    const Eigen::Vector2d center = weighted_circumcenter(a, b, c, wa, wb, wc);
    const double power_a = (center - a).squaredNorm() - wa;
    EXPECT_NEAR((center - b).squaredNorm() - wb, power_a, 1e-9 * (1 + std::abs(power_a)));
    EXPECT_NEAR((center - c).squaredNorm() - wc, power_a, 1e-9 * (1 + std::abs(power_a)));
  }
}

// Liu Eq. 4 (geometric) equals Eq. 5 (cotangent form) on every edge.
TEST(HodgeStar, GeometricEqualsCotanForm) {
  std::mt19937 random(3);
  for (double scale : {1e-3, 1.0, 1e3}) {
    for (int trial = 0; trial < 20; ++trial) {
      const PlanMesh mesh = square_grid(8, scale, 0.25, random);
      const double h2 = std::pow(scale / 8, 2);
      std::uniform_real_distribution<double> weight(-0.2 * h2, 0.2 * h2);
      Eigen::VectorXd w(mesh.V.rows());
      for (Eigen::Index i = 0; i < w.size(); ++i) w(i) = weight(random);
      const TriangleEdgeTopology topology = triangle_edge_topology(mesh.F, static_cast<int>(mesh.V.rows()));
      const Eigen::VectorXd cotan = hodge_star_cotan(mesh.V, mesh.F, w, topology);
      const Eigen::VectorXd geometric = hodge_star_geometric(mesh.V, mesh.F, w, topology);
      for (Eigen::Index e = 0; e < cotan.size(); ++e)
        ASSERT_LE(std::abs(cotan(e) - geometric(e)), 1e-12 * std::max(1.0, std::abs(cotan(e))))
            << "scale " << scale << " edge " << e << ": " << cotan(e) << " vs " << geometric(e);
    }
  }
}

// Liu Eq. 5 is affine in w: star(w) = star(0) + J w exactly.
TEST(HodgeStar, WeightJacobianIsExact) {
  std::mt19937 random(4);
  const PlanMesh mesh = square_grid(7, 2.0, 0.3, random);
  const Eigen::VectorXd w = random_weights(mesh.V.rows(), 0.05, random);
  const TriangleEdgeTopology topology = triangle_edge_topology(mesh.F, static_cast<int>(mesh.V.rows()));
  const Eigen::VectorXd star0 = hodge_star_cotan(mesh.V, mesh.F, Eigen::VectorXd::Zero(w.size()), topology);
  const Eigen::SparseMatrix<double> jacobian = hodge_star_weight_jacobian(mesh.V, mesh.F, topology);
  const Eigen::VectorXd affine = star0 + jacobian * w;
  const Eigen::VectorXd direct = hodge_star_cotan(mesh.V, mesh.F, w, topology);
  EXPECT_LE((affine - direct).cwiseAbs().maxCoeff(), 1e-13);
  // Adding a constant to every weight changes nothing (shift invariance).
  const Eigen::VectorXd shifted = hodge_star_cotan(mesh.V, mesh.F, (w.array() + 0.7).matrix(), topology);
  EXPECT_LE((shifted - direct).cwiseAbs().maxCoeff(), 1e-12);
}

// The polygon form gives each face the centre of its first three corners: the
// triangle form's value on triangles, bit for bit; the four co-circular
// corners of a square share it; NaN where there is no centre.
TEST(HodgeStar, PolygonCircumcentersMatchTriangles) {
  std::mt19937 random(3);
  const PlanMesh mesh = square_grid(5, 1.0, 0.2, random);
  const Eigen::VectorXd w = random_weights(mesh.V.rows(), 0.01, random);
  std::vector<std::vector<int>> faces;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) faces.push_back({mesh.F(f, 0), mesh.F(f, 1), mesh.F(f, 2)});
  EXPECT_EQ(weighted_circumcenters(mesh.V, faces, w), weighted_circumcenters(mesh.V, mesh.F, w));

  Eigen::MatrixX2d square(5, 2);
  square << 0, 0, 1, 0, 1, 1, 0, 1, 2, 0;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(5);
  const std::vector<std::vector<int>> polygons = {{0, 1, 2, 3}, {1, 2}, {0, 1, 4}};
  const Eigen::MatrixX2d centers = weighted_circumcenters(square, polygons, zero);
  EXPECT_NEAR(centers(0, 0), 0.5, 1e-15);
  EXPECT_NEAR(centers(0, 1), 0.5, 1e-15);
  EXPECT_TRUE(std::isnan(centers(1, 0)) && std::isnan(centers(1, 1)));  // two corners
  EXPECT_TRUE(std::isnan(centers(2, 0)) && std::isnan(centers(2, 1)));  // collinear corners
}

// Liu Eq. 7 equals the shoelace area of the power cell of every interior vertex.
TEST(HodgeStar, PowerCellAreaMatchesCellPolygon) {
  std::mt19937 random(5);
  const PlanMesh mesh = square_grid(9, 1.0, 0.2, random);
  const Eigen::VectorXd w = random_weights(mesh.V.rows(), 0.002, random);
  const TriangleEdgeTopology topology = triangle_edge_topology(mesh.F, static_cast<int>(mesh.V.rows()));
  const Eigen::VectorXd star = hodge_star_cotan(mesh.V, mesh.F, w, topology);
  const Eigen::VectorXd areas = power_cell_areas_from_hodge_star(mesh.V, w, topology, star);
  const Eigen::MatrixX2d centers = weighted_circumcenters(mesh.V, mesh.F, w);
  // Shoelace over the dual edges: each interior edge contributes the signed
  // triangle (p_i, c_right, c_left) to vertex i and the reverse to j.
  Eigen::VectorXd shoelace = Eigen::VectorXd::Zero(mesh.V.rows());
  std::vector<bool> boundary_vertex(static_cast<size_t>(mesh.V.rows()), false);
  for (Eigen::Index e = 0; e < topology.edges.rows(); ++e) {
    const int i = topology.edges(e, 0), j = topology.edges(e, 1);
    if (topology.is_boundary(e)) {
      boundary_vertex[i] = boundary_vertex[j] = true;
      continue;
    }
    const Eigen::Vector2d left = centers.row(topology.edge_triangles(e, 0)).transpose();
    const Eigen::Vector2d right = centers.row(topology.edge_triangles(e, 1)).transpose();
    auto signed_area = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
      return 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
    };
    shoelace(i) += signed_area(mesh.V.row(i).transpose(), right, left);
    shoelace(j) += signed_area(mesh.V.row(j).transpose(), left, right);
  }
  int checked = 0;
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) {
    if (boundary_vertex[v]) continue;
    EXPECT_NEAR(areas(v), shoelace(v), 1e-13) << "vertex " << v;
    ++checked;
  }
  EXPECT_EQ(checked, 8 * 8);
  // The cells of interior vertices with zero weights tile the interior: total = sum of Voronoi areas.
}

}  // namespace
}  // namespace voussoir
