// Orientation and scale in the 3D view (GL-free): round grid spacings and
// scale bars, the ground grid at the lowest support, force arrows whose
// heads touch their vertices with lengths proportional to the force, the
// reactions balancing the loads, the shell's intrados and extrados, and
// none of it in the glTF export.

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>

#include "app/viewer/gltf_export.h"
#include "app/viewer/scene_geometry.h"
#include "app/viewer/view_builder.h"
#include "app/viewer/view_guides.h"
#include "core/scene_io.h"
#include "tests/support/glm_eigen.h"

using namespace voussoir;
using namespace voussoir::viewer;

namespace {

Scene read(const std::string& path) { return read_scene(std::string(VOUSSOIR_SOURCE_DIR) + "/" + path); }

// The structure called `name` among a view's networks or meshes, null when none.
template <typename Structure>
const Structure* named(const std::vector<Structure>& structures, const std::string& name) {
  const auto found = std::find_if(structures.begin(), structures.end(), [&](const Structure& s) { return s.name == name; });
  return found == structures.end() ? nullptr : &*found;
}
const CurveNetwork* network_named(const ViewContents& view, const std::string& name) { return named(view.networks, name); }
const SurfaceMesh* mesh_named(const ViewContents& view, const std::string& name) { return named(view.meshes, name); }

using test_support::to_eigen;

TEST(ViewGuides, RoundSteps) {
  const std::pair<double, double> at_least[] = {{1, 1},       {0.7, 1},     {0.3, 0.5},   {0.15, 0.2}, {2, 2},
                                                {0.0123, 0.02}, {12345, 2e4}, {5.0001, 10}, {4e-7, 5e-7}};
  for (const auto& [x, step] : at_least) EXPECT_DOUBLE_EQ(round_step_at_least(x), step) << x;
  const std::pair<double, double> at_most[] = {{1, 1}, {0.333, 0.2}, {3.3, 2}, {7, 5}, {10, 10}, {0.99, 0.5}, {1999, 1000}};
  for (const auto& [x, step] : at_most) EXPECT_DOUBLE_EQ(round_step_at_most(x), step) << x;
  for (double bad : {0.0, -1.0, double(NAN), double(INFINITY)}) {
    EXPECT_EQ(round_step_at_least(bad), 1.0);
    EXPECT_EQ(round_step_at_most(bad), 1.0);
  }
  EXPECT_EQ(round_value_text(0.2), "0.2");
  EXPECT_EQ(round_value_text(5), "5");
}

TEST(ViewGuides, GroundGridAndScaleBar) {
  // A 10 x 6 plan: spacing 1, one spare cell on each side.
  GroundGrid grid = ground_grid({0, 0, 0}, {10, 6, 3}, -0.5);
  EXPECT_EQ(grid.spacing, 1.0);
  EXPECT_EQ(grid.z, -0.5);
  EXPECT_EQ(grid.lo, Eigen::Vector2d(-1, -1));
  EXPECT_EQ(grid.hi, Eigen::Vector2d(11, 7));
  EXPECT_EQ(grid.cells_x, 12);
  EXPECT_EQ(grid.cells_y, 8);
  ScaleBar bar = scale_bar({0, 0, 0}, {10, 6, 3}, grid);
  EXPECT_EQ(bar.length, 2.0);  // the largest round length within a third of 10
  EXPECT_EQ(bar.end, Eigen::Vector3d(10, 6.5, -0.5));
  EXPECT_NEAR((bar.end - bar.start).norm(), bar.length, 1e-15);
  // A 0.74-wide plan around the origin: spacing 0.1, corners at +-0.5.
  grid = ground_grid({-0.37, -0.37, 0}, {0.37, 0.37, 0.2}, 0);
  EXPECT_DOUBLE_EQ(grid.spacing, 0.1);
  EXPECT_NEAR(grid.lo.x(), -0.5, 1e-15);
  EXPECT_NEAR(grid.hi.y(), 0.5, 1e-15);
  EXPECT_EQ(grid.cells_x, 10);
  // Model sizes over twelve decades: 4 to 10 cells across the model (steps of at most 2.5).
  for (double side = 1e-6; side < 1e6; side *= 3.7) {
    grid = ground_grid({0, 0, 0}, {side, 0.5 * side, 0}, 0);
    EXPECT_GE(side / grid.spacing, 4 - 1e-9) << side;
    EXPECT_LE(side / grid.spacing, 10 + 1e-9) << side;
    const double mantissa = grid.spacing / std::pow(10.0, std::floor(std::log10(grid.spacing) + 1e-12));
    EXPECT_TRUE(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 || std::abs(mantissa - 5) < 1e-9)
        << grid.spacing;
  }
  // The ground is the lowest support; without supports the lowest vertex.
  Eigen::MatrixX3d vertices(3, 3);
  vertices << 0, 0, -2, 1, 0, 0.5, 2, 0, 0.25;
  EXPECT_EQ(ground_height(vertices, {false, true, true}), 0.25);
  EXPECT_EQ(ground_height(vertices, {false, false, false}), -2.0);
}

TEST(ViewGuides, ArrowScaleIsRoundAndProportional) {
  const ArrowScale scale = arrow_scale({0.5, -3.0, 1.0}, 0.6, 0.5);
  EXPECT_EQ(scale.reference_force, 5.0);  // 3 x 0.5 / 0.6 = 2.5, rounded up
  EXPECT_DOUBLE_EQ(scale.length_per_force, 0.1);
  EXPECT_EQ(arrow_scale({0.0, NAN}, 1, 1).length_per_force, 0.0);
  Eigen::MatrixX3d points(3, 3), forces(3, 3);
  points << 0, 0, 1, 1, 0, 1, 2, 0, 1;
  forces << 0, 0, -3, 0, 0, 0, 1, 0, 2;
  const Arrows arrows = force_arrows(points, forces, scale, true);
  ASSERT_EQ(arrows.heads.size(), 2u);  // the zero force has none
  EXPECT_EQ(arrows.vertices, (std::vector<int>{0, 2}));
  EXPECT_EQ(arrows.heads[0], Eigen::Vector3d(0, 0, 1));
  EXPECT_NEAR((arrows.heads[0] - arrows.tails[0] - 0.1 * Eigen::Vector3d(0, 0, -3)).norm(), 0, 1e-15);
  EXPECT_LE((arrows.heads[0] - arrows.tails[0]).norm(), 0.6);
}

// The square vault with loads and reactions on: one arrow per loaded vertex
// pushing down onto it, one per support pushing into it along R_i, lengths
// in proportion, and the reactions' vertical sum equal to the total load.
TEST(ViewGuides, LoadAndReactionArrowsOnTheSquareVault) {
  const SceneGeometry geometry = build_scene_geometry(read("examples/square_vault.json"));
  ASSERT_EQ(geometry.reactions.rows(), geometry.num_vertices());
  EXPECT_NEAR(geometry.total_vertical_reaction, geometry.total_load, 1e-12 * geometry.total_load);
  DisplayOptions options;
  options.guides.loads = options.guides.reactions = true;
  const ViewContents surface = build_views(geometry, options)[kSurfaceView];
  EXPECT_TRUE(surface.show_axes);
  ASSERT_EQ(surface.scale_notes.size(), 2u);
  EXPECT_EQ(surface.scale_notes[0].rfind("Loads: an arrow ", 0), 0u) << surface.scale_notes[0];

  const CurveNetwork* loads = network_named(surface, "loads");
  const SurfaceMesh* load_heads = mesh_named(surface, "loads heads");
  ASSERT_TRUE(loads && load_heads);
  int loaded = 0;
  for (int i = 0; i < geometry.num_vertices(); ++i) loaded += geometry.loads[i] != 0;
  ASSERT_EQ(int(loads->edges.size()), loaded);
  // Each cone is 10 points, its tip first: the tip is the vertex, above it the shaft.
  double ratio = -1;
  for (size_t k = 0, v = 0; k < loads->edges.size(); ++k, ++v) {
    while (geometry.loads[v] == 0) ++v;
    const Eigen::Vector3d tip = to_eigen(load_heads->positions[10 * k]);
    const Eigen::Vector3d tail = to_eigen(loads->nodes[loads->edges[k].x]);
    EXPECT_NEAR((tip - geometry.vertices.row(v).transpose()).norm(), 0, 1e-6);
    EXPECT_NEAR(tail.x(), tip.x(), 1e-6);
    EXPECT_GT(tail.z(), tip.z());  // pointing down
    const double r = (tail - tip).norm() / geometry.loads[v];
    if (ratio < 0) ratio = r;
    EXPECT_NEAR(r, ratio, 1e-5 * ratio);
  }

  const CurveNetwork* reactions = network_named(surface, "reactions");
  const SurfaceMesh* reaction_heads = mesh_named(surface, "reactions heads");
  ASSERT_TRUE(reactions && reaction_heads);
  int supports = 0;
  for (int i = 0; i < geometry.num_vertices(); ++i) supports += geometry.reactions.row(i).norm() > 0;
  ASSERT_EQ(int(reactions->edges.size()), supports);
  for (size_t k = 0, v = 0; k < reactions->edges.size(); ++k, ++v) {
    while (geometry.reactions.row(v).norm() == 0) ++v;
    EXPECT_TRUE(geometry.supported[v]);
    const Eigen::Vector3d tip = to_eigen(reaction_heads->positions[10 * k]);
    const Eigen::Vector3d tail = to_eigen(reactions->nodes[reactions->edges[k].x]);
    EXPECT_NEAR((tip - geometry.vertices.row(v).transpose()).norm(), 0, 1e-6);
    // The arrow points along R_v (up and inward).
    const Eigen::Vector3d along = (tip - tail).normalized(), r = geometry.reactions.row(v).transpose().normalized();
    EXPECT_GT(along.dot(r), 1 - 1e-6);
  }

  // The grid lies at the lowest support, the scale bar is labelled.
  const CurveNetwork* grid = network_named(surface, "ground grid");
  ASSERT_TRUE(grid);
  double lowest = 1e300;
  for (int i = 0; i < geometry.num_vertices(); ++i)
    if (geometry.supported[i]) lowest = std::min(lowest, geometry.vertices(i, 2));
  for (const glm::vec3& node : grid->nodes) EXPECT_FLOAT_EQ(node.z, float(lowest));
  ASSERT_EQ(surface.labels.size(), 1u);
  EXPECT_NE(surface.labels[0].text.find("(grid "), std::string::npos);

  // Off: nothing of it, and the camera's box is the same.
  options.guides = GuideOptions{false, false, false, false, false, false};
  const ViewContents bare = build_views(geometry, options)[kSurfaceView];
  EXPECT_FALSE(network_named(bare, "ground grid") || network_named(bare, "loads") || network_named(bare, "scale bar"));
  EXPECT_FALSE(bare.show_axes);
  EXPECT_TRUE(bare.labels.empty() && bare.scale_notes.empty());
  EXPECT_EQ(bare.lo, surface.lo);
  EXPECT_EQ(bare.hi, surface.hi);
}

// A scene with blocks: the intrados and extrados are drawn, half the
// thickness (at least) either side of the surface along its normal.
TEST(ViewGuides, IntradosAndExtradosOfTheBlocksThickness) {
  const Scene scene = read("tests/data/blocks_barrel.json");
  const SceneGeometry geometry = build_scene_geometry(scene);
  ASSERT_EQ(geometry.thickness_source, "blocks.thickness");
  ASSERT_EQ(geometry.intrados.rows(), geometry.num_vertices());
  const double t = scene.blocks->thickness;
  for (int i = 0; i < geometry.num_vertices(); ++i) {
    const Eigen::Vector3d below = geometry.intrados.row(i), above = geometry.extrados.row(i),
                          p = geometry.vertices.row(i);
    EXPECT_NEAR((0.5 * (below + above) - p).norm(), 0, 1e-12);
    EXPECT_GE((above - below).norm(), t - 1e-12);
    EXPECT_LE((above - below).norm(), 2 * t + 1e-12);
    EXPECT_GT(above.z(), below.z());
  }
  const ViewContents surface = build_views(geometry, DisplayOptions())[kSurfaceView];
  const SurfaceMesh* extrados = mesh_named(surface, "extrados");
  ASSERT_TRUE(extrados && mesh_named(surface, "intrados"));
  EXPECT_FALSE(extrados->depth_write);
  EXPECT_NE(surface.title.find("thickness 0.12"), std::string::npos) << surface.title;
  DisplayOptions off;
  off.guides.thickness = false;
  EXPECT_FALSE(mesh_named(build_views(geometry, off)[kSurfaceView], "extrados"));
}

// The exported glTF holds the model, never the guides.
TEST(ViewGuides, GltfHasNoGuides) {
  const SceneGeometry geometry = build_scene_geometry(read("tests/data/blocks_barrel.json"));
  const tinygltf::Model model = build_gltf_model(geometry, GltfOptions());
  for (const auto& node : model.nodes)
    for (const char* guide : {"ground grid", "scale bar", "intrados", "extrados", "loads", "reactions"})
      EXPECT_EQ(node.name.find(guide), std::string::npos) << node.name;
}

}  // namespace
