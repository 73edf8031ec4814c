// The surface files of `voussoir export` (app/viewer/surface_export.h): the
// OBJ reads back to the scene's vertices, faces and edges exactly, the STL to
// its triangles (as floats, with unit normals), the CSV to every edge's q and
// its forces (refusals and the command: tests/cli/test_cli_export.cpp).

#include "app/viewer/surface_export.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/viewer/scene_on_load.h"
#include "core/input_error.h"
#include "core/scene_io.h"

using namespace voussoir;
using namespace voussoir::viewer;

namespace {

Scene circular_vault() {
  Scene scene = read_scene(std::string(VOUSSOIR_SOURCE_DIR) + "/examples/circular_vault.json");
  prepare_scene_for_display(scene, "circular_vault.json");  // the heights, as export solves them
  return scene;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream stream(text);
  for (std::string line; std::getline(stream, line);) lines.push_back(line);
  return lines;
}

}  // namespace

TEST(SurfaceExport, ObjReadsBackToTheScenesVerticesFacesAndEdges) {
  const Scene scene = circular_vault();
  const SceneGeometry g = build_scene_geometry(scene);
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::vector<int>> faces;
  std::vector<std::pair<int, int>> lines;
  std::vector<std::string> objects;
  for (const std::string& line : lines_of(surface_obj(g))) {
    std::istringstream in(line);
    std::string tag;
    in >> tag;
    if (tag == "v") {
      Eigen::Vector3d p;
      in >> p.x() >> p.y() >> p.z();
      vertices.push_back(p);
    } else if (tag == "f") {
      std::vector<int> face;
      for (int v; in >> v;) face.push_back(v - 1);
      faces.push_back(face);
    } else if (tag == "l") {
      int a = 0, b = 0;
      in >> a >> b;
      lines.emplace_back(a - 1, b - 1);
    } else if (tag == "o") {
      std::string name;
      in >> name;
      objects.push_back(name);
    }
  }
  const int n = scene.num_vertices();
  EXPECT_EQ(objects, (std::vector<std::string>{"surface", "thrust_network", "form_diagram"}));
  ASSERT_EQ(vertices.size(), size_t(2 * n));
  for (int i = 0; i < n; ++i) {
    EXPECT_TRUE(vertices[i] == scene.vertices.row(i).transpose()) << i;  // 17 digits: the same doubles
    EXPECT_TRUE(vertices[n + i] == Eigen::Vector3d(scene.vertices(i, 0), scene.vertices(i, 1), 0)) << i;
  }
  EXPECT_EQ(faces, scene.faces);
  ASSERT_EQ(lines.size(), size_t(2 * scene.num_edges()));
  for (int e = 0; e < scene.num_edges(); ++e) {
    EXPECT_EQ(lines[e], std::make_pair(scene.edges(e, 0), scene.edges(e, 1)));
    EXPECT_EQ(lines[scene.num_edges() + e], std::make_pair(n + scene.edges(e, 0), n + scene.edges(e, 1)));
  }
}

TEST(SurfaceExport, StlHoldsEveryTriangleWithItsUnitNormal) {
  const SceneGeometry g = build_scene_geometry(circular_vault());
  const std::string stl = surface_stl(g);
  uint32_t count = 0;
  std::memcpy(&count, stl.data() + 80, 4);
  ASSERT_EQ(count, uint32_t(g.triangles.rows()));
  ASSERT_EQ(stl.size(), 84u + 50u * count);
  for (uint32_t t = 0; t < count; ++t) {
    float record[12];
    std::memcpy(record, stl.data() + 84 + 50 * t, sizeof record);
    const Eigen::Vector3f normal(record[0], record[1], record[2]);
    EXPECT_NEAR(normal.norm(), 1.0f, 1e-6f);
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) EXPECT_EQ(record[3 + 3 * k + c], float(g.vertices(g.triangles(t, k), c)));
    const Eigen::Vector3d a = g.vertices.row(g.triangles(t, 0)), b = g.vertices.row(g.triangles(t, 1)),
                          c = g.vertices.row(g.triangles(t, 2));
    EXPECT_GT(normal.cast<double>().dot((b - a).cross(c - a)), 0);
  }
}

TEST(SurfaceExport, CsvHasEveryEdgesForceDensityAndForces) {
  const Scene scene = circular_vault();
  const SceneGeometry g = build_scene_geometry(scene);
  const std::vector<std::string> rows = lines_of(edge_table_csv(g));
  ASSERT_EQ(rows.size(), size_t(scene.num_edges() + 1));
  EXPECT_EQ(rows[0], "edge,i,j,force_density,plan_length,length,horizontal_force,axial_force");
  for (int e = 0; e < scene.num_edges(); ++e) {
    std::istringstream in(rows[e + 1]);
    std::vector<double> cells;
    for (std::string cell; std::getline(in, cell, ',');) cells.push_back(std::stod(cell));
    ASSERT_EQ(cells.size(), 8u);
    const Eigen::Vector3d d = scene.vertices.row(scene.edges(e, 1)) - scene.vertices.row(scene.edges(e, 0));
    EXPECT_EQ(cells[0], e);
    EXPECT_EQ(cells[1], scene.edges(e, 0));
    EXPECT_EQ(cells[2], scene.edges(e, 1));
    EXPECT_EQ(cells[3], scene.force_densities[e]);
    EXPECT_EQ(cells[4], d.head<2>().norm());
    EXPECT_EQ(cells[5], d.norm());
    EXPECT_EQ(cells[6], scene.force_densities[e] * d.head<2>().norm());
    EXPECT_EQ(cells[7], scene.force_densities[e] * d.norm());
  }
}

