// GL-free pieces of the viewer: colour map, cameras, the power geometry the
// diagrams are drawn from (Liu et al. 2013 Eq. 3-5), view layout, glTF (in
// the scene's coordinates, with forces and loads; tubes), what view, render
// and export do to a scene on load, and an unsolved best-fit input's target.

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <Eigen/Dense>
#include <cstring>
#include <map>
#include <random>
#include <set>

#include "app/viewer/camera.h"
#include "app/viewer/color_map.h"
#include "app/viewer/gltf_export.h"
#include "app/viewer/power_geometry.h"
#include "app/viewer/scene_geometry.h"
#include "app/viewer/scene_on_load.h"
#include "app/viewer/tube_mesh.h"
#include "app/viewer/view_builder.h"
#include "app/viewer/view_layout.h"
#include "app/viewer/view_picking.h"
#include "core/input_error.h"
#include "core/network.h"
#include "core/scene_equilibrium.h"
#include "core/scene_io.h"
#include "tests/support/random_point.h"

using namespace voussoir;
using namespace voussoir::viewer;

namespace {

Scene test_scene() { return read_scene(std::string(VOUSSOIR_SOURCE_DIR) + "/tests/data/power_grid_vault.json"); }

// A jittered grid triangulation with random weights (not necessarily regular).
Scene random_scene(std::mt19937& rng, int n, double scale) {
  std::uniform_real_distribution<double> jitter(-0.2, 0.2), weight(0.0, 0.05);
  Scene scene;
  scene.vertices.resize(n * n, 3);
  scene.weights.resize(n * n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      scene.vertices.row(j * n + i) << scale * (i + jitter(rng)), scale * (j + jitter(rng)), 0;
      scene.weights[j * n + i] = scale * scale * weight(rng);
    }
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const int a = j * n + i, b = a + 1, c = a + n + 1, d = a + n;
      scene.faces.push_back({a, b, d});
      scene.faces.push_back({b, c, d});
    }
  scene.edges = edges_from_faces(scene.faces);
  return scene;
}

// The values of a float accessor (tightly packed, as the exporter writes them).
std::vector<float> floats(const tinygltf::Model& model, int accessor_index) {
  const tinygltf::Accessor& accessor = model.accessors.at(accessor_index);
  const tinygltf::BufferView& view = model.bufferViews.at(accessor.bufferView);
  const int components = tinygltf::GetNumComponentsInType(accessor.type);
  std::vector<float> values(accessor.count * components);
  std::memcpy(values.data(), model.buffers.at(view.buffer).data.data() + view.byteOffset + accessor.byteOffset,
              values.size() * sizeof(float));
  return values;
}

const tinygltf::Node& node_named(const tinygltf::Model& model, const std::string& name) {
  for (const auto& node : model.nodes)
    if (node.name == name) return node;
  throw std::runtime_error("no node " + name);
}

bool has_no_transform(const tinygltf::Node& node) {
  return node.translation.empty() && node.rotation.empty() && node.scale.empty() && node.matrix.empty();
}

const tinygltf::Primitive& primitive_of(const tinygltf::Model& model, const std::string& name) {
  return model.meshes.at(node_named(model, name).mesh).primitives.at(0);
}

Scene example_scene(const std::string& name) { return read_scene(std::string(VOUSSOIR_SOURCE_DIR) + "/examples/" + name); }

}  // namespace

TEST(ColorMap, ViridisEndpointsAndClamping) {
  const Rgb low = viridis(0), high = viridis(1);
  EXPECT_NEAR(low[0], 0.267, 1e-3);
  EXPECT_NEAR(high[1], 0.906, 1e-3);
  EXPECT_EQ(viridis(-5), low);
  EXPECT_EQ(viridis(7), high);
  EXPECT_EQ(viridis(std::nan("")), low);
  // Perceived brightness rises along the map.
  double previous = -1;
  for (int k = 0; k <= 64; ++k) {
    const Rgb c = viridis(k / 64.0);
    const double luma = 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
    EXPECT_GT(luma, previous);
    previous = luma;
  }
  const ScalarRange range{2, 4};
  EXPECT_DOUBLE_EQ(range.normalise(3), 0.5);
  EXPECT_DOUBLE_EQ(range.normalise(10), 1.0);
  EXPECT_DOUBLE_EQ((ScalarRange{1, 1}).normalise(1), 0.5);
}

