// Blocks in the viewer and the files (Panozzo Sec. 6, app side), GL-free:
// the block geometry (closed surfaces whose measured volume and centroid are
// the scene's), the categorical colours (neighbours differ), the blocks view
// and its hover overlays (the plan footprint has the block's plan area),
// the hover pick (the block under the cursor), the glTF nodes (one per block,
// names, extras and vertex counts), and the STL, OBJ and CSV files (closed,
// with the block's volume, read back equal). Scenes: tests/data/blocks_*.json
// (scripts/make-block-test-scenes.py).

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>

#include "app/viewer/block_export.h"
#include "app/viewer/block_geometry.h"
#include "app/viewer/block_view.h"
#include "app/viewer/camera.h"
#include "app/viewer/color_map.h"
#include "app/viewer/gltf_export.h"
#include "app/viewer/scene_geometry.h"
#include "app/viewer/view_builder.h"
#include "app/viewer/view_picking.h"
#include "core/input_error.h"
#include "core/scene_io.h"
#include "tests/support/temp_folder.h"
#include "tests/support/glm_eigen.h"

using namespace voussoir;
using namespace voussoir::viewer;

namespace {

Scene block_scene(const std::string& name) {
  return read_scene(std::string(VOUSSOIR_SOURCE_DIR) + "/tests/data/" + name);
}

// Plan area of a polygon of 3D points (shoelace on x, y).
double plan_area(const std::vector<Eigen::Vector3d>& polygon) {
  double area = 0;
  for (size_t k = 0; k < polygon.size(); ++k) {
    const Eigen::Vector3d& a = polygon[k];
    const Eigen::Vector3d& b = polygon[(k + 1) % polygon.size()];
    area += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5 * area;
}

// A triangle soup welded by exact coordinates: closed and consistently
// oriented when every directed edge appears once and its reverse once.
struct Soup {
  std::vector<std::array<Eigen::Vector3d, 3>> triangles;
  bool closed() const {
    std::map<std::array<double, 3>, int> ids;
    auto id = [&](const Eigen::Vector3d& p) {
      return ids.emplace(std::array<double, 3>{p.x(), p.y(), p.z()}, int(ids.size())).first->second;
    };
    std::map<std::pair<int, int>, int> directed;
    for (const auto& t : triangles)
      for (int k = 0; k < 3; ++k) ++directed[{id(t[k]), id(t[(k + 1) % 3])}];
    for (const auto& [edge, uses] : directed) {
      const auto back = directed.find({edge.second, edge.first});
      if (uses != 1 || back == directed.end() || back->second != 1) return false;
    }
    return !triangles.empty();
  }
  double volume() const {
    double v = 0;
    for (const auto& t : triangles) v += t[0].dot(t[1].cross(t[2])) / 6.0;
    return v;
  }
};

Soup read_binary_stl(const std::string& bytes) {
  Soup soup;
  EXPECT_GE(bytes.size(), 84u);
  uint32_t count = 0;
  std::memcpy(&count, bytes.data() + 80, 4);
  EXPECT_EQ(bytes.size(), 84u + 50u * count);
  for (uint32_t t = 0; t < count && 84 + 50 * (t + 1) <= bytes.size(); ++t) {
    float values[12];
    std::memcpy(values, bytes.data() + 84 + 50 * t, sizeof values);
    std::array<Eigen::Vector3d, 3> triangle;
    for (int k = 0; k < 3; ++k) triangle[k] = Eigen::Vector3d(values[3 + 3 * k], values[4 + 3 * k], values[5 + 3 * k]);
    soup.triangles.push_back(triangle);
  }
  return soup;
}

// OBJ objects (o NAME) with their polygons fanned into triangles.
std::map<std::string, Soup> read_obj(const std::string& text, int* num_vertices = nullptr) {
  std::map<std::string, Soup> objects;
  std::vector<Eigen::Vector3d> vertices;
  std::string current;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream in(line);
    std::string tag;
    in >> tag;
    if (tag == "o") in >> current;
    if (tag == "v") {
      Eigen::Vector3d p;
      in >> p.x() >> p.y() >> p.z();
      vertices.push_back(p);
    }
    if (tag == "f") {
      std::vector<int> face;
      int index = 0;
      while (in >> index) face.push_back(index - 1);
      for (size_t k = 1; k + 1 < face.size(); ++k)
        objects[current].triangles.push_back({vertices.at(face[0]), vertices.at(face[k]), vertices.at(face[k + 1])});
    }
  }
  if (num_vertices) *num_vertices = static_cast<int>(vertices.size());
  return objects;
}

std::vector<std::vector<std::string>> read_csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::vector<std::string> cells;
    std::istringstream in(line);
    std::string cell;
    while (std::getline(in, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    rows.push_back(cells);
  }
  return rows;
}

using test_support::to_eigen;

}  // namespace

