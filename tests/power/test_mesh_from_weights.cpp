// The 3D mesh from weights (Liu et al. 2013 Sec. 3.4 steps 1-5; the command:
// tests/cli/test_cli_from_weights.cpp): vertical equilibrium residuals, regularity, the CGAL path
// against the flip path, hidden-vertex heights, loads from power-cell areas,
// reuse of the symbolic factorisation, boundary segments, input errors.

#include "core/power/mesh_from_weights.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>

#include "core/input_error.h"
#include "core/scene_io.h"
#include "core/vertical_equilibrium.h"
#include "tests/support/param_name.h"

namespace voussoir {
namespace {

const std::string examples = std::string(VOUSSOIR_SOURCE_DIR) + "/examples/power/";

// Random points in [0, scale]^2 with the square's corners and side points
// (weight 0) supported; interior weights random.
Scene random_square_scene(int n, double scale, double spread, std::mt19937& random) {
  std::uniform_real_distribution<double> unit(0, 1);
  const int per_side = 8;
  Scene scene;
  scene.vertices.resize(n + 4 * per_side, 3);
  scene.weights = Eigen::VectorXd::Zero(n + 4 * per_side);
  int v = 0;
  for (int side = 0; side < 4; ++side)
    for (int k = 0; k < per_side; ++k) {
      const double t = scale * k / per_side;
      const double x = side == 0 ? t : side == 1 ? scale : side == 2 ? scale - t : 0;
      const double y = side == 0 ? 0 : side == 1 ? t : side == 2 ? scale : scale - t;
      scene.vertices.row(v) << x, y, 0.1 * scale * unit(random);
      scene.supports.push_back(v++);
    }
  for (int i = 0; i < n; ++i, ++v) {
    scene.vertices.row(v) << scale * (0.02 + 0.96 * unit(random)), scale * (0.02 + 0.96 * unit(random)), 0;
    scene.weights(v) = spread * scale * scale / n * unit(random);
  }
  scene.loads = Eigen::VectorXd::Constant(v, scale * scale / n);
  return scene;
}

// Independent residual check: sum_j q_ij (z_i - z_j) - F_i at unsupported visible vertices.
double max_relative_residual(const Scene& scene, const MeshFromWeightsResult& result) {
  std::vector<bool> held = scene.supported_mask();
  for (int v : result.hidden_vertices) held[static_cast<size_t>(v)] = true;
  const Eigen::VectorXd residuals =
      vertical_equilibrium_residuals(result.edges, result.force_densities, result.loads, result.heights, held);
  const double load_scale = result.loads.cwiseAbs().maxCoeff();
  return residuals.cwiseAbs().maxCoeff() / load_scale;
}

TEST(MeshFromWeights, RandomConvexScenesCgalPathEqualsFlipPath) {
  std::mt19937 random(31);
  int hidden = 0;
  for (double scale : {1e-2, 1.0, 1e2}) {
    for (int trial = 0; trial < 6; ++trial) {
      const Scene scene = random_square_scene(60 + 40 * trial, scale, trial % 2 ? 3.0 : 0.3, random);
      const MeshFromWeightsResult cgal = mesh_from_weights(scene);
      ASSERT_TRUE(cgal.success) << cgal.message;
      EXPECT_EQ(cgal.triangulation_method, TriangulationMethod::CgalRegular);
      MeshFromWeightsOptions options;
      options.always_flip = true;
      const MeshFromWeightsResult flipped = mesh_from_weights(scene, options);
      ASSERT_TRUE(flipped.success) << flipped.message;
      EXPECT_EQ(flipped.hidden_vertices, cgal.hidden_vertices);
      EXPECT_TRUE(cgal.non_regular_edges.empty());
      EXPECT_TRUE(flipped.non_regular_edges.empty());
      EXPECT_LT(cgal.max_relative_residual, 1e-9);
      EXPECT_LT(max_relative_residual(scene, cgal), 1e-9);
      EXPECT_LT(max_relative_residual(scene, flipped), 1e-9);
      // Same triangulation, so the same heights everywhere (hidden ones too).
      EXPECT_LT((cgal.heights - flipped.heights).cwiseAbs().maxCoeff(), 1e-9 * scale);
      for (Eigen::Index e = 0; e < cgal.force_densities.size(); ++e) EXPECT_GE(cgal.force_densities(e), -1e-10);
      // Vaults rise above their supports under downward loads.
      for (int v = 0; v < scene.num_vertices(); ++v) EXPECT_GT(cgal.heights(v), -1e-12 * scale);
      // Force diagram: one vertex per triangle, edges aligned.
      EXPECT_EQ(cgal.power_vertices.rows(), cgal.triangles.rows());
      EXPECT_EQ(cgal.power_edges.rows(), cgal.edges.rows());
      hidden += static_cast<int>(cgal.hidden_vertices.size());
    }
  }
  EXPECT_GT(hidden, 5);
}

TEST(MeshFromWeights, HiddenVertexLiesOnItsLiftedTriangle) {
  Scene scene = read_scene(examples + "vault_hidden_vertices.json");
  const MeshFromWeightsResult result = mesh_from_weights(scene);
  ASSERT_TRUE(result.success) << result.message;
  EXPECT_EQ(result.hidden_vertices.size(), 6u);
  // Removing the hidden vertices from the input changes nothing else.
  auto cross2 = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); };
  for (int v : result.hidden_vertices) {
    const Eigen::Vector2d p = scene.vertices.row(v).head<2>().transpose();
    bool found = false;
    for (Eigen::Index f = 0; f < result.triangles.rows() && !found; ++f) {
      Eigen::Vector3d corner[3];
      for (int c = 0; c < 3; ++c) {
        corner[c] << scene.vertices(result.triangles(f, c), 0), scene.vertices(result.triangles(f, c), 1),
            result.heights(result.triangles(f, c));
      }
      const Eigen::Vector2d a = corner[0].head<2>(), b = corner[1].head<2>(), c = corner[2].head<2>();
      const double area = cross2(b - a, c - a);
      const double la = cross2(b - p, c - p) / area, lb = cross2(c - p, a - p) / area, lc = 1 - la - lb;
      if (std::min({la, lb, lc}) < -1e-12) continue;
      found = true;
      EXPECT_NEAR(result.heights(v), la * corner[0].z() + lb * corner[1].z() + lc * corner[2].z(), 1e-12);
    }
    EXPECT_TRUE(found);
  }
}

