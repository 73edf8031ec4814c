// "Does it stand?" in the viewer, GL-free: the stand step fills the scene's
// verdict and the blocks view shows it (per-block interface force, the
// interface resultants, the failing blocks, the point load); the simulate
// step's motion places the blocks frame by frame, where they are drawn and
// picked. Scene: tests/data/blocks_barrel.json (18 blocks).

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <memory>

#include "app/viewer/block_geometry.h"
#include "app/viewer/block_view.h"
#include "app/viewer/camera.h"
#include "app/viewer/pipeline_steps.h"
#include "app/viewer/scene_geometry.h"
#include "app/viewer/view_builder.h"
#include "app/viewer/view_picking.h"
#include "core/scene_io.h"

using namespace voussoir;
using namespace voussoir::viewer;

namespace {

Scene barrel() { return read_scene(std::string(VOUSSOIR_SOURCE_DIR) + "/tests/data/blocks_barrel.json"); }

Scene run_stand_step(PipelineStep step, const PipelineParameters& parameters, const Scene& scene,
          std::shared_ptr<RigidBodySimulationResult> motion = nullptr) {
  BackgroundJob::State state;
  return pipeline_step_work(step, parameters, "blocks_barrel.json", std::move(motion))(scene, state);
}

const BlockQuantity* quantity(const BlockGeometry& blocks, const std::string& name) {
  for (const auto& q : blocks.quantities)
    if (q.name == name) return &q;
  return nullptr;
}

const CurveNetwork* network(const ViewContents& view, const std::string& name) {
  for (const auto& n : view.networks)
    if (n.name == name) return &n;
  return nullptr;
}

}  // namespace