TEST(BlockGeometry, ClosedBlocksMeasureTheScenesVolumesAndCentroids) {
  for (const char* name : {"blocks_barrel.json", "blocks_square_vault.json"}) {
    SCOPED_TRACE(name);
    const Scene scene = block_scene(name);
    ASSERT_TRUE(scene.blocks);
    const BlockGeometry g = build_block_geometry(*scene.blocks);
    ASSERT_EQ(g.num_blocks(), static_cast<int>(scene.blocks->blocks.size()));
    double total = 0;
    for (int b = 0; b < g.num_blocks(); ++b) {
      const auto& block = g.blocks[b];
      EXPECT_EQ(closed_surface_problem(block.faces), "") << block_name(b);
      EXPECT_NEAR(block.mesh_volume, block.volume, 1e-12 * std::abs(block.volume)) << block_name(b);
      EXPECT_LT((block.mesh_centroid - block.centroid).norm(), 1e-12) << block_name(b);
      EXPECT_GT(block.mesh_volume, 0);
      // Euler characteristic of a closed genus-0 surface: V - E + F = 2.
      EXPECT_EQ(int(block.corners.size()) - int(block.edges.rows()) + int(block.faces.size()), 2);
      for (int other : block.neighbours) {
        const auto& back = g.blocks[other].neighbours;
        EXPECT_TRUE(std::find(back.begin(), back.end(), b) != back.end()) << "neighbours are mutual";
        EXPECT_NE(g.palette_index[b], g.palette_index[other]) << block_name(b) << " and " << block_name(other);
      }
      total += block.mesh_volume;
    }
    // The assembly centroid is the volume-weighted mean: offsets of the exploded view balance.
    const Eigen::MatrixX3d offsets = exploded_offsets(g, 0.7);
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();
    for (int b = 0; b < g.num_blocks(); ++b) moment += g.blocks[b].mesh_volume * offsets.row(b).transpose();
    EXPECT_LT(moment.norm(), 1e-12 * total);
    EXPECT_EQ(exploded_offsets(g, 0.0).cwiseAbs().maxCoeff(), 0.0);
    const int b = g.num_blocks() / 2;
    EXPECT_LT((offsets.row(b).transpose() - 0.7 * (g.blocks[b].mesh_centroid - g.centroid)).norm(), 1e-15);
  }
}

TEST(BlockGeometry, OpenOrFlippedSurfacesAreNamed) {
  const Scene scene = block_scene("blocks_barrel.json");
  std::vector<std::vector<int>> faces = scene.blocks->blocks[0].faces;
  EXPECT_EQ(closed_surface_problem(faces), "");
  std::vector<std::vector<int>> flipped = faces;
  std::reverse(flipped[2].begin(), flipped[2].end());
  EXPECT_NE(closed_surface_problem(flipped), "");
  faces.pop_back();
  EXPECT_NE(closed_surface_problem(faces).find("edge"), std::string::npos);
}

