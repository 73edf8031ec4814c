// Interactive weight editing session: every edit ends in vertical equilibrium
// (the reused factor only preconditions CG), agrees with the mesh_from_weights
// path (edit_weights) on heights and force densities, survives edge flips,
// and a hiding edit keeps the previous state.

#include "core/processing/weight_edit_session.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

#include "core/power/mesh_from_weights.h"
#include "core/processing/plan_grid_triangulation.h"
#include "core/input_error.h"
#include "core/processing/weight_editing.h"
#include "core/processing/weighted_edge_flips.h"
#include "tests/support/editing_scenes.h"

namespace voussoir {
namespace {

Scene grid_scene(int n, unsigned seed) {
  test_support::EditingScene grid = test_support::random_weight_grid(n, 1.0, seed);
  Scene& scene = grid.scene;
  PlanTriangulation& plan = grid.plan;
  EXPECT_TRUE(flip_to_locally_regular(plan.V, scene.weights, plan.F).success);
  for (Eigen::Index f = 0; f < plan.F.rows(); ++f) scene.faces.push_back({plan.F(f, 0), plan.F(f, 1), plan.F(f, 2)});
  return std::move(scene);
}

TEST(WeightEditSession, EditsStayInEquilibriumAndMatchMeshFromWeights) {
  for (unsigned seed = 0; seed < 3; ++seed) {
    const Scene scene = grid_scene(16, seed);
    WeightEditSession session(scene);
    const Eigen::VectorXd base = scene.weights;
    int flips = 0;
    for (int k = 1; k <= 15; ++k) {
      const Eigen::VectorXd weights = base + falloff_weight_change(scene.vertices, 17 * 8 + 8, 1.5 * k / (15.0 * 256), 0.01);
      const WeightEditResult result = session.set_weights(weights);
      ASSERT_TRUE(result.success) << result.message;
      flips += result.edge_flips;
      EXPECT_LT(session.relative_residual(), 1e-9);
    }
    EXPECT_GT(flips, 0) << "the drag should flip some edges";
    // The same weights through mesh_from_weights from the session's triangulation.
    Scene reference = scene;
    reference.weights = session.weights();
    MeshFromWeightsOptions options;
    options.initial_triangles = session.triangles();
    const MeshFromWeightsResult mesh = mesh_from_weights(reference, options);
    ASSERT_TRUE(mesh.success);
    EXPECT_EQ(mesh.edge_flips, 0);
    EXPECT_LT((mesh.heights - session.heights()).cwiseAbs().maxCoeff(), 1e-9 * (1 + session.heights().cwiseAbs().maxCoeff()));
  }
}

TEST(WeightEditSession, DragBackAndForthReusesTheWidenedPattern) {
  // The pattern only widens, so after the first sweep a drag that flips the
  // same edges back and forth builds it no more; every edit stays in
  // equilibrium with the explicit zeros of flipped-away edges in the matrix.
  const Scene scene = grid_scene(16, 4);
  WeightEditSession session(scene);
  const Eigen::VectorXd base = scene.weights;
  int flips = 0, builds_after_first_sweep = -1;
  for (int sweep = 0; sweep < 3; ++sweep) {
    for (int k = 0; k <= 20; ++k) {
      const double phase = 2 * M_PI * k / 20.0;
      const Eigen::VectorXd weights =
          base + falloff_weight_change(scene.vertices, 17 * 8 + 8, 2.0 * std::sin(phase) / 256, 0.01);
      const WeightEditResult result = session.set_weights(weights);
      ASSERT_TRUE(result.success) << result.message;
      flips += result.edge_flips;
      EXPECT_LT(session.relative_residual(), 1e-9);
    }
    if (sweep == 0) builds_after_first_sweep = session.pattern_builds();
  }
  EXPECT_GT(flips, 0) << "the drag should flip some edges";
  EXPECT_EQ(session.pattern_builds(), builds_after_first_sweep);
  EXPECT_LE(session.pattern_builds(), 1 + flips);
}

TEST(WeightEditSession, HidingEditKeepsPreviousState) {
  const Scene scene = grid_scene(10, 4);
  WeightEditSession session(scene);
  const Eigen::VectorXd heights = session.heights();
  const Eigen::MatrixX3i triangles = session.triangles();
  Eigen::VectorXd weights = scene.weights;
  weights(5 * 11 + 5) -= 1.0;
  const WeightEditResult result = session.set_weights(weights);
  EXPECT_FALSE(result.success);
  EXPECT_EQ(session.triangles(), triangles);
  EXPECT_EQ(session.heights(), heights);
  EXPECT_EQ(session.weights(), scene.weights);
}

// edit_weights routed through a session (WeightEditOptions::session) gives the
// mesh_from_weights path's weights, force densities and heights, and a refused
// edit leaves the scene unchanged.
TEST(WeightEditSession, EditWeightsThroughSessionMatchesMeshFromWeightsPath) {
  for (unsigned seed = 0; seed < 4; ++seed) {
    Scene fast = grid_scene(14, 10 + seed);
    Scene reference = fast;
    WeightEditSession session(fast);
    WeightEditOptions options;
    options.session = &session;
    int applied = 0;
    for (int k = 1; k <= 6; ++k) {
      const Eigen::VectorXd weights =
          fast.weights + falloff_weight_change(fast.vertices, 15 * 7 + 7, (seed % 2 ? 1.0 : -0.5) * k / (10.0 * 196), 0.02);
      const WeightEditResult a = edit_weights(fast, weights, options);
      const WeightEditResult b = edit_weights(reference, weights);
      ASSERT_EQ(a.success, b.success) << a.message << " / " << b.message;
      if (!a.success) continue;
      ++applied;
      EXPECT_FALSE(fast.force_diagram.has_value());
      EXPECT_EQ(fast.weights, reference.weights);
      ASSERT_EQ(fast.edges.rows(), reference.edges.rows());
      const double scale = 1 + reference.vertices.col(2).cwiseAbs().maxCoeff();
      EXPECT_LT((fast.vertices.col(2) - reference.vertices.col(2)).cwiseAbs().maxCoeff(), 1e-8 * scale);
      // Same edges (as sets) carry the same force densities, except between two
      // supported vertices: there mesh_from_weights writes 0 and the session keeps
      // the star; neither enters the equilibrium.
      std::vector<bool> supported(static_cast<size_t>(fast.num_vertices()), false);
      for (int v : fast.supports) supported[static_cast<size_t>(v)] = true;
      std::map<std::pair<int, int>, double> stars;
      for (Eigen::Index e = 0; e < reference.edges.rows(); ++e)
        stars[std::minmax(reference.edges(e, 0), reference.edges(e, 1))] = reference.force_densities(e);
      const double star_scale = 1 + reference.force_densities.cwiseAbs().maxCoeff();
      for (Eigen::Index e = 0; e < fast.edges.rows(); ++e) {
        const auto it = stars.find(std::minmax(fast.edges(e, 0), fast.edges(e, 1)));
        ASSERT_NE(it, stars.end()) << "edge " << fast.edges(e, 0) << "-" << fast.edges(e, 1) << " only in the session's";
        if (supported[static_cast<size_t>(fast.edges(e, 0))] && supported[static_cast<size_t>(fast.edges(e, 1))]) continue;
        EXPECT_NEAR(fast.force_densities(e), it->second, 1e-9 * star_scale);
      }
    }
    EXPECT_GE(applied, 3);
    // A hiding edit: refused, nothing changed.
    const Scene before = fast;
    Eigen::VectorXd hiding = fast.weights;
    hiding(7 * 15 + 7) -= 1.0;
    const WeightEditResult refused = edit_weights(fast, hiding, options);
    EXPECT_FALSE(refused.success);
    EXPECT_EQ(fast.weights, before.weights);
    EXPECT_EQ(fast.vertices, before.vertices);
    EXPECT_EQ(fast.faces, before.faces);
  }
}

TEST(WeightEditSession, RejectsUnsupportedBoundary) {
  Scene scene = grid_scene(6, 1);
  scene.supports.erase(scene.supports.begin());
  EXPECT_THROW(WeightEditSession session(scene), InputError);
}

}  // namespace
}  // namespace voussoir
