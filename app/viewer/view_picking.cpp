#include "app/viewer/view_picking.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace voussoir::viewer {
namespace {

double segment_distance(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
  const glm::dvec2 d = b - a;
  const double length2 = glm::dot(d, d);
  const double t = length2 > 0 ? std::clamp(glm::dot(p - a, d) / length2, 0.0, 1.0) : 0.0;
  return glm::length(p - (a + t * d));
}

// A vertex projected to the viewport: pixel position and NDC depth; visible
// is false when it lies behind the eye.
struct Projected {
  glm::dvec2 pixel{0};
  double depth = 0;
  bool visible = false;
};

}  // namespace

Hover pick_form(const SceneGeometry& geometry, glm::dvec2 world, double tolerance) {
  Hover best;
  double best_distance = tolerance;
  for (int i = 0; i < geometry.num_vertices(); ++i) {
    const double d = glm::length(world - glm::dvec2(geometry.vertices(i, 0), geometry.vertices(i, 1)));
    if (d < best_distance) { best_distance = d; best = {Hover::Vertex, i}; }
  }
  if (best.kind != Hover::None) return best;
  best_distance = 0.6 * tolerance;
  for (int e = 0; e < geometry.num_edges(); ++e) {
    const int a = geometry.edges(e, 0), b = geometry.edges(e, 1);
    const double d = segment_distance(world, {geometry.vertices(a, 0), geometry.vertices(a, 1)},
                                      {geometry.vertices(b, 0), geometry.vertices(b, 1)});
    if (d < best_distance) { best_distance = d; best = {Hover::Edge, e}; }
  }
  if (best.kind != Hover::None) return best;
  for (int t = 0; t < geometry.triangles.rows(); ++t) {
    glm::dvec2 corner[3];
    for (int k = 0; k < 3; ++k) corner[k] = {geometry.vertices(geometry.triangles(t, k), 0), geometry.vertices(geometry.triangles(t, k), 1)};
    auto side = [&](int k) {
      const glm::dvec2 a = corner[k], b = corner[(k + 1) % 3];
      return (b.x - a.x) * (world.y - a.y) - (b.y - a.y) * (world.x - a.x);
    };
    const double s0 = side(0), s1 = side(1), s2 = side(2);
    if ((s0 >= 0 && s1 >= 0 && s2 >= 0) || (s0 <= 0 && s1 <= 0 && s2 <= 0)) return {Hover::Face, geometry.triangle_face[t]};
  }
  return best;
}

Hover pick_force(const SceneGeometry& geometry, glm::dvec2 world, double tolerance) {
  Hover best;
  if (!geometry.has_force_diagram()) return best;
  double best_distance = tolerance;
  const int num_duals = std::min<int>(geometry.force_vertices.rows(), geometry.num_faces());
  for (int f = 0; f < num_duals; ++f) {
    const double d = glm::length(world - glm::dvec2(geometry.force_vertices(f, 0), geometry.force_vertices(f, 1)));
    if (d < best_distance) { best_distance = d; best = {Hover::Face, f}; }
  }
  if (best.kind != Hover::None) return best;
  best_distance = 0.6 * tolerance;
  for (int e = 0; e < geometry.force_edges.rows(); ++e) {
    const int a = geometry.force_edges(e, 0), b = geometry.force_edges(e, 1);
    if (a < 0 || b < 0) continue;
    const double d = segment_distance(world, {geometry.force_vertices(a, 0), geometry.force_vertices(a, 1)},
                                      {geometry.force_vertices(b, 0), geometry.force_vertices(b, 1)});
    if (d < best_distance) { best_distance = d; best = {Hover::Edge, e}; }
  }
  return best;
}

int pick_power_circle(const SceneGeometry& geometry, glm::dvec2 world, double tolerance) {
  if (!geometry.has_weights()) return -1;
  int best = -1;
  double best_distance = tolerance;
  for (int i = 0; i < geometry.num_vertices(); ++i) {
    const double radius = std::sqrt(std::max(0.0, geometry.weights[i]));
    const double from_centre = glm::length(world - glm::dvec2(geometry.vertices(i, 0), geometry.vertices(i, 1)));
    const double d = std::min(std::abs(from_centre - radius), from_centre);
    if (d < best_distance) { best_distance = d; best = i; }
  }
  return best;
}

