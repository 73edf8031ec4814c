// Sampled two-sided Hausdorff distance: exact identities on simple meshes.

#include "core/bestfit/hausdorff_distance.h"

#include <Eigen/Geometry>  // cross
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/bestfit/form_diagram_grid.h"

namespace voussoir {
namespace {

TriangleMesh lifted_grid(int cells, double (*height)(double, double), double size = 1) {
  const FormDiagram grid = rectangle_grid(0, 0, size, size, cells, cells);
  Eigen::MatrixX3d vertices(grid.vertices.rows(), 3);
  for (Eigen::Index v = 0; v < vertices.rows(); ++v)
    vertices.row(v) << grid.vertices(v, 0), grid.vertices(v, 1), height(grid.vertices(v, 0), grid.vertices(v, 1));
  return triangle_mesh(vertices, grid.faces);
}

TEST(HausdorffDistance, IdenticalSurfacesAreAtZero) {
  const TriangleMesh a = lifted_grid(8, [](double x, double y) { return x * y; });
  EXPECT_LT(hausdorff_distance(a, a), 1e-15);
}

TEST(HausdorffDistance, ParallelPlanesAtTheirOffset) {
  for (double scale : {1e-3, 1.0, 1e3}) {
    const FormDiagram grid = rectangle_grid(0, 0, scale, scale, 5, 5);
    Eigen::MatrixX3d low(grid.vertices.rows(), 3), high(grid.vertices.rows(), 3);
    low << grid.vertices, Eigen::VectorXd::Zero(grid.vertices.rows());
    high = low;
    high.col(2).array() += 0.01 * scale;
    // Offsetting vertically by d: every sample is exactly d from the other plane
    // (the nearest point lies straight above or below).
    EXPECT_NEAR(hausdorff_distance(triangle_mesh(low, grid.faces), triangle_mesh(high, grid.faces)), 0.01 * scale,
                1e-12 * scale);
  }
}

TEST(HausdorffDistance, SymmetricAndSeesASpikeOnEitherSide) {
  const TriangleMesh flat = lifted_grid(10, [](double, double) { return 0.0; });
  TriangleMesh spiky = flat;
  spiky.vertices(60, 2) = 0.2;  // an interior vertex raised
  const double forward = hausdorff_distance(flat, spiky), backward = hausdorff_distance(spiky, flat);
  EXPECT_DOUBLE_EQ(forward, backward);
  EXPECT_NEAR(forward, 0.2, 1e-12);  // the spike's tip is a sample (a corner)
}

// The farthest sample is the spike's tip, on the spiky mesh whichever comes
// first, at a distance that is the result; small meshes (one thread) and
// large ones (two directions on two threads) alike.
TEST(HausdorffDistance, WorstSampleIsTheSpikesTipOnItsMesh) {
  for (int cells : {10, 110}) {
    const TriangleMesh flat = lifted_grid(cells, [](double, double) { return 0.0; });
    TriangleMesh spiky = flat;
    const Eigen::Index tip = (cells + 1) * (cells / 2) + cells / 3;
    spiky.vertices(tip, 2) = 0.2;
    for (bool spiky_first : {true, false}) {
      HausdorffWorst worst;
      worst.on_first = !spiky_first;
      const double d = spiky_first ? hausdorff_distance(spiky, flat, 1.0 / cells, nullptr, 400, &worst)
                                   : hausdorff_distance(flat, spiky, 1.0 / cells, nullptr, 400, &worst);
      EXPECT_NEAR(d, 0.2, 1e-15);
      EXPECT_EQ(worst.on_first, spiky_first) << cells;
      EXPECT_LT((worst.sample - spiky.vertices.row(tip).transpose()).norm(), 1e-15) << cells;
    }
  }
}

// Point-to-triangle distance, independently of the library's: the plane
// when the foot point is inside (barycentric coordinates >= 0), else the
// nearest of the three edges.
double point_triangle_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                               const Eigen::Vector3d& c) {
  const Eigen::Vector3d normal = (b - a).cross(c - a);
  const Eigen::Vector3d foot = p - normal * (normal.dot(p - a) / normal.squaredNorm());
  const double area = normal.norm();
  const double u = (c - b).cross(foot - b).dot(normal) / (area * area);
  const double v = (a - c).cross(foot - c).dot(normal) / (area * area);
  if (u >= 0 && v >= 0 && u + v <= 1) return (p - foot).norm();
  auto segment = [&p](const Eigen::Vector3d& s, const Eigen::Vector3d& t) {
    const double along = std::clamp((p - s).dot(t - s) / (t - s).squaredNorm(), 0.0, 1.0);
    return (p - (s + along * (t - s))).norm();
  };
  return std::min({segment(a, b), segment(b, c), segment(c, a)});
}

// The sampled one-sided distance with every triangle of `to` tried for every sample.
double one_sided_by_every_triangle(const TriangleMesh& from, const TriangleMesh& to, double spacing) {
  auto corner = [](const TriangleMesh& mesh, Eigen::Index t, int k) -> Eigen::Vector3d {
    return mesh.vertices.row(mesh.triangles(t, k)).transpose();
  };
  double worst = 0;
  for (Eigen::Index t = 0; t < from.triangles.rows(); ++t) {
    const Eigen::Vector3d a = corner(from, t, 0), b = corner(from, t, 1), c = corner(from, t, 2);
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const int k = std::max(1, static_cast<int>(std::ceil(longest / spacing)));
    for (int i = 0; i <= k; ++i)
      for (int j = 0; i + j <= k; ++j) {
        const Eigen::Vector3d p = a + (b - a) * (double(i) / k) + (c - a) * (double(j) / k);
        double best = std::numeric_limits<double>::infinity();
        for (Eigen::Index s = 0; s < to.triangles.rows(); ++s)
          best = std::min(best, point_triangle_distance(p, corner(to, s, 0), corner(to, s, 1), corner(to, s, 2)));
        worst = std::max(worst, best);
      }
  }
  return worst;
}

// The nearest-triangle search finds the nearest triangle: the same distance
// as trying every triangle, on meshes near each other and far apart.
// From 20,000 triangles on both sides the two directions run on two threads:
// a spike seen by either direction alone (the raised tip is a sample of its
// own mesh, 0.2 above the flat one) is the distance, whichever mesh comes
// first, and both orders do the same work.
TEST(HausdorffDistance, LargeMeshesOnTwoThreadsSeeASpikeOnEitherSide) {
  const int cells = 110;  // 24,200 triangles a mesh
  const TriangleMesh flat = lifted_grid(cells, [](double, double) { return 0.0; });
  TriangleMesh spiky = flat;
  spiky.vertices((cells + 1) * (cells / 2) + cells / 2, 2) = 0.2;
  const double spacing = 1.0 / cells;
  HausdorffWork forward_work, backward_work;
  EXPECT_NEAR(hausdorff_distance(spiky, flat, spacing, &forward_work), 0.2, 1e-15);
  EXPECT_NEAR(hausdorff_distance(flat, spiky, spacing, &backward_work), 0.2, 1e-15);
  EXPECT_GT(forward_work.samples, 0);
  EXPECT_EQ(forward_work.samples, backward_work.samples);
}

TEST(HausdorffDistance, EqualsTheDistanceOverEveryTriangle) {
  const TriangleMesh wavy = lifted_grid(6, [](double x, double y) { return 0.3 * std::sin(7 * x) * std::cos(5 * y); });
  for (double lift : {0.0, 0.05, 10.0, 1e4}) {
    TriangleMesh other = lifted_grid(5, [](double x, double y) { return x * x - y; });
    other.vertices.col(2).array() += lift;
    other.vertices(7, 2) += 0.4;
    const double spacing = 0.1;
    const double expected =
        std::max(one_sided_by_every_triangle(wavy, other, spacing), one_sided_by_every_triangle(other, wavy, spacing));
    EXPECT_NEAR(hausdorff_distance(wavy, other, spacing), expected, 1e-12 * (1 + lift)) << "lift " << lift;
  }
}

// A surface far from the other (the state a failed fit reached, heights
// 1e3 x the plan's extent): a query still tests a few triangles, not all of
// them (a plan-grid search bounded by the plan distance alone tested every
// triangle per sample, hours at 20k vertices).
TEST(HausdorffDistance, FarSurfaceTestsFewTrianglesPerSample) {
  const TriangleMesh flat = lifted_grid(60, [](double, double) { return 0.0; });  // 7,200 triangles
  TriangleMesh far = flat;
  far.vertices.col(2).array() += 1e3;
  HausdorffWork work;
  EXPECT_NEAR(hausdorff_distance(flat, far, 0, &work), 1e3, 1e-9);
  ASSERT_GT(work.samples, 2 * flat.triangles.rows());
  EXPECT_LT(work.triangle_tests, 64 * work.samples);
}

}  // namespace
}  // namespace voussoir