TEST(BlockGeometry, GraphColouringSeparatesNeighboursOfAGrid) {
  // A 12 x 9 grid with diagonals (degree up to 8) and 10 colours: no neighbours alike, every colour used.
  const int nx = 12, ny = 9;
  std::vector<std::vector<int>> neighbours(nx * ny);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di)
          if ((di || dj) && i + di >= 0 && i + di < nx && j + dj >= 0 && j + dj < ny)
            neighbours[j * nx + i].push_back((j + dj) * nx + i + di);
  const std::vector<int> colors = color_graph(neighbours, 10);
  std::set<int> used;
  for (int n = 0; n < nx * ny; ++n) {
    used.insert(colors[n]);
    for (int other : neighbours[n]) EXPECT_NE(colors[n], colors[other]);
  }
  EXPECT_EQ(used.size(), 10u);
}

TEST(BlocksView, SolidsEdgesSupportsAndTheEmptyMessage) {
  const Scene scene = block_scene("blocks_barrel.json");
  const SceneGeometry g = build_scene_geometry(scene);
  ASSERT_TRUE(g.has_blocks());
  DisplayOptions options;
  std::vector<ViewContents> views = build_views(g, options);
  const ViewContents& view = views[kBlocksView];
  EXPECT_EQ(view.kind, ViewKind::Blocks);
  EXPECT_TRUE(is_3d_view(view.kind));
  ASSERT_EQ(view.meshes.size(), 1u);
  size_t corners = 0, triangles = 0, edges = 0, support_edges = 0;
  for (const auto& block : g.blocks.blocks) {
    for (const auto& face : block.faces) corners += face.size(), triangles += face.size() - 2;
    edges += block.edges.rows();
    if (block.support) support_edges += block.edges.rows();
  }
  const SurfaceMesh& mesh = view.meshes[0];
  EXPECT_EQ(mesh.positions.size(), corners);  // own corners per face: flat shading
  EXPECT_EQ(mesh.triangles.size(), triangles);
  // Each face's corners carry its block's colour, in block order.
  size_t at = 0;
  for (int b = 0; b < g.blocks.num_blocks(); ++b)
    for (const auto& face : g.blocks.blocks[b].faces)
      for (size_t k = 0; k < face.size(); ++k, ++at) EXPECT_EQ(mesh.vertex_colors[at], block_color(g, options, b));
  std::map<std::string, size_t> network_edges;
  for (const auto& network : view.networks) network_edges[network.name] = network.edges.size();
  EXPECT_EQ(network_edges["block edges"], edges);
  EXPECT_GT(support_edges, 0u);
  EXPECT_EQ(network_edges["support blocks"], support_edges);
  EXPECT_TRUE(view.empty_message.empty());

  // Coloured by mass: the heaviest block takes the top of viridis, the legend says so.
  options.block_coloring = BlockColoring::Quantity;
  options.block_quantity = "mass";
  views = build_views(g, options);
  EXPECT_EQ(views[kBlocksView].legend_label, "mass");
  int heaviest = 0;
  for (int b = 0; b < g.blocks.num_blocks(); ++b)
    if (g.blocks.blocks[b].mass > g.blocks.blocks[heaviest].mass) heaviest = b;
  const Rgb top = viridis(1.0);
  EXPECT_EQ(block_color(g, options, heaviest), glm::vec4(top[0], top[1], top[2], 1.0f));
  EXPECT_DOUBLE_EQ(views[kBlocksView].legend.hi, g.blocks.blocks[heaviest].mass);

  // Exploded: every block's corners move by its offset.
  options = DisplayOptions();
  options.block_explode = 0.5f;
  views = build_views(g, options);
  const Eigen::MatrixX3d offsets = exploded_offsets(g.blocks, 0.5);
  const int first = g.blocks.blocks[0].faces[0][0];
  const glm::vec3 moved = views[kBlocksView].meshes[0].positions[0];
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(moved[k], g.blocks.points(first, k) + offsets(0, k), 1e-6);

  // Without blocks the view says what to run.
  Scene plain = scene;
  plain.blocks.reset();
  const auto empty = build_views(build_scene_geometry(plain), DisplayOptions());
  EXPECT_TRUE(empty[kBlocksView].empty());
  EXPECT_NE(empty[kBlocksView].empty_message.find("voussoir blocks"), std::string::npos);
}