Hover pick_surface(const SceneGeometry& geometry, const glm::dmat4& view_projection, int width, int height,
                   glm::dvec2 pixel, double vertex_pixels, double edge_pixels) {
  const int n = geometry.num_vertices();
  std::vector<Projected> projected(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    const glm::dvec4 clip = view_projection * glm::dvec4(geometry.vertices(i, 0), geometry.vertices(i, 1),
                                                         geometry.vertices(i, 2), 1.0);
    if (!(clip.w > 1e-12)) continue;
    const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
    projected[i] = {{(ndc.x + 1) * 0.5 * width, (1 - ndc.y) * 0.5 * height}, ndc.z, std::abs(ndc.z) <= 1};
  }
  // Depth of triangle t at `at` when its projection holds `at`.
  auto depth_at = [&](int t, glm::dvec2 at, double& depth) {
    const Projected &a = projected[geometry.triangles(t, 0)], &b = projected[geometry.triangles(t, 1)],
                    &c = projected[geometry.triangles(t, 2)];
    if (!a.visible || !b.visible || !c.visible) return false;
    const glm::dvec2 ab = b.pixel - a.pixel, ac = c.pixel - a.pixel, ap = at - a.pixel;
    const double area = ab.x * ac.y - ab.y * ac.x;
    if (std::abs(area) < 1e-12) return false;
    const double u = (ap.x * ac.y - ap.y * ac.x) / area, v = (ab.x * ap.y - ab.y * ap.x) / area;
    if (u < 0 || v < 0 || u + v > 1) return false;
    depth = (1 - u - v) * a.depth + u * b.depth + v * c.depth;  // NDC depth is affine in screen space
    return true;
  };
  // A point at `at` with `depth` is hidden when a triangle that does not touch
  // vertices a or b covers it nearer to the eye.
  auto hidden = [&](glm::dvec2 at, double depth, int a, int b) {
    const double slack = 1e-7 + 1e-6 * std::abs(depth);
    for (int t = 0; t < geometry.triangles.rows(); ++t) {
      const int i = geometry.triangles(t, 0), j = geometry.triangles(t, 1), k = geometry.triangles(t, 2);
      if (i == a || j == a || k == a || i == b || j == b || k == b) continue;
      double front = 0;
      if (depth_at(t, at, front) && front < depth - slack) return true;
    }
    return false;
  };

  // Vertices near the cursor, nearest first; the first one not hidden.
  std::vector<std::pair<double, int>> near_vertices;
  for (int i = 0; i < n; ++i) {
    if (!projected[i].visible) continue;
    const double d = glm::length(projected[i].pixel - pixel);
    if (d < vertex_pixels) near_vertices.push_back({d, i});
  }
  std::sort(near_vertices.begin(), near_vertices.end());
  for (const auto& [distance, i] : near_vertices)
    if (!hidden(projected[i].pixel, projected[i].depth, i, i)) return {Hover::Vertex, i};

  // Edges: the point of each edge nearest the cursor.
  struct EdgeHit {
    double distance;
    int edge;
    glm::dvec2 at;
    double depth;
    bool operator<(const EdgeHit& other) const { return distance < other.distance; }
  };
  std::vector<EdgeHit> near_edges;
  for (int e = 0; e < geometry.num_edges(); ++e) {
    const Projected &a = projected[geometry.edges(e, 0)], &b = projected[geometry.edges(e, 1)];
    if (!a.visible || !b.visible) continue;
    const glm::dvec2 d = b.pixel - a.pixel;
    const double length2 = glm::dot(d, d);
    const double t = length2 > 0 ? std::clamp(glm::dot(pixel - a.pixel, d) / length2, 0.0, 1.0) : 0.0;
    const glm::dvec2 at = a.pixel + t * d;
    const double distance = glm::length(pixel - at);
    if (distance < edge_pixels) near_edges.push_back({distance, e, at, (1 - t) * a.depth + t * b.depth});
  }
  std::sort(near_edges.begin(), near_edges.end());
  for (const EdgeHit& hit : near_edges)
    if (!hidden(hit.at, hit.depth, geometry.edges(hit.edge, 0), geometry.edges(hit.edge, 1)))
      return {Hover::Edge, hit.edge};

  // The front-most triangle under the cursor.
  double front_depth = std::numeric_limits<double>::infinity();
  int front_triangle = -1;
  for (int t = 0; t < geometry.triangles.rows(); ++t) {
    double depth = 0;
    if (depth_at(t, pixel, depth) && depth < front_depth) {
      front_depth = depth;
      front_triangle = t;
    }
  }
  if (front_triangle >= 0 && front_triangle < static_cast<int>(geometry.triangle_face.size()))
    return {Hover::Face, geometry.triangle_face[front_triangle]};
  return {};
}

int pick_block(const BlockGeometry& blocks, const std::vector<Eigen::Affine3d>& placements,
               const glm::dmat4& view_projection, int width, int height, glm::dvec2 pixel) {
  // The ray from the near to the far plane through the pixel, in world space.
  const glm::dmat4 inverse = glm::inverse(view_projection);
  const glm::dvec2 ndc(2.0 * pixel.x / std::max(width, 1) - 1.0, 1.0 - 2.0 * pixel.y / std::max(height, 1));
  const glm::dvec4 near4 = inverse * glm::dvec4(ndc, -1.0, 1.0), far4 = inverse * glm::dvec4(ndc, 1.0, 1.0);
  if (std::abs(near4.w) < 1e-300 || std::abs(far4.w) < 1e-300) return -1;
  const glm::dvec3 origin = glm::dvec3(near4) / near4.w, direction = glm::dvec3(far4) / far4.w - origin;
  const bool placed = static_cast<int>(placements.size()) == blocks.num_blocks();
  double nearest = std::numeric_limits<double>::infinity();
  int picked = -1;
  for (int b = 0; b < blocks.num_blocks(); ++b) {
    const Eigen::Affine3d placement = placed ? placements[b] : Eigen::Affine3d::Identity();
    const auto& triangles = blocks.blocks[b].triangles;
    for (int t = 0; t < triangles.rows(); ++t) {
      glm::dvec3 corner[3];
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d p = placement * blocks.points.row(triangles(t, k)).transpose();
        corner[k] = glm::dvec3(p.x(), p.y(), p.z());
      }
      // Moller-Trumbore: origin + s direction = a + u (b - a) + v (c - a).
      const glm::dvec3 e1 = corner[1] - corner[0], e2 = corner[2] - corner[0];
      const glm::dvec3 h = glm::cross(direction, e2);
      const double det = glm::dot(e1, h);
      if (std::abs(det) < 1e-300) continue;
      const glm::dvec3 to_origin = origin - corner[0];
      const double u = glm::dot(to_origin, h) / det;
      if (u < 0 || u > 1) continue;
      const glm::dvec3 q = glm::cross(to_origin, e1);
      const double v = glm::dot(direction, q) / det;
      if (v < 0 || u + v > 1) continue;
      const double s = glm::dot(e2, q) / det;
      if (s >= 0 && s <= 1 && s < nearest) {
        nearest = s;
        picked = b;
      }
    }
  }
  return picked;
}

}  // namespace voussoir::viewer