TEST(MeshFromWeights, LoadsFromPowerCellAreasAndWorkspaceReuse) {
  std::mt19937 random(41);
  Scene scene = random_square_scene(200, 1.0, 0.5, random);
  MeshFromWeightsWorkspace workspace;
  MeshFromWeightsOptions options;
  options.load_density_over_power_cell_area = 2.5;
  options.workspace = &workspace;
  const MeshFromWeightsResult first = mesh_from_weights(scene, options);
  ASSERT_TRUE(first.success) << first.message;
  EXPECT_FALSE(first.reused_symbolic_factorisation);
  for (int v = 0; v < scene.num_vertices(); ++v)
    EXPECT_DOUBLE_EQ(first.loads(v), first.closed_cells[static_cast<size_t>(v)] ? 2.5 * first.power_cell_areas(v) : 0.0);
  EXPECT_LT(first.max_relative_residual, 1e-9);
  // Tiny weight change: same connectivity, the symbolic analysis is reused.
  scene.weights *= 1.0 + 1e-9;
  const MeshFromWeightsResult second = mesh_from_weights(scene, options);
  ASSERT_TRUE(second.success);
  EXPECT_TRUE(second.reused_symbolic_factorisation);
  EXPECT_LT((second.heights - first.heights).cwiseAbs().maxCoeff(), 1e-6);
  // Editing: restart the flips from the previous triangulation.
  options.initial_triangles = second.triangles;
  scene.weights *= 1.05;
  const MeshFromWeightsResult third = mesh_from_weights(scene, options);
  ASSERT_TRUE(third.success) << third.message;
  EXPECT_EQ(third.triangulation_method, TriangulationMethod::InitialFlips);
  EXPECT_TRUE(third.non_regular_edges.empty());
  options.initial_triangles.resize(0, 3);
  const MeshFromWeightsResult reference = mesh_from_weights(scene, options);
  EXPECT_LT((third.heights - reference.heights).cwiseAbs().maxCoeff(), 1e-9);
}

// The power examples that hold weights only, one test each.
class MeshFromWeightsOnExample : public testing::TestWithParam<const char*> {};

