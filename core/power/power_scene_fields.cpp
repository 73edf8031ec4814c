#include "core/power/power_scene_fields.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/cross2.h"
#include "core/input_error.h"
#include "core/power/boundary_conditions.h"
#include "core/power/power_diagram.h"

namespace voussoir {

bool loop_is_convex(const Eigen::MatrixX2d& V, const std::vector<int>& loop) {
  const double area = polygon_area(V, loop);
  const size_t n = loop.size();
  for (size_t k = 0; k < n; ++k) {
    const Eigen::Vector2d in = (V.row(loop[k]) - V.row(loop[(k + n - 1) % n])).transpose();
    const Eigen::Vector2d out = (V.row(loop[(k + 1) % n]) - V.row(loop[k])).transpose();
    if (cross2(in, out) * (area > 0 ? 1 : -1) < -1e-12 * in.norm() * out.norm()) return false;
  }
  return true;
}

std::vector<int> vertices_outside_convex_loop(const Eigen::MatrixX2d& V, const std::vector<int>& loop) {
  const size_t n = loop.size();
  const double side = polygon_area(V, loop) > 0 ? 1 : -1;  // the inside is on the left of a CCW loop
  const double extent = (V.colwise().maxCoeff() - V.colwise().minCoeff()).norm();
  // Signed distance to each edge's line, inside positive; one column pass per edge.
  Eigen::VectorXd nearest = Eigen::VectorXd::Constant(V.rows(), std::numeric_limits<double>::infinity());
  for (size_t k = 0; k < n; ++k) {
    const Eigen::Vector2d a = V.row(loop[k]).transpose(), b = V.row(loop[(k + 1) % n]).transpose();
    const Eigen::Vector2d inward = side * Eigen::Vector2d(a.y() - b.y(), b.x() - a.x()).normalized();
    nearest = nearest.cwiseMin(V * inward - Eigen::VectorXd::Constant(V.rows(), inward.dot(a)));
  }
  std::vector<int> outside;
  for (Eigen::Index v = 0; v < V.rows(); ++v)
    if (nearest(v) < -1e-12 * extent) outside.push_back(static_cast<int>(v));
  return outside;
}

// Tuples written by from-weights are derived from the weights: imposing them
// again would undo an edit of the weights made afterwards.
void apply_segment_tuples(const std::vector<BoundarySegment>& segments, const Eigen::MatrixX2d& V, Eigen::VectorXd& w,
                          const std::string& source) {
  std::vector<int> set_by(static_cast<size_t>(V.rows()), -1);
  const double scale = std::max(1.0, V.cwiseAbs().maxCoeff() * V.cwiseAbs().maxCoeff());
  for (size_t k = 0; k < segments.size(); ++k) {
    const BoundarySegment& segment = segments[k];
    if (!segment.has_plane || segment.fitted) continue;
    for (int v : segment.vertices) {
      const double weight = weight_on_segment_plane(V.row(v).transpose(), segment.a, segment.b, segment.h);
      if (set_by[static_cast<size_t>(v)] >= 0 && std::abs(w(v) - weight) > 1e-9 * scale)
        throw InputError(source, "segments[" + std::to_string(k) + "]", "vertex " + std::to_string(v) + " is on segments " +
                         std::to_string(set_by[static_cast<size_t>(v)]) + " and " + std::to_string(k) +
                         " whose planes give it different weights",
                         "make both planes pass through its lifted point: a x + b y + h equal for both at that vertex");
      w(v) = weight;
      set_by[static_cast<size_t>(v)] = static_cast<int>(k);
    }
  }
}

}  // namespace voussoir