TEST(BlocksView, HoverHighlightsTheBlockAndItsPlanFootprint) {
  const SceneGeometry g = build_scene_geometry(block_scene("blocks_square_vault.json"));
  for (int b : {0, 17, 300, g.blocks.num_blocks() - 1}) {
    SCOPED_TRACE(block_name(b));
    const auto overlays = build_hover_overlays(g, {Hover::Block, b});
    const auto& block = g.blocks.blocks[b];
    ASSERT_EQ(overlays[kBlocksView].meshes.size(), 1u);
    EXPECT_EQ(overlays[kBlocksView].meshes[0].triangles.size(), size_t(block.triangles.rows()));
    ASSERT_EQ(overlays[kSurfaceView].meshes.size(), 1u);
    // The footprint covers the block's plan once: its area is volume / thickness for these prisms.
    ASSERT_EQ(overlays[kFormView].meshes.size(), 1u);
    const SurfaceMesh& footprint = overlays[kFormView].meshes[0];
    double area = 0;
    for (const auto& t : footprint.triangles)
      area += plan_area({to_eigen(footprint.positions[t.x]), to_eigen(footprint.positions[t.y]),
                         to_eigen(footprint.positions[t.z])});
    EXPECT_NEAR(area, block.volume / 0.08, 1e-6);
    // Its outline: the 3 plan edges of the triangle the prism stands on.
    ASSERT_EQ(overlays[kFormView].networks.size(), 1u);
    EXPECT_EQ(overlays[kFormView].networks[0].edges.size(), 3u);
  }
}

TEST(BlocksView, HoverPickReturnsTheBlockUnderTheCursor) {
  const SceneGeometry g = build_scene_geometry(block_scene("blocks_barrel.json"));
  const std::vector<ViewContents> views = build_views(g, DisplayOptions());
  const int width = 480, height = 360;
  for (double explode : {0.0, 0.6}) {
    for (double pitch : {1.5, 0.7}) {
      SCOPED_TRACE("explode " + std::to_string(explode) + " pitch " + std::to_string(pitch));
      // The blocks view's orbit camera (ViewCamera::fit), looking from `pitch` above the plan.
      CameraOrbit camera;
      camera.pitch = pitch;
      const double aspect = double(width) / height;
      camera.fit(glm::dvec3(views[kBlocksView].lo), glm::dvec3(views[kBlocksView].hi), aspect);
      const glm::dmat4 view_projection(camera.projection(aspect) * camera.view());
      const Eigen::MatrixX3d offsets = exploded_offsets(g.blocks, explode);
      const std::vector<Eigen::Affine3d> placements = block_placements(g.blocks, explode);
      int picked_right = 0;
      for (int b = 0; b < g.blocks.num_blocks(); ++b) {
        // The centre of the block's top face (its first face), where the view draws it.
        const auto& top = g.blocks.blocks[b].faces[0];
        Eigen::Vector3d centre = Eigen::Vector3d::Zero();
        for (int p : top) centre += g.blocks.points.row(p).transpose() / double(top.size());
        centre += offsets.row(b).transpose();
        const glm::dvec4 clip = view_projection * glm::dvec4(centre.x(), centre.y(), centre.z(), 1.0);
        const glm::dvec2 pixel((clip.x / clip.w + 1) * 0.5 * width, (1 - clip.y / clip.w) * 0.5 * height);
        const int picked = pick_block(g.blocks, placements, view_projection, width, height, pixel);
        if (pitch > 1.4) EXPECT_EQ(picked, b);  // from above every top face is in front
        picked_right += picked == b;
      }
      EXPECT_GE(picked_right, g.blocks.num_blocks() / 2);
      EXPECT_EQ(pick_block(g.blocks, placements, view_projection, width, height, {2, 2}), -1);  // a corner: nothing
    }
  }
}

