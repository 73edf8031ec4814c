#pragma once
// Vertices of a rectangular pattern named by integer lattice coordinates
// (X, Y) in [0, DX] x [0, DY] of the plan rectangle, so that points shared by
// mirrored parts of a pattern are one vertex exactly. Internal to core/compas/.

#include <algorithm>
#include <map>
#include <utility>
#include <vector>

#include "core/compas/pattern_plan.h"
#include "core/network.h"
#include "core/scene.h"

namespace voussoir::compas_patterns {

class LatticeMesh {
 public:
  // dx, dy: the lattice's divisions of the rectangle's width and height.
  LatticeMesh(const PlanRectangle& rectangle, long long dx, long long dy) : rectangle_(rectangle), dx_(dx), dy_(dy) {}

  using Point = std::pair<long long, long long>;  // (X, Y)

  // A polygon of lattice points, counter-clockwise in plan.
  void add_face(std::vector<Point> corners) { faces_.push_back(std::move(corners)); }

  long long dx() const { return dx_; }
  long long dy() const { return dy_; }

  // Vertices in row order (Y, then X), faces in the order added; supports at
  // the corners or on the whole boundary of the rectangle.
  Scene scene(PatternSupports supports) const {
    std::map<std::pair<long long, long long>, int> index;  // keyed (Y, X): row order
    for (const auto& face : faces_)
      for (const Point& p : face) index.emplace(std::make_pair(p.second, p.first), 0);
    Scene mesh;
    mesh.vertices.resize(static_cast<Eigen::Index>(index.size()), 3);
    int next = 0;
    const double width = rectangle_.x1 - rectangle_.x0, height = rectangle_.y1 - rectangle_.y0;
    for (auto& [yx, id] : index) {
      id = next++;
      const bool on_x_side = yx.second == 0 || yx.second == dx_, on_y_side = yx.first == 0 || yx.first == dy_;
      mesh.vertices.row(id) << rectangle_.x0 + width * static_cast<double>(yx.second) / static_cast<double>(dx_),
          rectangle_.y0 + height * static_cast<double>(yx.first) / static_cast<double>(dy_), 0.0;
      if (supports == PatternSupports::All ? on_x_side || on_y_side : on_x_side && on_y_side)
        mesh.supports.push_back(id);
    }
    for (const auto& face : faces_) {
      std::vector<int> ids;
      for (const Point& p : face) ids.push_back(index.at({p.second, p.first}));
      mesh.faces.push_back(std::move(ids));
    }
    mesh.edges = edges_from_faces(mesh.faces);
    return mesh;
  }

 private:
  PlanRectangle rectangle_;
  long long dx_, dy_;
  std::vector<std::vector<Point>> faces_;
};

}  // namespace voussoir::compas_patterns
