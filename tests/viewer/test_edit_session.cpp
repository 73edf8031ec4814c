// The viewer's edit session (app/viewer/edit_session.h): live weight drags
// keep the scene in equilibrium, the geometry updated in place equals the
// geometry built from scratch, connectivity is kept exactly when nothing
// flipped, the end of a drag leaves what `voussoir from-weights` would write,
// and undo/redo restore the scene exactly; hidden vertices (Liu Sec. 3.2) are
// found, drawn and follow every drag.

#include "app/viewer/edit_session.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "app/viewer/scene_geometry.h"
#include "app/viewer/scene_on_load.h"
#include "app/viewer/view_builder.h"
#include "core/power/mesh_from_weights.h"
#include "core/scene_io.h"
#include "core/vertical_equilibrium.h"
#include "tests/support/editing_scenes.h"

namespace voussoir::viewer {
namespace {

Scene regular_grid_scene(int cells, unsigned seed) {
  test_support::EditingScene editing = test_support::random_weight_grid(cells, 1.0, seed);
  MeshFromWeightsOptions options;
  options.initial_triangles = editing.plan.F;
  const MeshFromWeightsResult result = mesh_from_weights(editing.scene, options);
  EXPECT_TRUE(result.success) << result.message;
  store_mesh_from_weights(result, editing.scene);
  return editing.scene;
}

int central_vertex(int cells) { return (cells / 2) * (cells + 1) + cells / 2; }

// Every field of the in-place geometry equals the one built from scratch.
void expect_same_geometry(const SceneGeometry& updated, const SceneGeometry& fresh) {
  EXPECT_EQ(updated.vertices, fresh.vertices);
  EXPECT_EQ(updated.faces, fresh.faces);
  EXPECT_EQ(updated.triangles, fresh.triangles);
  EXPECT_EQ(updated.triangle_face, fresh.triangle_face);
  EXPECT_EQ(updated.edges, fresh.edges);
  EXPECT_EQ(updated.edge_faces, fresh.edge_faces);
  EXPECT_EQ(updated.force_densities, fresh.force_densities);
  EXPECT_EQ(updated.has_force_densities, fresh.has_force_densities);
  EXPECT_EQ(updated.supported, fresh.supported);
  EXPECT_EQ(updated.weights, fresh.weights);
  EXPECT_EQ(updated.target_heights, fresh.target_heights);
  EXPECT_EQ(updated.power_vertices, fresh.power_vertices);
  EXPECT_EQ(updated.force_vertices, fresh.force_vertices);
  EXPECT_EQ(updated.force_edges, fresh.force_edges);
  EXPECT_EQ(updated.force_diagram_source, fresh.force_diagram_source);
  EXPECT_EQ(updated.max_relative_residual, fresh.max_relative_residual);
  EXPECT_EQ(updated.has_residual, fresh.has_residual);
  EXPECT_EQ(updated.negative_hodge_stars, fresh.negative_hodge_stars);
  EXPECT_EQ(updated.all_triangles, fresh.all_triangles);
  EXPECT_EQ(updated.lo, fresh.lo);
  EXPECT_EQ(updated.hi, fresh.hi);
}

TEST(EditSession, LiveDragKeepsEquilibriumAndTheInPlaceGeometryIsExact) {
  for (unsigned seed = 0; seed < 3; ++seed) {
    const int cells = 16;
    EditSession session;
    session.load(regular_grid_scene(cells, seed), "grid");
    const Scene before = session.scene();
    const int vertex = central_vertex(cells);
    const double base = before.weights[vertex];
    const double cell_area = 1.0 / (cells * cells);
    session.begin_weight_drag(vertex);
    int connectivity_changes = 0, kept = 0;
    for (int frame = 1; frame <= 24; ++frame) {
      const long connectivity = session.geometry().connectivity_id;
      const std::vector<std::vector<int>> faces = session.geometry().faces;
      session.drag_weight(base + 1.5 * cell_area * std::sin(2 * M_PI * frame / 24.0), 0.02);
      ASSERT_TRUE(session.status().success) << session.status().message;
      EXPECT_NE(session.status().solver.find("live weight edit session"), std::string::npos) << session.status().solver;
      EXPECT_EQ(session.status().kind, SurfaceSolver::LiveSession);
      const Scene& scene = session.scene();
      // Vertical equilibrium (Liu Eq. 2) with the Hodge stars as force densities.
      const Eigen::VectorXd residual = vertical_equilibrium_residuals(
          scene.edges, scene.force_densities, scene.loads, scene.vertices.col(2), scene.supported_mask());
      EXPECT_LT(residual.cwiseAbs().maxCoeff(), 1e-9 * scene.loads.cwiseAbs().maxCoeff());
      expect_same_geometry(session.geometry(), build_scene_geometry(scene));
      // Connectivity is rebuilt exactly when the faces changed.
      if (session.geometry().faces == faces) {
        EXPECT_EQ(session.geometry().connectivity_id, connectivity);
        ++kept;
      } else {
        EXPECT_NE(session.geometry().connectivity_id, connectivity);
        ++connectivity_changes;
      }
    }
    EXPECT_GT(kept, 0);
    EXPECT_GT(connectivity_changes, 0) << "the drag should flip edges (seed " << seed << ")";
    session.end_weight_drag();
    expect_same_geometry(session.geometry(), build_scene_geometry(session.scene()));

    // The end of the drag writes what mesh_from_weights writes for these weights.
    Scene reference = before;
    reference.weights = session.scene().weights;
    MeshFromWeightsOptions options;
    options.initial_triangles = Eigen::MatrixX3i(session.scene().faces.size(), 3);
    for (size_t f = 0; f < session.scene().faces.size(); ++f)
      for (int c = 0; c < 3; ++c) options.initial_triangles(f, c) = session.scene().faces[f][c];
    const MeshFromWeightsResult result = mesh_from_weights(reference, options);
    ASSERT_TRUE(result.success) << result.message;
    store_mesh_from_weights(result, reference);
    EXPECT_EQ(session.scene().faces, reference.faces);
    EXPECT_LT((session.scene().vertices - reference.vertices).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_TRUE(session.scene().force_diagram.has_value());

    // Undo restores the scene before the drag exactly; redo the dragged one.
    const Scene dragged = session.scene();
    ASSERT_TRUE(session.undo());
    EXPECT_EQ(session.scene().weights, before.weights);
    EXPECT_EQ(session.scene().faces, before.faces);
    EXPECT_EQ(session.scene().vertices, before.vertices);
    expect_same_geometry(session.geometry(), build_scene_geometry(before));
    ASSERT_TRUE(session.redo());
    EXPECT_EQ(session.scene().weights, dragged.weights);
    EXPECT_EQ(session.scene().faces, dragged.faces);
    EXPECT_EQ(session.scene().vertices, dragged.vertices);
  }
}

TEST(SceneGeometry, InPlaceUpdateFollowsAnyChangeOfConnectivity) {
  // From a triangulated scene to its quad-dominant relative and to no faces:
  // every update equals a fresh build, so nothing stale survives.
  Scene triangles = regular_grid_scene(6, 1);
  Scene fewer = triangles;
  fewer.faces.resize(fewer.faces.size() / 2);
  fewer.edges.resize(0, 2);
  fewer.force_densities.resize(0);
  fewer.weights.resize(0);
  fewer.force_diagram.reset();
  Scene empty = triangles;
  empty.faces.clear();
  empty.edges.resize(0, 2);
  empty.force_densities.resize(0);
  empty.force_diagram.reset();
  SceneGeometry geometry;
  const Scene* previous = nullptr;
  for (const Scene* scene : {&triangles, &fewer, &empty, &triangles, &triangles}) {
    const long before = geometry.connectivity_id;
    update_scene_geometry(*scene, geometry);
    expect_same_geometry(geometry, build_scene_geometry(*scene));
    // The same connectivity keeps its id; another one gets a new id.
    if (scene == previous) EXPECT_EQ(geometry.connectivity_id, before);
    else EXPECT_NE(geometry.connectivity_id, before);
    previous = scene;
  }
}

// The plan triangle of `faces` holding vertex v (brute force), -1 when none.
int triangle_holding(const Scene& scene, int v) {
  const Eigen::Vector2d p = scene.vertices.row(v).head<2>().transpose();
  for (size_t f = 0; f < scene.faces.size(); ++f) {
    const auto& t = scene.faces[f];
    double smallest = 1;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector2d a = scene.vertices.row(t[k]).head<2>().transpose();
      const Eigen::Vector2d b = scene.vertices.row(t[(k + 1) % 3]).head<2>().transpose();
      const Eigen::Vector2d d = b - a, r = p - a;
      smallest = std::min(smallest, d.x() * r.y() - d.y() * r.x());
    }
    if (smallest >= -1e-12) return static_cast<int>(f);
  }
  return -1;
}

// Vertical equilibrium (Liu Eq. 2) at every vertex a face holds, and every
// hidden vertex on the surface: the barycentric height of its plan triangle.
void expect_equilibrium_with_hidden_on_surface(const Scene& scene, const std::vector<int>& hidden) {
  const Eigen::VectorXd residual = vertical_equilibrium_residuals(scene.edges, scene.force_densities, scene.loads,
                                                                  scene.vertices.col(2), scene.supported_mask());
  EXPECT_LT(residual.cwiseAbs().maxCoeff(), 1e-9 * scene.loads.cwiseAbs().maxCoeff());
  for (int v : hidden) {
    const int f = triangle_holding(scene, v);
    ASSERT_GE(f, 0) << "hidden vertex " << v;
    const auto& t = scene.faces[f];
    Eigen::Matrix3d plan;
    for (int k = 0; k < 3; ++k) plan.col(k) << scene.vertices(t[k], 0), scene.vertices(t[k], 1), 1.0;
    const Eigen::Vector3d barycentric = plan.inverse() * Eigen::Vector3d(scene.vertices(v, 0), scene.vertices(v, 1), 1.0);
    const double z = barycentric.dot(Eigen::Vector3d(scene.vertices(t[0], 2), scene.vertices(t[1], 2), scene.vertices(t[2], 2)));
    EXPECT_NEAR(scene.vertices(v, 2), z, 1e-12) << "hidden vertex " << v;
  }
}

Scene hidden_vertices_example() {
  Scene scene = read_scene(std::string(VOUSSOIR_SOURCE_DIR) + "/examples/power/vault_hidden_vertices.json");
  EXPECT_EQ(prepare_scene_for_display(scene, "example"), SceneOnLoad::MeshFromWeights);
  return scene;
}

// examples/power/vault_hidden_vertices.json: the six vertices `from-weights`
// reports hidden are found, ringed in the form and 3D views, and a weight
// drag moves the heights with every live solver.
TEST(EditSession, HiddenVerticesAreShownAndEveryLiveSolverMovesTheHeights) {
  const Scene example = hidden_vertices_example();
  const std::vector<int> reported = example.report["hidden_vertices"].get<std::vector<int>>();
  ASSERT_EQ(reported, (std::vector<int>{32, 35, 75, 111, 123, 146}));
  const SceneGeometry geometry = build_scene_geometry(example);
  EXPECT_EQ(geometry.hidden_vertices, reported);
  const std::vector<ViewContents> views = build_views(geometry, DisplayOptions());
  for (int view : {kFormView, kSurfaceView}) {
    const CircleSet* rings = nullptr;
    for (const CircleSet& set : views[view].circles)
      if (set.name == (view == kFormView ? "form hidden vertices" : "hidden vertices")) rings = &set;
    ASSERT_NE(rings, nullptr) << views[view].title;
    ASSERT_EQ(rings->centers.size(), reported.size());
    EXPECT_GT(rings->ring_width, 0.0f);
    for (size_t k = 0; k < reported.size(); ++k) {
      EXPECT_EQ(rings->centers[k].x, float(example.vertices(reported[k], 0)));
      EXPECT_EQ(rings->centers[k].z, view == kFormView ? 0.0f : float(example.vertices(reported[k], 2)));
    }
  }

  enum Mode { Regular, Fixed, KeepTopology };
  for (Mode mode : {Regular, Fixed, KeepTopology}) {
    SCOPED_TRACE(mode);
    EditSession session;
    session.load(example, "example");
    session.live_solver = mode == Fixed ? LiveSolver::FixedTriangulation : LiveSolver::MeshFromWeights;
    session.keep_topology = mode == KeepTopology;
    const int vertex = central_unsupported_vertex(session.geometry());
    const double before = example.weights[vertex];
    session.begin_weight_drag(vertex);
    session.drag_weight(1.5 * before + 1e-4, 0.02);
    ASSERT_TRUE(session.status().success) << session.status().message;
    session.end_weight_drag();
    const Scene& edited = session.scene();
    EXPECT_NEAR(edited.weights[vertex], 1.5 * before + 1e-4, 1e-12);
    EXPECT_GT((edited.vertices.col(2) - example.vertices.col(2)).cwiseAbs().maxCoeff(), 1e-6);
    EXPECT_EQ(session.geometry().hidden_vertices, reported);
    expect_equilibrium_with_hidden_on_surface(edited, reported);
    if (mode == Regular) {
      EXPECT_NE(session.live_session_unavailable().find("6 hidden vertices"), std::string::npos);
      // The same as `voussoir from-weights` of the edited weights.
      Scene reference = example;
      reference.weights = edited.weights;
      reference.faces.clear();
      ASSERT_EQ(prepare_scene_for_display(reference, "reference"), SceneOnLoad::MeshFromWeights);
      EXPECT_LT((edited.vertices - reference.vertices).cwiseAbs().maxCoeff(), 1e-9);
    }
  }

  // Raising a hidden vertex's weight to 0 brings it back with the regular
  // triangulation; the fixed one keeps its triangles and the vertex hidden.
  for (LiveSolver solver : {LiveSolver::MeshFromWeights, LiveSolver::FixedTriangulation}) {
    EditSession session;
    session.load(example, "example");
    session.live_solver = solver;
    session.begin_weight_drag(32);
    session.drag_weight(0.0, 1e-8);
    session.end_weight_drag();
    ASSERT_TRUE(session.status().success) << session.status().message;
    const std::vector<int>& hidden = session.geometry().hidden_vertices;
    const bool shown = std::find(hidden.begin(), hidden.end(), 32) == hidden.end();
    EXPECT_EQ(shown, solver == LiveSolver::MeshFromWeights);
    expect_equilibrium_with_hidden_on_surface(session.scene(), hidden);
  }
}

// A live drag (WeightEditSession: flips only) that would hide a vertex goes
// on through the regular triangulation: the vertex is hidden, and dragging
// back shows it again.
TEST(EditSession, ADragThatHidesAVertexGoesOnAndDraggingBackShowsIt) {
  const int cells = 8;
  EditSession session;
  session.load(regular_grid_scene(cells, 5), "grid");
  const int vertex = central_vertex(cells);
  const double base = session.scene().weights[vertex];
  session.begin_weight_drag(vertex);
  session.drag_weight(base - 0.5 / (cells * cells), 1e-8);  // a small edit: the live session
  ASSERT_TRUE(session.status().success) << session.status().message;
  EXPECT_NE(session.status().solver.find("live weight edit session"), std::string::npos) << session.status().solver;
  EXPECT_EQ(session.status().kind, SurfaceSolver::LiveSession);
  session.drag_weight(base - 1.0, 1e-8);  // lifts the point far above its neighbours' plane
  ASSERT_TRUE(session.status().success) << session.status().message;
  EXPECT_EQ(session.geometry().hidden_vertices, std::vector<int>{vertex});
  EXPECT_NEAR(session.scene().weights[vertex], base - 1.0, 1e-12);
  expect_equilibrium_with_hidden_on_surface(session.scene(), {vertex});
  session.drag_weight(base, 1e-8);
  ASSERT_TRUE(session.status().success) << session.status().message;
  EXPECT_TRUE(session.geometry().hidden_vertices.empty());
  session.end_weight_drag();
  expect_equilibrium_with_hidden_on_surface(session.scene(), {});
}

}  // namespace
}  // namespace voussoir::viewer