TEST(BlockExport, GltfHasOneNodePerBlockWithNamesExtrasAndVertexCounts) {
  const Scene scene = block_scene("blocks_barrel.json");
  const SceneGeometry g = build_scene_geometry(scene);
  tinygltf::Model built = build_gltf_model(g);
  const std::string bytes = gltf_bytes(built, true);
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string error, warning;
  ASSERT_TRUE(loader.LoadBinaryFromMemory(&model, &error, &warning, reinterpret_cast<const unsigned char*>(bytes.data()),
                                          static_cast<unsigned>(bytes.size())))
      << error;
  const tinygltf::Node* group = nullptr;
  for (int root : model.scenes.at(0).nodes)
    if (model.nodes[root].name == "Blocks") group = &model.nodes[root];
  ASSERT_NE(group, nullptr);
  ASSERT_EQ(group->children.size(), scene.blocks->blocks.size());
  for (size_t k = 0; k < group->children.size(); ++k) {
    const int b = static_cast<int>(k);
    const tinygltf::Node& node = model.nodes.at(group->children[k]);
    const auto& block = g.blocks.blocks[b];
    EXPECT_EQ(node.name, block_name(b));
    ASSERT_GE(node.mesh, 0);
    const auto& primitive = model.meshes[node.mesh].primitives.at(0);
    EXPECT_EQ(primitive.mode, TINYGLTF_MODE_TRIANGLES);
    EXPECT_EQ(model.accessors.at(primitive.attributes.at("POSITION")).count, block.corners.size());
    EXPECT_EQ(model.accessors.at(primitive.indices).count, size_t(3 * block.triangles.rows()));
    const tinygltf::Value& extras = node.extras;
    ASSERT_TRUE(extras.IsObject());
    EXPECT_EQ(extras.Get("block").GetNumberAsInt(), b + 1);
    EXPECT_DOUBLE_EQ(extras.Get("mass").GetNumberAsDouble(), scene.blocks->blocks[b].mass);
    EXPECT_DOUBLE_EQ(extras.Get("volume").GetNumberAsDouble(), scene.blocks->blocks[b].volume);
    EXPECT_EQ(extras.Get("support").Get<bool>(), scene.blocks->blocks[b].support);
    for (int c = 0; c < 3; ++c)
      EXPECT_DOUBLE_EQ(extras.Get("centroid").Get(c).GetNumberAsDouble(), scene.blocks->blocks[b].centroid[c]);
    std::set<std::string> neighbours, expected;
    for (size_t n = 0; n < extras.Get("neighbours").ArrayLen(); ++n)
      neighbours.insert(extras.Get("neighbours").Get(int(n)).Get<std::string>());
    for (const auto& interface : scene.blocks->interfaces) {
      if (interface.a == b) expected.insert(block_name(interface.b));
      if (interface.b == b) expected.insert(block_name(interface.a));
    }
    EXPECT_EQ(neighbours, expected);
  }
}