TEST(Camera2D, ScreenWorldRoundTripAndZoomFixedPoint) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1e3, 1e3);
  for (double scale : {1e-6, 1.0, 1e6}) {
    Camera2D camera;
    camera.fit({-scale, -2 * scale}, {3 * scale, scale}, 640, 360);
    for (int k = 0; k < 100; ++k) {
      const Eigen::Vector2d drawn = test_support::random_point(u, rng);
      const glm::dvec2 world(drawn.x() * scale * 1e-3, drawn.y() * scale * 1e-3);
      const glm::dvec2 back = camera.screen_to_world(camera.world_to_screen(world, 640, 360), 640, 360);
      EXPECT_NEAR(glm::length(back - world), 0, 1e-9 * scale);
      // The projection matrix agrees with world_to_screen.
      const glm::dvec4 clip = glm::dmat4(camera.view_projection(640, 360)) * glm::dvec4(world, 0, 1);
      const glm::dvec2 pixel = camera.world_to_screen(world, 640, 360);
      EXPECT_NEAR((clip.x + 1) * 320, pixel.x, 1e-3 * std::max(1.0, std::abs(pixel.x)));
      EXPECT_NEAR((1 - clip.y) * 180, pixel.y, 1e-3 * std::max(1.0, std::abs(pixel.y)));
    }
    const glm::dvec2 pixel(100, 50);
    const glm::dvec2 before = camera.screen_to_world(pixel, 640, 360);
    camera.zoom_at(pixel, 1.7, 640, 360);
    EXPECT_NEAR(glm::length(camera.screen_to_world(pixel, 640, 360) - before), 0, 1e-9 * scale);
  }
}

TEST(CameraOrbit, FitShowsTheWholeBox) {
  for (double scale : {1e-3, 1.0, 1e4}) {
    CameraOrbit camera;
    const glm::dvec3 lo(-scale, -2 * scale, 0), hi(scale, 2 * scale, scale);
    camera.fit(lo, hi, 160.0 / 270.0);
    const glm::dvec3 centre = camera.world_to_screen(0.5 * (lo + hi), 160, 270);
    EXPECT_NEAR(centre.x, 80, 1e-6);
    EXPECT_NEAR(centre.y, 135, 1e-6);
    for (int corner = 0; corner < 8; ++corner) {
      const glm::dvec3 p(corner & 1 ? hi.x : lo.x, corner & 2 ? hi.y : lo.y, corner & 4 ? hi.z : lo.z);
      const glm::dvec3 s = camera.world_to_screen(p, 160, 270);
      EXPECT_GE(s.x, 0);
      EXPECT_LE(s.x, 160);
      EXPECT_GE(s.y, 0);
      EXPECT_LE(s.y, 270);
      EXPECT_LT(std::abs(s.z), 1);
    }
    camera.orbit({500, 10000});  // pitch stays below the pole
    EXPECT_LT(camera.pitch, 1.5708);
  }
}

TEST(PowerGeometry, WeightedCircumcentreHasEqualPowerDistances) {
  std::mt19937 rng(2);
  for (double scale : {1e-9, 1e-4, 1.0, 1e5, 1e9}) {
    const Scene scene = random_scene(rng, 6, scale);
    const Eigen::MatrixX2d plan = scene.vertices.leftCols(2);
    const Eigen::MatrixX2d centres = weighted_circumcenters(plan, scene.faces, scene.weights);
    for (size_t f = 0; f < scene.faces.size(); ++f) {
      double power[3];
      for (int k = 0; k < 3; ++k) {
        const int v = scene.faces[f][k];
        power[k] = (centres.row(f) - plan.row(v)).squaredNorm() - scene.weights[v];
      }
      EXPECT_NEAR(power[0], power[1], 1e-9 * scale * scale);
      EXPECT_NEAR(power[0], power[2], 1e-9 * scale * scale);
    }
  }
}

