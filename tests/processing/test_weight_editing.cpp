// Weight editing (Liu et al. 2013 Sec. 5): the falloff law; unconstrained
// edits end in vertical equilibrium on a regular triangulation; an edit that
// would hide a vertex leaves the scene unchanged (vertices hidden before it
// do not refuse it); Liu Eq. 15 keeps the topology
// with every interior Hodge star above its margin, returns the desired weights
// when they are feasible, and holds fixed (sharp-feature) weights; moving a
// segment point (Fig. 10) keeps the topology and the segment planes.

#include "core/processing/weight_editing.h"

#include <gtest/gtest.h>

#include <random>

#include "core/power/hodge_star.h"
#include "core/power/mesh_from_weights.h"
#include "core/processing/plan_grid_triangulation.h"
#include "core/scene_io.h"
#include "core/vertical_equilibrium.h"
#include "tests/support/editing_scenes.h"
#include "tests/support/scene_equilibrium_residual.h"

namespace voussoir {
namespace {

Scene grid_scene(int n, double scale, unsigned seed, double amplitude = 0.1) {
  Scene scene = test_support::random_weight_grid(n, scale, seed, amplitude).scene;
  const MeshFromWeightsResult mesh = mesh_from_weights(scene);
  EXPECT_TRUE(mesh.success) << mesh.message;
  EXPECT_TRUE(mesh.hidden_vertices.empty());
  store_mesh_from_weights(mesh, scene);
  return scene;
}

Eigen::MatrixX3i triangles_of(const Scene& scene) {
  Eigen::MatrixX3i F(static_cast<Eigen::Index>(scene.faces.size()), 3);
  for (size_t f = 0; f < scene.faces.size(); ++f)
    for (int c = 0; c < 3; ++c) F(static_cast<Eigen::Index>(f), c) = scene.faces[f][static_cast<size_t>(c)];
  return F;
}

using test_support::scene_equilibrium_residual;

double min_interior_star(const Scene& scene) {
  const Eigen::MatrixX3i F = triangles_of(scene);
  const TriangleEdgeTopology topology = triangle_edge_topology(F, scene.num_vertices());
  const Eigen::VectorXd star = hodge_star_cotan(scene.vertices.leftCols<2>(), F, scene.weights, topology);
  double smallest = 1e300;
  for (Eigen::Index e = 0; e < star.size(); ++e)
    if (!topology.is_boundary(e)) smallest = std::min(smallest, star(e));
  return smallest;
}

TEST(WeightEditing, FalloffLaw) {
  Eigen::MatrixXd V(3, 2);
  V << 0, 0, 1, 0, 0, 2;
  const Eigen::VectorXd change = falloff_weight_change(V, 0, 0.5, 2.0);
  EXPECT_DOUBLE_EQ(change(0), 0.5);
  EXPECT_NEAR(change(1), 0.5 * std::exp(-0.5), 1e-15);
  EXPECT_NEAR(change(2), 0.5 * std::exp(-2.0), 1e-15);
}

TEST(WeightEditing, UnconstrainedEditIsInEquilibrium) {
  for (double scale : {1e-2, 1.0, 1e2}) {
    Scene scene = grid_scene(10, scale, 3);
    const double cell = scale / 10;
    const WeightEditResult result = edit_weight_with_falloff(scene, 60, 0.3 * cell * cell, 4 * cell * cell);
    ASSERT_TRUE(result.success) << result.message;
    EXPECT_LT(scene_equilibrium_residual(scene), 1e-9);
    EXPECT_GE(min_interior_star(scene), -1e-9);
    // The same weights again: nothing flips.
    const WeightEditResult again = edit_weights(scene, scene.weights);
    EXPECT_TRUE(again.success);
    EXPECT_TRUE(again.topology_kept);
    EXPECT_EQ(again.edge_flips, 0);
  }
}

TEST(WeightEditing, HidingEditLeavesSceneUnchanged) {
  Scene scene = grid_scene(8, 1.0, 5);
  const std::string before = scene_to_json_text(scene);
  Eigen::VectorXd weights = scene.weights;
  weights(40) -= 1.0;  // lifts the point far above its neighbours' plane: hidden
  const WeightEditResult result = edit_weights(scene, weights);
  EXPECT_FALSE(result.success);
  EXPECT_FALSE(result.hidden_vertices.empty());
  EXPECT_EQ(scene_to_json_text(scene), before);
}

// Vertices hidden before the edit (examples/power/vault_hidden_vertices.json
// has six) are not a reason to refuse it: they stay hidden.
TEST(WeightEditing, VerticesHiddenBeforeTheEditDoNotRefuseIt) {
  Scene scene = read_scene(std::string(VOUSSOIR_SOURCE_DIR) + "/examples/power/vault_hidden_vertices.json");
  const MeshFromWeightsResult mesh = mesh_from_weights(scene);
  ASSERT_TRUE(mesh.success) << mesh.message;
  ASSERT_EQ(mesh.hidden_vertices.size(), 6u);
  store_mesh_from_weights(mesh, scene);
  const Eigen::VectorXd heights = scene.vertices.col(2);
  for (bool keep_topology : {false, true}) {
    Scene edited = scene;
    const Eigen::VectorXd desired = scene.weights + falloff_weight_change(scene.vertices, 84, 2e-4, 0.02);
    const WeightEditResult result =
        keep_topology ? edit_weights_keep_topology(edited, desired) : edit_weights(edited, desired);
    ASSERT_TRUE(result.success) << result.message;
    EXPECT_TRUE(result.hidden_vertices.empty());
    EXPECT_GT((edited.vertices.col(2) - heights).cwiseAbs().maxCoeff(), 1e-6);
    EXPECT_LT(scene_equilibrium_residual(edited), 1e-9);
  }
}

TEST(WeightEditing, Eq15KeepsTopologyAndMargin) {
  for (unsigned seed = 0; seed < 3; ++seed) {
    Scene scene = grid_scene(10, 1.0, seed);
    const Eigen::MatrixX3i before = triangles_of(scene);
    // A strong edit that flips edges when unconstrained.
    Eigen::VectorXd desired = scene.weights + falloff_weight_change(scene.vertices, 55, 0.02, 0.02);
    Scene unconstrained = scene;
    const WeightEditResult free_edit = edit_weights(unconstrained, desired);
    EXPECT_TRUE(!free_edit.success || !free_edit.topology_kept);
    const WeightEditResult result = edit_weights_keep_topology(scene, desired);
    ASSERT_TRUE(result.success) << result.message;
    EXPECT_TRUE(result.topology_kept);
    EXPECT_EQ(triangles_of(scene), before);
    EXPECT_GT(min_interior_star(scene), 0);
    EXPECT_LT(scene_equilibrium_residual(scene), 1e-9);
    EXPECT_LT(result.objective, (scene.weights - desired).squaredNorm() + 1e-12);
  }
}

TEST(WeightEditing, Eq15ReturnsFeasibleDesiredWeights) {
  Scene scene = grid_scene(8, 1.0, 7);
  const Eigen::VectorXd desired = scene.weights + falloff_weight_change(scene.vertices, 40, 1e-5, 0.05);
  const WeightEditResult result = edit_weights_keep_topology(scene, desired);
  ASSERT_TRUE(result.success) << result.message;
  EXPECT_LT((scene.weights - desired).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(WeightEditing, SharpFeatureHoldsFeatureWeights) {
  Scene scene = grid_scene(12, 1.0, 2, 0.0);
  const Eigen::VectorXd before = scene.weights;
  Eigen::MatrixX2d polyline(2, 2);
  polyline << 0.2, 0.5, 0.8, 0.5;
  const std::vector<int> feature = vertices_near_polyline(scene.vertices, polyline, 0.5 / 12);
  ASSERT_FALSE(feature.empty());
  const WeightEditResult result = create_sharp_feature(scene, polyline, 0.004, 0.5 / 12);
  ASSERT_TRUE(result.success) << result.message;
  EXPECT_TRUE(result.topology_kept);
  for (int v : feature) EXPECT_NEAR(scene.weights(v), before(v) + 0.004, 1e-12);
  EXPECT_GT(min_interior_star(scene), 0);
}

// The concave arc segment (tests/support/editing_scenes.h) through mesh_from_weights.
Scene segment_scene(int n) {
  test_support::EditingScene arc = test_support::segment_arc_scene(n);
  Scene& scene = arc.scene;
  const PlanTriangulation& plan = arc.plan;
  for (Eigen::Index f = 0; f < plan.F.rows(); ++f) scene.faces.push_back({plan.F(f, 0), plan.F(f, 1), plan.F(f, 2)});
  MeshFromWeightsOptions options;
  options.initial_triangles = plan.F;
  const MeshFromWeightsResult mesh = mesh_from_weights(scene, options);
  EXPECT_TRUE(mesh.success) << mesh.message;
  EXPECT_TRUE(mesh.hidden_vertices.empty());
  EXPECT_LT(mesh.max_segment_plane_misfit, 1e-9);
  store_mesh_from_weights(mesh, scene);
  return std::move(scene);
}

TEST(WeightEditing, MovedSegmentPointKeepsTopologyAndPlanes) {
  Scene scene = segment_scene(10);
  ASSERT_TRUE(scene.segments);
  ASSERT_EQ(scene.segments->size(), 1u);
  const double h_before = scene.segments->front().h;
  const Eigen::MatrixX3i before = triangles_of(scene);
  Eigen::MatrixX2d points(1, 2);
  points << scene.segments->front().a, scene.segments->front().b + 0.2;
  const WeightEditResult result = edit_segments_keep_topology(scene, points);
  ASSERT_TRUE(result.success) << result.message;
  EXPECT_TRUE(result.topology_kept);
  EXPECT_EQ(triangles_of(scene), before);
  EXPECT_LT(result.max_segment_plane_misfit, 1e-9);
  EXPECT_NEAR(scene.segments->front().b, points(0, 1), 1e-12);
  EXPECT_NE(scene.segments->front().h, h_before);
  EXPECT_GT(min_interior_star(scene), 0);
  EXPECT_LT(scene_equilibrium_residual(scene), 1e-9);
}

}  // namespace
}  // namespace voussoir