TEST_P(MeshFromWeightsOnExample, SatisfiesEquilibriumAndBoundaryConditions) {
  const std::string name = std::string(GetParam()) + ".json";
  const Scene scene = read_scene(examples + name);
  MeshFromWeightsOptions options;
  options.source = name;
  const MeshFromWeightsResult result = mesh_from_weights(scene, options);
  ASSERT_TRUE(result.success) << result.message;
  EXPECT_TRUE(result.non_regular_edges.empty());
  EXPECT_LT(result.max_relative_residual, 1e-9);
  EXPECT_LT(max_relative_residual(scene, result), 1e-9);
  EXPECT_LT(result.max_segment_plane_misfit, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Examples, MeshFromWeightsOnExample,
                         testing::Values("convex_vault", "vault_supported_hole", "vault_unsupported_concave_segment",
                                         "vault_hidden_vertices"),
                         test_support::ParamName());

TEST(MeshFromWeights, UnsupportedConcaveSegmentIsOnePlaneWithHangingArc) {
  const Scene concave = read_scene(examples + "vault_unsupported_concave_segment.json");
  const MeshFromWeightsResult result = mesh_from_weights(concave);
  ASSERT_EQ(result.segments.size(), 1u);
  EXPECT_EQ(result.segments[0].vertices.size(), 13u);  // 11 unsupported arc vertices + 2 supported corners
  ASSERT_TRUE(concave.segments && concave.segments->size() == 1u);
  EXPECT_NEAR(result.segments[0].a, concave.segments->front().a, 1e-9);
  EXPECT_NEAR(result.segments[0].b, concave.segments->front().b, 1e-9);
  // The unsupported arc vertices hang above the ground, with closed cells.
  for (size_t k = 1; k + 1 < result.segments[0].vertices.size(); ++k) {
    const int v = result.segments[0].vertices[k];
    EXPECT_TRUE(result.closed_cells[static_cast<size_t>(v)]);
    EXPECT_GT(result.power_cell_areas(v), 0.0);
    EXPECT_GT(result.heights(v), 0.0);
  }
}

TEST(MeshFromWeights, UnsupportedHoleIsOneClosedSegment) {
  // Square [0,1]^2 supported on its boundary, a free 12-gon hole; weights 0
  // put every hole vertex on the plane whose (a, b) is the hole's centre.
  Scene scene;
  std::vector<Eigen::Vector3d> points;
  std::vector<int> outer, hole;
  for (int k = 0; k < 40; ++k) {
    const int side = k / 10;
    const double t = (k % 10) / 10.0;
    const double x = side == 0 ? t : side == 1 ? 1 : side == 2 ? 1 - t : 0;
    const double y = side == 0 ? 0 : side == 1 ? t : side == 2 ? 1 : 1 - t;
    outer.push_back(static_cast<int>(points.size()));
    points.emplace_back(x, y, 0);
  }
  for (int k = 0; k < 12; ++k) {
    const double angle = -2 * M_PI * k / 12;
    hole.push_back(static_cast<int>(points.size()));
    points.emplace_back(0.5 + 0.2 * std::cos(angle), 0.5 + 0.2 * std::sin(angle), 0);
  }
  std::mt19937 random(5);
  std::uniform_real_distribution<double> unit(0, 1);
  while (points.size() < 300) {
    const double x = 0.03 + 0.94 * unit(random), y = 0.03 + 0.94 * unit(random);
    if (std::hypot(x - 0.5, y - 0.5) > 0.25) points.emplace_back(x, y, 0);
  }
  scene.vertices.resize(static_cast<Eigen::Index>(points.size()), 3);
  for (size_t i = 0; i < points.size(); ++i) scene.vertices.row(static_cast<Eigen::Index>(i)) = points[i].transpose();
  scene.weights = Eigen::VectorXd::Zero(scene.num_vertices());
  scene.supports = outer;
  scene.loads = Eigen::VectorXd::Constant(scene.num_vertices(), 1e-3);
  scene.boundary = DomainLoops{outer, {hole}};
  const MeshFromWeightsResult result = mesh_from_weights(scene);
  ASSERT_TRUE(result.success) << result.message;
  ASSERT_EQ(result.segments.size(), 1u);
  EXPECT_TRUE(result.segments[0].closed);
  EXPECT_NEAR(result.segments[0].a, 0.5, 1e-12);
  EXPECT_NEAR(result.segments[0].b, 0.5, 1e-12);
  EXPECT_LT(result.max_relative_residual, 1e-9);
  EXPECT_TRUE(result.non_regular_edges.empty());
  for (int v : hole) {
    EXPECT_TRUE(result.closed_cells[static_cast<size_t>(v)]);
    EXPECT_GT(result.heights(v), 0.0);
  }
}

TEST(MeshFromWeights, InputErrors) {
  Scene scene = read_scene(examples + "convex_vault.json");
  Scene missing_weights = scene;
  missing_weights.weights.resize(0);
  EXPECT_THROW(mesh_from_weights(missing_weights), InputError);
  Scene unsupported_corner = scene;
  unsupported_corner.supports.erase(unsupported_corner.supports.begin());  // vertex 0, a corner
  try {
    mesh_from_weights(unsupported_corner);
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.element(), "vertices[0]");
  }
  Scene inconsistent = read_scene(examples + "vault_unsupported_concave_segment.json");
  BoundarySegment second = inconsistent.segments->front();
  second.h += 0.1;
  inconsistent.segments->push_back(second);
  EXPECT_THROW(mesh_from_weights(inconsistent), InputError);
  // A vertex inside the hole is outside the domain.
  Scene in_hole = read_scene(examples + "vault_supported_hole.json");
  const int extra = in_hole.num_vertices();
  in_hole.vertices.conservativeResize(extra + 1, 3);
  in_hole.vertices.row(extra) << 0.5, 0.5, 0;
  in_hole.weights.conservativeResize(extra + 1);
  in_hole.weights(extra) = 0;
  in_hole.loads.conservativeResize(extra + 1);
  in_hole.loads(extra) = 0;
  try {
    mesh_from_weights(in_hole);
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.element(), "vertices[" + std::to_string(extra) + "]");
  }
}

}  // namespace
}  // namespace voussoir