TEST(PowerGeometry, HodgeStarIsCotanFormulaForZeroWeightsAndInvariant) {
  std::mt19937 rng(3);
  for (double scale : {1e-3, 1.0, 1e3}) {
    Scene scene = random_scene(rng, 7, scale);
    const Eigen::MatrixX2d plan = scene.vertices.leftCols(2);
    const Eigen::MatrixX2i adjacent = edge_adjacent_faces(scene.faces, scene.edges);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(scene.num_vertices());
    const Eigen::VectorXd stars = hodge_stars(plan, scene.edges, adjacent, weighted_circumcenters(plan, scene.faces, zero));
    // Liu Eq. 5 with w = 0: (cot alpha + cot beta) / 2 of the opposite angles.
    auto cot_opposite = [&](int face, int a, int b) {
      int c = -1;
      for (int v : scene.faces[face])
        if (v != a && v != b) c = v;
      const Eigen::Vector2d u = plan.row(a) - plan.row(c), w = plan.row(b) - plan.row(c);
      return u.dot(w) / std::abs(u.x() * w.y() - u.y() * w.x());
    };
    for (int e = 0; e < scene.num_edges(); ++e) {
      if (adjacent(e, 0) < 0 || adjacent(e, 1) < 0) {
        EXPECT_TRUE(std::isnan(stars[e]));
        continue;
      }
      const int a = scene.edges(e, 0), b = scene.edges(e, 1);
      const double cotan = 0.5 * (cot_opposite(adjacent(e, 0), a, b) + cot_opposite(adjacent(e, 1), a, b));
      EXPECT_NEAR(stars[e], cotan, 1e-9 * std::max(1.0, std::abs(cotan)));
    }
    // Adding a constant and a linear function to the weights changes no Hodge star.
    const Eigen::VectorXd shifted = scene.weights.array() + 0.3 * scale * scale + 0.2 * scale * plan.col(0).array() -
                                    0.1 * scale * plan.col(1).array();
    const Eigen::VectorXd s0 = hodge_stars(plan, scene.edges, adjacent, weighted_circumcenters(plan, scene.faces, scene.weights));
    const Eigen::VectorXd s1 = hodge_stars(plan, scene.edges, adjacent, weighted_circumcenters(plan, scene.faces, shifted));
    for (int e = 0; e < scene.num_edges(); ++e)
      if (!std::isnan(s0[e])) EXPECT_NEAR(s0[e], s1[e], 1e-8 * std::max(1.0, std::abs(s0[e])));
  }
}

TEST(SceneGeometry, ComputedForceDiagramIsReciprocal) {
  // The power diagram rotated by 90 degrees: dual edge e is parallel to edge
  // e, and |e*| = q_e |e| (Liu et al. Eq. 3-4).
  const SceneGeometry g = build_scene_geometry(test_scene());
  ASSERT_EQ(g.force_diagram_source, ForceDiagramSource::PowerDiagram);
  EXPECT_EQ(force_diagram_source_name(g.force_diagram_source), "power diagram (computed)");
  EXPECT_EQ(g.negative_hodge_stars, 0);
  const Eigen::MatrixX2d plan = g.vertices.leftCols(2);
  const Eigen::VectorXd stars = hodge_stars(plan, g.edges, g.edge_faces, g.power_vertices);
  int checked = 0;
  for (int e = 0; e < g.num_edges(); ++e) {
    if (g.force_edges(e, 0) < 0) continue;
    const Eigen::Vector2d primal = plan.row(g.edges(e, 1)) - plan.row(g.edges(e, 0));
    const Eigen::Vector2d dual = g.force_vertices.row(g.force_edges(e, 0)) - g.force_vertices.row(g.force_edges(e, 1));
    EXPECT_NEAR(primal.x() * dual.y() - primal.y() * dual.x(), 0, 1e-12);
    EXPECT_NEAR(dual.norm(), std::abs(stars[e]) * primal.norm(), 1e-12);
    EXPECT_NEAR(stars[e], g.force_densities[e], 1e-9);  // the scene's q are these Hodge stars
    ++checked;
  }
  EXPECT_GT(checked, 100);
  EXPECT_TRUE(g.has_residual);
  EXPECT_LT(g.max_relative_residual, 1e-9);
}

