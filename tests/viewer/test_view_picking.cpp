// Picking in the viewer's views (app/viewer/view_picking.h): what the 3D
// pick returns is where the cursor is (a vertex within its radius, an edge
// within its band, a face whose projected triangle holds the cursor), and
// elements hidden behind the surface are never picked.

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>
#include <random>

#include "app/viewer/view_picking.h"
#include "core/network.h"
#include "tests/support/random_point.h"

using namespace voussoir;
using namespace voussoir::viewer;

namespace {

constexpr int kWidth = 400, kHeight = 300;

// An n x n grid over [x0, x0 + size]^2 at height z (plus a bump), appended to `scene`.
void add_grid(Scene& scene, int n, double x0, double y0, double size, double z, double bump) {
  const int base = scene.num_vertices();
  Eigen::MatrixX3d grown(base + n * n, 3);
  grown.topRows(base) = scene.vertices;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double u = double(i) / (n - 1), v = double(j) / (n - 1);
      grown.row(base + j * n + i) << x0 + size * u, y0 + size * v, z + bump * u * (1 - u) * v * (1 - v);
    }
  scene.vertices = grown;
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const int a = base + j * n + i, b = a + 1, c = a + n + 1, d = a + n;
      scene.faces.push_back({a, b, c});
      scene.faces.push_back({a, c, d});
    }
}

SceneGeometry geometry_of(Scene scene) {
  scene.edges = edges_from_faces(scene.faces);
  return build_scene_geometry(scene);
}

glm::dmat4 camera(glm::dvec3 eye, glm::dvec3 target) {
  const glm::dmat4 projection = glm::perspective(0.8, double(kWidth) / kHeight, 0.1, 50.0);
  return projection * glm::lookAt(eye, target, glm::dvec3(0, 1, 0.3));
}

glm::dvec2 to_pixel(const glm::dmat4& view_projection, const Eigen::Vector3d& p) {
  const glm::dvec4 clip = view_projection * glm::dvec4(p.x(), p.y(), p.z(), 1.0);
  return {(clip.x / clip.w + 1) * 0.5 * kWidth, (1 - clip.y / clip.w) * 0.5 * kHeight};
}

bool inside_triangle(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
  auto side = [](glm::dvec2 u, glm::dvec2 v, glm::dvec2 w) { return (v.x - u.x) * (w.y - u.y) - (v.y - u.y) * (w.x - u.x); };
  const double s0 = side(a, b, p), s1 = side(b, c, p), s2 = side(c, a, p);
  const double tolerance = 1e-9;
  return (s0 >= -tolerance && s1 >= -tolerance && s2 >= -tolerance) || (s0 <= tolerance && s1 <= tolerance && s2 <= tolerance);
}

double segment_pixels(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
  const glm::dvec2 d = b - a;
  const double t = std::clamp(glm::dot(p - a, d) / glm::dot(d, d), 0.0, 1.0);
  return glm::length(p - (a + t * d));
}

}  // namespace

TEST(PickSurface, VertexEdgeAndFaceUnderTheCursor) {
  Scene scene;
  add_grid(scene, 4, -1, -1, 2, 0, 0.8);
  const SceneGeometry g = geometry_of(scene);
  const glm::dmat4 view_projection = camera({0.3, -0.4, 3.0}, {0, 0, 0});
  // Every vertex, picked at its own projection.
  for (int i = 0; i < g.num_vertices(); ++i) {
    const Hover hover = pick_surface(g, view_projection, kWidth, kHeight, to_pixel(view_projection, g.vertices.row(i)));
    EXPECT_EQ(hover.kind, Hover::Vertex) << "vertex " << i;
    EXPECT_EQ(hover.index, i);
  }
  // Every edge at its projected midpoint (the grid's edges are > 16 pixels on screen).
  for (int e = 0; e < g.num_edges(); ++e) {
    const glm::dvec2 a = to_pixel(view_projection, g.vertices.row(g.edges(e, 0)));
    const glm::dvec2 b = to_pixel(view_projection, g.vertices.row(g.edges(e, 1)));
    ASSERT_GT(glm::length(b - a), 16.0);
    const Hover hover = pick_surface(g, view_projection, kWidth, kHeight, 0.5 * (a + b));
    EXPECT_EQ(hover.kind, Hover::Edge) << "edge " << e;
    EXPECT_EQ(hover.index, e);
  }
  // Every face at its projected centroid.
  for (int t = 0; t < g.triangles.rows(); ++t) {
    glm::dvec2 centroid(0);
    for (int k = 0; k < 3; ++k) centroid += to_pixel(view_projection, g.vertices.row(g.triangles(t, k))) / 3.0;
    const Hover hover = pick_surface(g, view_projection, kWidth, kHeight, centroid);
    EXPECT_EQ(hover.kind, Hover::Face) << "triangle " << t;
    EXPECT_EQ(hover.index, g.triangle_face[t]);
  }
  // Far from the surface: nothing.
  EXPECT_EQ(pick_surface(g, view_projection, kWidth, kHeight, {1, 1}).kind, Hover::None);
}