TEST(ViewerStand, StandStepShowsInterfaceForcesPerBlockAndAsSegments) {
  ASSERT_TRUE(pipeline_step_named("stand") && pipeline_step_named("simulate"));
  // The barrel test assembly needs mu >= 0.7066 (`voussoir stand`: blocks 2 and 16 slide at 0.7).
  PipelineParameters parameters;
  parameters.stand_friction = 0.8;
  const Scene solved = run_stand_step(PipelineStep::Stand, parameters, barrel());
  ASSERT_TRUE(solved.stand.has_value());
  ASSERT_TRUE(solved.stand->stands);
  EXPECT_EQ(solved.stand->friction, 0.8);
  const SceneGeometry g = build_scene_geometry(solved);
  const BlockQuantity* force = quantity(g.blocks, "interface force");
  ASSERT_NE(force, nullptr);
  ASSERT_EQ(force->values.size(), g.blocks.num_blocks());
  EXPECT_EQ(quantity(g.blocks, "cannot stand"), nullptr);
  // Each block's value is the largest resultant through one of its interfaces.
  Eigen::VectorXd expected = Eigen::VectorXd::Zero(g.blocks.num_blocks());
  int drawn = 0;
  for (const auto& interface : solved.stand->interfaces) {
    for (int b : {interface.a, interface.b})
      if (b >= 0) expected[b] = std::max(expected[b], interface.resultant.norm());
    drawn += interface.b >= 0;
  }
  EXPECT_LT((force->values - expected).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_GT(force->values.minCoeff(), 0) << "every block carries load";

  DisplayOptions options;
  options.block_coloring = BlockColoring::Quantity;
  options.block_quantity = "interface force";
  const std::vector<ViewContents> views = build_views(g, options);
  const ViewContents& view = views[kBlocksView];
  EXPECT_NE(view.title.find("stands"), std::string::npos) << view.title;
  EXPECT_EQ(view.legend_label, "interface force");
  const CurveNetwork* segments = network(view, "interface forces");
  ASSERT_NE(segments, nullptr);
  ASSERT_EQ(int(segments->edges.size()), drawn);
  // Segments start at the centres of pressure and point along the resultants.
  size_t k = 0;
  for (const auto& interface : solved.stand->interfaces) {
    if (interface.b < 0) continue;
    const glm::vec3 from = segments->nodes[segments->edges[k].x], to = segments->nodes[segments->edges[k].y];
    ++k;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(from[c], interface.point[c], 1e-5);
    const Eigen::Vector3d along(to.x - from.x, to.y - from.y, to.z - from.z);
    if (interface.resultant.norm() > 1e-9 * force->values.maxCoeff())
      EXPECT_GT(along.normalized().dot(interface.resultant.normalized()), 1 - 1e-5);
  }
  options.show_interface_forces = false;
  const std::vector<ViewContents> hidden = build_views(g, options);
  EXPECT_EQ(network(hidden[kBlocksView], "interface forces"), nullptr);
}

TEST(ViewerStand, PointLoadOnAClickedBlockIsReportedAndDrawn) {
  PipelineParameters parameters;
  parameters.stand_friction = 0.8;
  parameters.stand_load_block = 9;
  parameters.stand_load_weights = 2;
  const Scene scene = barrel();
  const Scene loaded = run_stand_step(PipelineStep::Stand, parameters, scene);
  ASSERT_TRUE(loaded.stand.has_value());
  EXPECT_EQ(loaded.stand->load_block, 9);
  const double weight = scene.blocks->blocks[9].mass * 9.81;
  EXPECT_NEAR(loaded.stand->load.z(), -2 * weight, 1e-9 * weight);
  EXPECT_FALSE(loaded.stand->load_status.empty());
  const SceneGeometry g = build_scene_geometry(loaded);
  const std::vector<ViewContents> views = build_views(g, DisplayOptions());
  const CurveNetwork* arrow = network(views[kBlocksView], "point load");
  ASSERT_NE(arrow, nullptr);
  ASSERT_EQ(arrow->nodes.size(), 2u);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(arrow->nodes[1][c], g.blocks.blocks[9].centroid[c], 1e-5);
  EXPECT_GT(arrow->nodes[0].z, arrow->nodes[1].z) << "the arrow points down onto the block";
}

TEST(ViewerStand, FailingBlocksAreAQuantity) {
  Scene scene = barrel();
  StandAnalysis verdict;
  verdict.stands = false;
  verdict.failing_blocks = {2, 5, 99};  // 99: no such block, skipped
  scene.stand = verdict;
  const SceneGeometry g = build_scene_geometry(scene);
  const BlockQuantity* failing = quantity(g.blocks, "cannot stand");
  ASSERT_NE(failing, nullptr);
  EXPECT_EQ(failing->values.sum(), 2);
  EXPECT_EQ(failing->values[2], 1);
  EXPECT_EQ(failing->values[5], 1);
  EXPECT_EQ(quantity(g.blocks, "interface force"), nullptr);
  EXPECT_NE(build_views(g, DisplayOptions())[kBlocksView].title.find("does not stand (2 blocks fail)"),
            std::string::npos);
}

TEST(ViewerStand, PosesPlaceBlocksWhereTheyAreDrawnAndPicked) {
  const SceneGeometry g = build_scene_geometry(barrel());
  const int moved = 4;
  std::vector<BlockPose> poses(g.blocks.num_blocks());
  poses[moved].displacement = Eigen::Vector3d(0.3, -0.2, 0.5);
  poses[moved].rotation = Eigen::Quaterniond(Eigen::AngleAxisd(0.5 * M_PI, Eigen::Vector3d::UnitZ()));
  const std::vector<Eigen::Affine3d> placements = block_placements(g.blocks, 0.0, poses);
  const Eigen::Vector3d c = g.blocks.blocks[moved].centroid;
  for (int p : g.blocks.blocks[moved].corners) {
    const Eigen::Vector3d rest = g.blocks.points.row(p).transpose();
    const Eigen::Vector3d expected = c + poses[moved].displacement + poses[moved].rotation * (rest - c);
    EXPECT_LT((placements[moved] * rest - expected).norm(), 1e-12);
  }
  // The centroid itself only moves by the displacement; other blocks stay.
  EXPECT_LT((placements[moved] * c - (c + poses[moved].displacement)).norm(), 1e-12);
  EXPECT_TRUE(placements[0].isApprox(Eigen::Affine3d::Identity()));

  DisplayOptions options;
  options.block_poses = poses;
  const ViewContents view = build_views(g, options)[kBlocksView];
  // Block `moved`'s first drawn corner, at its placement (blocks are appended in order, each face's corners).
  size_t first = 0;
  for (int b = 0; b < moved; ++b)
    for (const auto& face : g.blocks.blocks[b].faces) first += face.size();
  const int corner = g.blocks.blocks[moved].faces[0][0];
  const Eigen::Vector3d drawn = placements[moved] * g.blocks.points.row(corner).transpose();
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(view.meshes[0].positions[first][k], drawn[k], 1e-5);

  // Picked where drawn: from above, the moved block's top-face centre.
  CameraOrbit camera;
  camera.pitch = 1.5;
  const int width = 480, height = 360;
  camera.fit(glm::dvec3(view.lo), glm::dvec3(view.hi), double(width) / height);
  const glm::dmat4 view_projection(camera.projection(double(width) / height) * camera.view());
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  const auto& top = g.blocks.blocks[moved].faces[0];
  for (int p : top) centre += placements[moved] * g.blocks.points.row(p).transpose() / double(top.size());
  const glm::dvec4 clip = view_projection * glm::dvec4(centre.x(), centre.y(), centre.z() + 1e-9, 1.0);
  const glm::dvec2 pixel((clip.x / clip.w + 1) * 0.5 * width, (1 - clip.y / clip.w) * 0.5 * height);
  EXPECT_EQ(pick_block(g.blocks, placements, view_projection, width, height, pixel), moved);
}

TEST(ViewerStand, SimulationFramesBecomePoses) {
  RigidBodySimulationResult motion;
  motion.times = {0.0, 0.5, 1.0};
  for (int f = 0; f < 3; ++f) {
    motion.displacements.push_back(Eigen::MatrixX3d::Constant(2, 3, f));
    motion.rotations.push_back({Eigen::Quaterniond::Identity(),
                                Eigen::Quaterniond(Eigen::AngleAxisd(0.1 * f, Eigen::Vector3d::UnitX()))});
  }
  EXPECT_EQ(block_poses_at(motion, -1)[1].displacement.x(), 0);
  EXPECT_EQ(block_poses_at(motion, 0.7)[1].displacement.x(), 1);
  EXPECT_EQ(block_poses_at(motion, 0.5)[0].displacement.y(), 1);
  EXPECT_EQ(block_poses_at(motion, 9)[1].displacement.z(), 2);
  EXPECT_NEAR(block_poses_at(motion, 1.0)[1].rotation.angularDistance(motion.rotations[2][1]), 0, 1e-15);
  EXPECT_TRUE(block_poses_at(RigidBodySimulationResult(), 0).empty());
}

TEST(ViewerStand, SimulateStepWritesTheMotionAndKeepsTheScene) {
  const Scene scene = barrel();
  auto motion = std::make_shared<RigidBodySimulationResult>();
  PipelineParameters parameters;
  parameters.simulate_seconds = 0.3;
  const Scene after = run_stand_step(PipelineStep::Simulate, parameters, scene, motion);
  ASSERT_GE(motion->times.size(), 2u);
  EXPECT_LE(motion->times.back(), 0.3 + 1e-9);
  ASSERT_EQ(motion->displacements.back().rows(), Eigen::Index(scene.blocks->blocks.size()));
  EXPECT_EQ(after.blocks->blocks.size(), scene.blocks->blocks.size());
  EXPECT_EQ(block_poses_at(*motion, 0.15).size(), scene.blocks->blocks.size());
  EXPECT_THROW(pipeline_step_work(PipelineStep::Simulate, parameters, "x"), std::logic_error);
}