TEST(ViewBuilder, ViewsHoldTheirStructuresAndHoverLinksDuals) {
  const SceneGeometry g = build_scene_geometry(test_scene());
  const std::vector<ViewContents> views = build_views(g, DisplayOptions{});
  ASSERT_EQ(views.size(), size_t(kNumViews));
  EXPECT_EQ(views[kSurfaceView].meshes.at(0).triangles.size(), size_t(g.triangles.rows()));
  EXPECT_EQ(views[kSurfaceView].networks.at(0).edges.size(), size_t(g.num_edges()));
  bool has_circles = false;
  for (const auto& set : views[kFormView].circles)
    if (set.name == "power circles") {
      has_circles = true;
      for (int i = 0; i < g.num_vertices(); ++i) EXPECT_FLOAT_EQ(set.world_radii[i], float(std::sqrt(g.weights[i])));
    }
  EXPECT_TRUE(has_circles);
  // Hovering edge e highlights edge e in the primal views and its dual in the force view.
  const int e = 100;
  const auto overlays = build_hover_overlays(g, {Hover::Edge, e});
  ASSERT_EQ(overlays[kForceView].networks.size(), 1u);
  EXPECT_EQ(overlays[kForceView].networks[0].edges[0], glm::ivec2(g.force_edges(e, 0), g.force_edges(e, 1)));
  EXPECT_EQ(overlays[kFormView].networks[0].edges[0], glm::ivec2(g.edges(e, 0), g.edges(e, 1)));
  // Picking the dual edge's midpoint in the force view finds edge e again.
  const Eigen::Vector2d mid = 0.5 * (g.force_vertices.row(g.force_edges(e, 0)) + g.force_vertices.row(g.force_edges(e, 1)));
  const Hover picked = pick_force(g, {mid.x(), mid.y()}, 1e-3);
  EXPECT_EQ(picked.kind, Hover::Edge);
  EXPECT_EQ(picked.index, e);
  // A face and its dual vertex.
  const Eigen::Vector2d dual_vertex = g.force_vertices.row(7);
  const Hover face = pick_force(g, {dual_vertex.x(), dual_vertex.y()}, 1e-3);
  EXPECT_EQ(face.kind, Hover::Face);
  EXPECT_EQ(face.index, 7);
}

TEST(ViewLayout, RowTilesTheAreaAndListsParse) {
  for (int width : {100, 999, 1920}) {
    const auto viewports = layout_row({10, 5, width, 300}, {1.25, 1, 1}, 4);
    ASSERT_EQ(viewports.size(), 3u);
    EXPECT_EQ(viewports.front().x, 10);
    EXPECT_EQ(viewports.back().x + viewports.back().width, 10 + width);
    for (size_t k = 0; k + 1 < viewports.size(); ++k) EXPECT_EQ(viewports[k].x + viewports[k].width + 4, viewports[k + 1].x);
  }
  EXPECT_EQ(parse_view_list("surface, force").size(), 2u);
  EXPECT_EQ(parse_view_list("all").size(), 4u);
  EXPECT_THROW(parse_view_list("surfce"), std::invalid_argument);
  int w = 0, h = 0;
  parse_size("480x270", w, h);
  EXPECT_EQ(w, 480);
  EXPECT_EQ(h, 270);
  EXPECT_THROW(parse_size("480", w, h), std::invalid_argument);
  EXPECT_THROW(parse_size("4x4", w, h), std::invalid_argument);
}

TEST(GltfExport, ModelIsConsistentAndRoundTrips) {
  const SceneGeometry g = build_scene_geometry(test_scene());
  tinygltf::Model model = build_gltf_model(g);
  ASSERT_EQ(model.scenes.size(), 1u);
  EXPECT_EQ(model.scenes[0].nodes.size(), 3u);  // one node per view
  size_t buffer_bytes = model.buffers.at(0).data.size();
  int lines = 0, triangles = 0;
  for (const auto& mesh : model.meshes)
    for (const auto& primitive : mesh.primitives) {
      const auto& position = model.accessors.at(primitive.attributes.at("POSITION"));
      EXPECT_EQ(position.minValues.size(), 3u);
      EXPECT_EQ(model.accessors.at(primitive.attributes.at("COLOR_0")).count, position.count);
      for (const auto& [name, index] : primitive.attributes) {
        const auto& view = model.bufferViews.at(model.accessors.at(index).bufferView);
        EXPECT_LE(view.byteOffset + view.byteLength, buffer_bytes);
        EXPECT_EQ(view.byteOffset % 4, 0u);
      }
      if (primitive.mode == TINYGLTF_MODE_LINE) ++lines;
      if (primitive.mode == TINYGLTF_MODE_TRIANGLES) {
        ++triangles;
        EXPECT_EQ(model.accessors.at(primitive.indices).count, size_t(3 * g.triangles.rows()));
      }
      if (mesh.name == "thrust network") EXPECT_EQ(position.count, size_t(2 * g.num_edges()));
    }
  EXPECT_EQ(triangles, 1);
  EXPECT_GE(lines, 4);  // thrust network, form, power diagram, power circles, force diagram
  for (bool binary : {true, false}) {
    const std::string bytes = gltf_bytes(model, binary);
    tinygltf::TinyGLTF loader;
    tinygltf::Model loaded;
    std::string error, warning;
    const bool ok = binary ? loader.LoadBinaryFromMemory(&loaded, &error, &warning,
                                                         reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size())
                           : loader.LoadASCIIFromString(&loaded, &error, &warning, bytes.data(), bytes.size(), "");
    ASSERT_TRUE(ok) << error;
    EXPECT_EQ(loaded.meshes.size(), model.meshes.size());
    EXPECT_EQ(loaded.nodes.size(), model.nodes.size());
    EXPECT_EQ(loaded.buffers.at(0).data, model.buffers.at(0).data);
  }
}