TEST(BlockExport, StlAndObjFilesAreClosedWithTheBlocksVolumes) {
  const Scene scene = block_scene("blocks_barrel.json");
  const BlockGeometry g = build_block_geometry(*scene.blocks);
  double total = 0;
  for (int b = 0; b < g.num_blocks(); ++b) {
    SCOPED_TRACE(block_name(b));
    const double volume = scene.blocks->blocks[b].volume;
    total += volume;
    const Soup stl = read_binary_stl(block_stl(g, b));
    EXPECT_EQ(stl.triangles.size(), size_t(g.blocks[b].triangles.rows()));
    EXPECT_TRUE(stl.closed());
    EXPECT_NEAR(stl.volume(), volume, 1e-5 * volume);  // float coordinates
    int vertices = 0;
    const auto obj = read_obj(block_obj(g, b), &vertices);
    ASSERT_EQ(obj.size(), 1u);
    EXPECT_EQ(obj.begin()->first, block_name(b));
    EXPECT_EQ(vertices, int(g.blocks[b].corners.size()));
    EXPECT_TRUE(obj.begin()->second.closed());
    EXPECT_NEAR(obj.begin()->second.volume(), volume, 1e-12 * volume);  // %.17g round trip
  }
  const Soup assembly = read_binary_stl(block_stl(g, -1));
  EXPECT_NEAR(assembly.volume(), total, 1e-5 * total);
  const auto objects = read_obj(block_obj(g, -1));
  EXPECT_EQ(objects.size(), size_t(g.num_blocks()));
  for (const auto& [name, soup] : objects) EXPECT_TRUE(soup.closed()) << name;
}

TEST(BlockExport, CsvMatchesTheScene) {
  const Scene scene = block_scene("blocks_square_vault.json");
  const BlockGeometry g = build_block_geometry(*scene.blocks);
  const auto rows = read_csv(block_table_csv(g));
  ASSERT_EQ(rows.size(), scene.blocks->blocks.size() + 1);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"block", "volume", "mass", "support", "centroid_x", "centroid_y",
                                               "centroid_z", "neighbours"}));
  for (size_t b = 0; b < scene.blocks->blocks.size(); ++b) {
    const auto& row = rows[b + 1];
    const auto& block = scene.blocks->blocks[b];
    ASSERT_EQ(row.size(), 8u);
    EXPECT_EQ(row[0], block_name(int(b)));
    EXPECT_EQ(std::stod(row[1]), block.volume);  // exact: written with 17 digits
    EXPECT_EQ(std::stod(row[2]), block.mass);
    EXPECT_EQ(row[3], block.support ? "true" : "false");
    for (int c = 0; c < 3; ++c) EXPECT_EQ(std::stod(row[4 + c]), block.centroid[c]);
    std::istringstream names(row[7]);
    std::set<std::string> listed{std::istream_iterator<std::string>(names), std::istream_iterator<std::string>()};
    std::set<std::string> expected;
    for (const auto& interface : scene.blocks->interfaces) {
      if (interface.a == int(b)) expected.insert(block_name(interface.b));
      if (interface.b == int(b)) expected.insert(block_name(interface.a));
    }
    EXPECT_EQ(listed, expected);
  }
}

TEST(BlockExport, FilesAreNamedBesideTheOutputAndAnOpenBlockWritesNothing) {
  Scene scene = block_scene("blocks_barrel.json");
  const std::filesystem::path folder = voussoir::test_support::test_path("export");
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  const std::string output = (folder / "vault.obj").string();
  const auto written = write_block_files(build_block_geometry(*scene.blocks), BlockFileFormat::Obj, output, "b.json");
  ASSERT_EQ(written.size(), scene.blocks->blocks.size() + 2);
  EXPECT_EQ(written.front(), output);
  EXPECT_EQ(written[1], (folder / "vault_block_0001.obj").string());
  EXPECT_EQ(written.back(), (folder / "vault_blocks.csv").string());
  for (const auto& path : written) EXPECT_TRUE(std::filesystem::exists(path)) << path;

  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  scene.blocks->blocks[2].faces.pop_back();  // block_0003 is left open
  try {
    write_block_files(build_block_geometry(*scene.blocks), BlockFileFormat::Stl, (folder / "vault.stl").string(), "b.json");
    FAIL() << "an open block was exported";
  } catch (const InputError& error) {
    EXPECT_NE(error.element().find("block_0003"), std::string::npos) << error.what();
  }
  EXPECT_TRUE(std::filesystem::is_empty(folder));
  std::filesystem::remove_all(folder);
}
