#include "app/viewer/tube_mesh.h"

#include <algorithm>
#include <cmath>

namespace voussoir::viewer {

TubeMesh tube_mesh(const std::vector<glm::vec3>& points, const std::vector<float>& radii, int sides) {
  TubeMesh tube;
  for (size_t k = 0; 2 * k + 1 < points.size() && k < radii.size(); ++k) {
    const glm::vec3 a = points[2 * k], b = points[2 * k + 1];
    const glm::vec3 axis = b - a;
    const float length = glm::length(axis);
    if (!(length > 0) || !std::isfinite(length)) continue;
    const glm::vec3 t = axis / length;
    // Any unit vector across the axis, then the third of the frame.
    const glm::vec3 helper = std::abs(t.z) < 0.9f ? glm::vec3(0, 0, 1) : glm::vec3(1, 0, 0);
    const glm::vec3 u = glm::normalize(glm::cross(t, helper)), v = glm::cross(t, u);
    const unsigned first = unsigned(tube.positions.size());
    for (int s = 0; s < sides; ++s) {
      const double angle = 2 * M_PI * s / sides;
      const glm::vec3 n = float(std::cos(angle)) * u + float(std::sin(angle)) * v;
      for (const glm::vec3& end : {a, b}) {
        tube.positions.push_back(end + radii[k] * n);
        tube.normals.push_back(n);
        tube.source.push_back(int(k));
      }
    }
    for (int s = 0; s < sides; ++s) {
      const unsigned a0 = first + 2 * s, b0 = a0 + 1, a1 = first + 2 * ((s + 1) % sides), b1 = a1 + 1;
      tube.indices.insert(tube.indices.end(), {a0, a1, b1, a0, b1, b0});
    }
  }
  return tube;
}

TubeMesh marker_mesh(const std::vector<glm::vec3>& centres, const std::vector<float>& radii) {
  static const glm::vec3 kAxes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  // The eight faces, counter-clockwise seen from outside.
  static const unsigned kFaces[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                                        {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  TubeMesh markers;
  for (size_t k = 0; k < centres.size() && k < radii.size(); ++k) {
    const unsigned first = unsigned(markers.positions.size());
    for (const glm::vec3& axis : kAxes) {
      markers.positions.push_back(centres[k] + radii[k] * axis);
      markers.normals.push_back(axis);
      markers.source.push_back(int(k));
    }
    for (const auto& face : kFaces)
      for (unsigned corner : face) markers.indices.push_back(first + corner);
  }
  return markers;
}

TubeMesh ring_mesh(const std::vector<glm::vec3>& centres, const std::vector<float>& radii, float width, int segments) {
  TubeMesh rings;
  for (size_t k = 0; k < centres.size() && k < radii.size(); ++k) {
    if (!(radii[k] > 0)) continue;
    const unsigned first = unsigned(rings.positions.size());
    const float inner = std::max(0.0f, radii[k] - width), outer = radii[k] + width;
    for (int s = 0; s < segments; ++s) {
      const double angle = 2 * M_PI * s / segments;
      const glm::vec3 direction(float(std::cos(angle)), float(std::sin(angle)), 0.f);
      for (float r : {inner, outer}) {
        rings.positions.push_back(centres[k] + r * direction);
        rings.normals.push_back({0, 0, 1});
        rings.source.push_back(int(k));
      }
    }
    for (int s = 0; s < segments; ++s) {
      const unsigned i0 = first + 2 * s, o0 = i0 + 1, i1 = first + 2 * ((s + 1) % segments), o1 = i1 + 1;
      rings.indices.insert(rings.indices.end(), {i0, o0, o1, i0, o1, i1});
    }
  }
  return rings;
}

}  // namespace voussoir::viewer