// The surface node has no transform and its positions are the scene's
// vertices (glTF y up: (x, z, -y)) to the float; the diagrams' own nodes have
// no transform either, their placement nodes only a translation; node names
// are unique; every network vertex carries its edge's q and forces, every
// surface vertex its load.
TEST(GltfExport, KeepsTheScenesCoordinatesAndCarriesForcesAndLoads) {
  const Scene scene = test_scene();
  const SceneGeometry g = build_scene_geometry(scene);
  const tinygltf::Model model = build_gltf_model(g);
  std::set<std::string> names;
  for (const auto& node : model.nodes) EXPECT_TRUE(names.insert(node.name).second) << "repeated: " << node.name;
  EXPECT_TRUE(has_no_transform(node_named(model, "3D surface")));
  for (const char* name : {"Form diagram", "Force diagram", "surface", "thrust network", "form diagram", "force diagram"})
    EXPECT_TRUE(has_no_transform(node_named(model, name))) << name;
  for (const char* name : {"Form diagram placement", "Force diagram placement"}) {
    const tinygltf::Node& placement = node_named(model, name);
    EXPECT_EQ(placement.translation.size(), 3u) << name;
    EXPECT_TRUE(placement.rotation.empty() && placement.scale.empty() && placement.matrix.empty()) << name;
    EXPECT_TRUE(placement.extras.Has("translation_scene_xyz")) << name;
  }

  const std::vector<float> surface = floats(model, primitive_of(model, "surface").attributes.at("POSITION"));
  ASSERT_EQ(surface.size(), size_t(3 * scene.num_vertices()));
  for (int i = 0; i < scene.num_vertices(); ++i) {
    EXPECT_EQ(surface[3 * i + 0], float(scene.vertices(i, 0))) << i;
    EXPECT_EQ(surface[3 * i + 1], float(scene.vertices(i, 2))) << i;
    EXPECT_EQ(surface[3 * i + 2], float(-scene.vertices(i, 1))) << i;
  }
  const std::vector<float> loads = floats(model, primitive_of(model, "surface").attributes.at("_LOAD"));
  for (int i = 0; i < scene.num_vertices(); ++i) EXPECT_EQ(loads[i], float(scene.loads[i])) << i;

  // Thrust network: each edge's two vertices are the scene's ends, with its q, q |e|_plan and q |e|.
  const tinygltf::Primitive& thrust = primitive_of(model, "thrust network");
  const std::vector<float> positions = floats(model, thrust.attributes.at("POSITION"));
  const std::vector<float> edge = floats(model, thrust.attributes.at("_EDGE"));
  const std::vector<float> q = floats(model, thrust.attributes.at("_FORCE_DENSITY"));
  const std::vector<float> horizontal = floats(model, thrust.attributes.at("_HORIZONTAL_FORCE"));
  const std::vector<float> axial = floats(model, thrust.attributes.at("_AXIAL_FORCE"));
  ASSERT_EQ(edge.size(), size_t(2 * scene.num_edges()));
  for (size_t k = 0; k < edge.size(); ++k) {
    const int e = int(edge[k]);
    ASSERT_EQ(float(e), edge[k]);
    const int v = scene.edges(e, k % 2);
    EXPECT_EQ(positions[3 * k], float(scene.vertices(v, 0)));
    EXPECT_EQ(positions[3 * k + 2], float(-scene.vertices(v, 1)));
    const Eigen::Vector3d d = scene.vertices.row(scene.edges(e, 1)) - scene.vertices.row(scene.edges(e, 0));
    EXPECT_EQ(q[k], float(scene.force_densities[e]));
    EXPECT_EQ(horizontal[k], float(scene.force_densities[e] * d.head<2>().norm()));
    EXPECT_EQ(axial[k], float(scene.force_densities[e] * d.norm()));
  }
  // Force diagram in its own coordinates: dual edge e joins force_vertices rows, unscaled.
  const tinygltf::Primitive& force = primitive_of(model, "force diagram");
  const std::vector<float> dual = floats(model, force.attributes.at("POSITION"));
  const std::vector<float> dual_edge = floats(model, force.attributes.at("_EDGE"));
  ASSERT_GT(dual_edge.size(), 100u);
  for (size_t k = 0; k < dual_edge.size(); ++k) {
    const int d = g.force_edges(int(dual_edge[k]), k % 2);
    EXPECT_EQ(dual[3 * k], float(g.force_vertices(d, 0)));
    EXPECT_EQ(dual[3 * k + 2], float(-g.force_vertices(d, 1)));
  }
}