TEST(PickSurface, WhatIsPickedIsWhereTheCursorIs) {
  Scene scene;
  add_grid(scene, 7, -1, -1, 2, 0, 1.5);
  const SceneGeometry g = geometry_of(scene);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(0, kWidth), y(0, kHeight), angle(0, 6.283);
  int picked[4] = {0, 0, 0, 0};
  for (int trial = 0; trial < 2000; ++trial) {
    const double a = angle(rng);
    const glm::dmat4 view_projection = camera({3 * std::cos(a), 3 * std::sin(a), 2.0}, {0, 0, 0.2});
    const Eigen::Vector2d drawn = test_support::random_point(x, y, rng);
    const glm::dvec2 cursor(drawn.x(), drawn.y());
    const Hover hover = pick_surface(g, view_projection, kWidth, kHeight, cursor, 8.0, 5.0);
    ++picked[hover.kind];
    if (hover.kind == Hover::Vertex) {
      EXPECT_LT(glm::length(to_pixel(view_projection, g.vertices.row(hover.index)) - cursor), 8.0);
    } else if (hover.kind == Hover::Edge) {
      EXPECT_LT(segment_pixels(cursor, to_pixel(view_projection, g.vertices.row(g.edges(hover.index, 0))),
                               to_pixel(view_projection, g.vertices.row(g.edges(hover.index, 1)))),
                5.0);
    } else if (hover.kind == Hover::Face) {
      bool holds = false;
      for (int t = 0; t < g.triangles.rows(); ++t)
        if (g.triangle_face[t] == hover.index)
          holds = holds || inside_triangle(cursor, to_pixel(view_projection, g.vertices.row(g.triangles(t, 0))),
                                           to_pixel(view_projection, g.vertices.row(g.triangles(t, 1))),
                                           to_pixel(view_projection, g.vertices.row(g.triangles(t, 2))));
      EXPECT_TRUE(holds) << "face " << hover.index;
    }
  }
  // The sampling reached every kind.
  for (int kind = 0; kind < 4; ++kind) EXPECT_GT(picked[kind], 0) << "kind " << kind;
}

TEST(PickSurface, ElementsBehindTheSurfaceAreNotPicked) {
  // A small grid under a large square sheet, seen from above: the grid's
  // vertices project inside the sheet, which hides them.
  Scene scene;
  add_grid(scene, 2, -2, -2, 4, 1.0, 0.0);   // vertices 0-3, faces 0-1 (the sheet on top)
  add_grid(scene, 3, 0.5, -1.3, 0.6, 0.0, 0.0);  // below, away from the sheet's diagonal
  const SceneGeometry g = geometry_of(scene);
  const glm::dmat4 from_above = camera({0.1, -0.2, 4.0}, {0, 0, 0});
  for (int i = 4; i < g.num_vertices(); ++i) {
    const Hover hover = pick_surface(g, from_above, kWidth, kHeight, to_pixel(from_above, g.vertices.row(i)));
    EXPECT_EQ(hover.kind, Hover::Face) << "vertex " << i << " is under the sheet";
    EXPECT_LT(hover.index, 2);
  }
  // Seen from below, the same vertices are in front and are picked.
  const glm::dmat4 from_below = camera({0.1, -0.2, -3.0}, {0, 0, 0});
  for (int i = 4; i < g.num_vertices(); ++i) {
    const Hover hover = pick_surface(g, from_below, kWidth, kHeight, to_pixel(from_below, g.vertices.row(i)));
    EXPECT_EQ(hover.kind, Hover::Vertex);
    EXPECT_EQ(hover.index, i);
  }
}