// The file's surface colour is the viewer's: stone unless asked for force density.
TEST(GltfExport, SurfaceColourFollowsTheViewersOption) {
  const SceneGeometry g = build_scene_geometry(test_scene());
  DisplayOptions viewer_default;
  const glm::vec4 stone = build_views(g, viewer_default)[kSurfaceView].meshes.at(0).vertex_colors.at(0);
  for (bool colored : {false, true}) {
    GltfOptions options;
    options.surface_colored_by_force_density = colored;
    const tinygltf::Model model = build_gltf_model(g, options);
    const std::vector<float> colors = floats(model, primitive_of(model, "surface").attributes.at("COLOR_0"));
    std::set<std::vector<float>> distinct;
    for (size_t k = 0; k < colors.size(); k += 4) distinct.insert({colors[k], colors[k + 1], colors[k + 2]});
    if (colored) EXPECT_GT(distinct.size(), 1u);
    else EXPECT_EQ(distinct, (std::set<std::vector<float>>{{stone.r, stone.g, stone.b}}));
  }
}

// Tubes: every vertex at its radius from its segment's axis, at one of the
// ends, with a unit normal across the axis pointing out; markers at their
// radius from the centre; rings in their plane at radius +- width.
TEST(TubeMesh, TubesMarkersAndRingsHaveTheirRadii) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> coordinate(-2, 2), radius(0.01f, 0.2f);
  std::vector<glm::vec3> points;
  std::vector<float> radii;
  for (int k = 0; k < 50; ++k) {
    points.push_back({coordinate(rng), coordinate(rng), coordinate(rng)});
    if (k == 7) {
      points.push_back(glm::vec3(0, 0, 1));
    } else {  // z, y, x: the order GCC drew them in as arguments (tests/support/random_point.h)
      const float z = coordinate(rng), y = coordinate(rng), x = coordinate(rng);
      points.push_back(glm::vec3(x, y, z));
    }
    if (k == 7) points[2 * k] = glm::vec3(0, 0, -1);  // along z: the other frame
    radii.push_back(radius(rng));
  }
  const TubeMesh tube = tube_mesh(points, radii, 6);
  ASSERT_EQ(tube.positions.size(), 50u * 12);
  ASSERT_EQ(tube.indices.size(), 50u * 36);
  for (size_t i = 0; i < tube.positions.size(); ++i) {
    const int k = tube.source[i];
    const glm::vec3 a = points[2 * k], axis = glm::normalize(points[2 * k + 1] - a), p = tube.positions[i] - a;
    const float along = glm::dot(p, axis);
    EXPECT_NEAR(glm::length(p - along * axis), radii[k], 1e-5f);
    EXPECT_TRUE(std::abs(along) < 1e-4f || std::abs(along - glm::length(points[2 * k + 1] - a)) < 1e-4f);
    EXPECT_NEAR(glm::length(tube.normals[i]), 1.0f, 1e-5f);
    EXPECT_NEAR(glm::dot(tube.normals[i], axis), 0.0f, 1e-5f);
  }
  for (size_t t = 0; t < tube.indices.size(); t += 3) {
    const glm::vec3 p0 = tube.positions[tube.indices[t]], p1 = tube.positions[tube.indices[t + 1]],
                    p2 = tube.positions[tube.indices[t + 2]];
    const glm::vec3 outward = tube.normals[tube.indices[t]] + tube.normals[tube.indices[t + 1]] + tube.normals[tube.indices[t + 2]];
    EXPECT_GT(glm::dot(glm::cross(p1 - p0, p2 - p0), outward), 0.0f) << t;
  }
  const std::vector<glm::vec3> centres(points.begin(), points.begin() + 10);
  const std::vector<float> sizes(radii.begin(), radii.begin() + 10);
  const TubeMesh markers = marker_mesh(centres, sizes);
  ASSERT_EQ(markers.indices.size(), 10u * 24);
  for (size_t i = 0; i < markers.positions.size(); ++i)
    EXPECT_NEAR(glm::length(markers.positions[i] - centres[markers.source[i]]), sizes[markers.source[i]], 1e-5f);
  for (size_t t = 0; t < markers.indices.size(); t += 3) {
    const glm::vec3 p0 = markers.positions[markers.indices[t]], p1 = markers.positions[markers.indices[t + 1]],
                    p2 = markers.positions[markers.indices[t + 2]];
    EXPECT_GT(glm::dot(glm::cross(p1 - p0, p2 - p0), p0 - centres[markers.source[markers.indices[t]]]), 0.0f) << t;
  }
  const TubeMesh rings = ring_mesh(centres, sizes, 0.005f, 16);
  ASSERT_EQ(rings.positions.size(), 10u * 32);
  for (size_t i = 0; i < rings.positions.size(); ++i) {
    const glm::vec3 d = rings.positions[i] - centres[rings.source[i]];
    EXPECT_NEAR(d.z, 0.0f, 1e-6f);
    EXPECT_NEAR(std::abs(glm::length(d) - sizes[rings.source[i]]), 0.005f, 1e-5f);
  }
}

// --tubes: every network and marker set is TRIANGLES with normals, and every
// tube vertex still carries its edge's force density.
TEST(GltfExport, TubesAreTrianglesWithTheirEdgesQuantities) {
  const Scene scene = test_scene();
  const SceneGeometry g = build_scene_geometry(scene);
  GltfOptions options;
  options.tubes = true;
  const tinygltf::Model model = build_gltf_model(g, options);
  for (const auto& mesh : model.meshes) {
    const tinygltf::Primitive& primitive = mesh.primitives.at(0);
    EXPECT_EQ(primitive.mode, TINYGLTF_MODE_TRIANGLES) << mesh.name;
    EXPECT_TRUE(primitive.attributes.count("NORMAL")) << mesh.name;
  }
  const tinygltf::Primitive& thrust = primitive_of(model, "thrust network");
  const std::vector<float> edge = floats(model, thrust.attributes.at("_EDGE"));
  const std::vector<float> q = floats(model, thrust.attributes.at("_FORCE_DENSITY"));
  ASSERT_EQ(edge.size(), size_t(12 * scene.num_edges()));
  for (size_t k = 0; k < edge.size(); ++k) EXPECT_EQ(q[k], float(scene.force_densities[int(edge[k])]));
}

// view, render and export solve a flat network with its force densities the
// same way (one function): the heights are those of `voussoir equilibrium`.
TEST(SceneOnLoad, FlatNetworkIsSolvedWeightsOnlyIsMeshedOthersStayAsTheyAre) {
  Scene circular = example_scene("circular_vault.json");
  Scene expected = circular;
  solve_scene_equilibrium(expected, "circular_vault.json");
  ASSERT_EQ(prepare_scene_for_display(circular, "circular_vault.json"), SceneOnLoad::HeightsSolved);
  EXPECT_TRUE(circular.vertices == expected.vertices);
  EXPECT_GT(circular.vertices.col(2).maxCoeff(), 0.05);
  EXPECT_EQ(scene_on_load_note(SceneOnLoad::HeightsSolved), " (heights solved on load)");

  Scene weights_only = example_scene("power/convex_vault.json");
  ASSERT_TRUE(weights_only.faces.empty());
  EXPECT_EQ(prepare_scene_for_display(weights_only, "convex_vault.json"), SceneOnLoad::MeshFromWeights);
  EXPECT_FALSE(weights_only.faces.empty());

  Scene solved = example_scene("square_vault.json");
  const Eigen::MatrixX3d before = solved.vertices;
  EXPECT_EQ(prepare_scene_for_display(solved, "square_vault.json"), SceneOnLoad::AsIs);
  EXPECT_TRUE(solved.vertices == before);
  Scene target = example_scene("bestfit/bumps.json");
  EXPECT_EQ(prepare_scene_for_display(target, "bumps.json"), SceneOnLoad::AsIs);
  EXPECT_EQ(target.num_vertices(), 0);
}

// An unsolved best-fit input shows its target over the diagram best-fit
// starts from, the domain's boundary and the supports; the force view says
// what to run; the glTF holds the target in the scene's coordinates.
TEST(BestFitPreview, TargetDomainAndSupportsWithAdvice) {
  const std::string path = std::string(VOUSSOIR_SOURCE_DIR) + "/examples/bestfit/bumps.json";
  const Scene scene = read_scene(path);
  const SceneGeometry g = build_scene_geometry(scene, path);
  ASSERT_TRUE(g.bestfit_preview) << g.bestfit_preview_error;
  const BestFitPreview& preview = *g.bestfit_preview;
  const std::vector<ViewContents> views = build_views(g, DisplayOptions{});
  const SurfaceMesh& target = views[kSurfaceView].meshes.at(0);
  EXPECT_EQ(target.name, "target surface");
  ASSERT_EQ(target.positions.size(), size_t(preview.start.plan.rows()));
  for (size_t i = 0; i < target.positions.size(); ++i) EXPECT_EQ(target.positions[i].z, float(preview.target_heights[i]));
  EXPECT_GT(preview.target_heights.maxCoeff(), 0.5);  // Bumps: 0.6 at the centre
  size_t boundary = 0;
  for (const auto& loop : preview.start.boundary_loops) boundary += loop.size();
  bool domain = false, supports = false;
  for (const auto& network : views[kFormView].networks)
    domain = domain || (network.name == "domain boundary" && network.edges.size() == boundary);
  for (const auto& set : views[kFormView].circles)
    supports = supports || (set.name == "form supports" && set.centers.size() == preview.start.supports.size());
  EXPECT_TRUE(domain && supports);
  EXPECT_NE(views[kSurfaceView].note.find("voussoir bestfit bumps.json -o bumps_fit.json"), std::string::npos);
  const auto empty = empty_views(g, {ViewKind::Surface3D, ViewKind::Form, ViewKind::Force});
  ASSERT_EQ(empty.size(), 1u);
  EXPECT_EQ(empty[0].kind, ViewKind::Force);
  EXPECT_NE(empty[0].advice.find("Run best-fit in the Pipeline panel"), std::string::npos) << empty[0].advice;
  EXPECT_NE(empty[0].advice.find("voussoir bestfit"), std::string::npos) << empty[0].advice;
  EXPECT_THROW(require_something_to_draw(g, {ViewKind::Force}, "--views force"), InputError);
  EXPECT_NO_THROW(require_something_to_draw(g, {ViewKind::Surface3D, ViewKind::Force}, "vertices"));

  const tinygltf::Model model = build_gltf_model(g);
  EXPECT_TRUE(has_no_transform(node_named(model, "3D surface")));
  const std::vector<float> positions = floats(model, primitive_of(model, "target surface").attributes.at("POSITION"));
  for (Eigen::Index i = 0; i < preview.start.plan.rows(); ++i) {
    EXPECT_EQ(positions[3 * i], float(preview.start.plan(i, 0)));
    EXPECT_EQ(positions[3 * i + 1], float(preview.target_heights[i]));
    EXPECT_EQ(positions[3 * i + 2], float(-preview.start.plan(i, 1)));
  }

  // No vertices and no "bestfit" block: nothing to draw, and the advice says what to open.
  const SceneGeometry nothing = build_scene_geometry(parse_scene(R"({"vertices": []})", "empty.json"), "empty.json");
  try {
    require_something_to_draw(nothing, {ViewKind::Surface3D, ViewKind::Form, ViewKind::Force}, "vertices");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.source(), "empty.json");
    EXPECT_NE(error.fix().find("has no vertices"), std::string::npos) << error.what();
  }
  // A malformed block is named in the views' message.
  const SceneGeometry bad = build_scene_geometry(
      parse_scene(R"json({"vertices": [], "bestfit": {"target": {"formula": "x +"},
          "domain": {"rectangle": [0, 0, 1, 1], "spacing": 0.3}}})json", "bad.json"), "bad.json");
  EXPECT_FALSE(bad.bestfit_preview);
  EXPECT_NE(empty_views(bad, {ViewKind::Surface3D}).at(0).advice.find("bestfit.target.formula"), std::string::npos);
}
