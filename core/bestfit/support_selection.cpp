#include "core/bestfit/support_selection.h"

#include <algorithm>
#include <set>
#include <string>

#include "core/input_error.h"

namespace voussoir {
namespace {

double polyline_distance(const std::vector<Eigen::Vector2d>& polyline, const Eigen::Vector2d& p) {
  if (polyline.size() == 1) return (p - polyline[0]).norm();
  double best = 1e300;
  for (size_t i = 0; i + 1 < polyline.size(); ++i) {
    const Eigen::Vector2d a = polyline[i], d = polyline[i + 1] - a;
    const double s = std::clamp((p - a).dot(d) / std::max(d.squaredNorm(), 1e-300), 0.0, 1.0);
    best = std::min(best, (p - a - s * d).norm());
  }
  return best;
}

}  // namespace

std::vector<int> select_supports(const Eigen::MatrixXd& vertices, const std::vector<std::vector<int>>& boundary_loops,
                                 const SupportSelection& selection) {
  std::set<int> chosen;
  const int num_vertices = static_cast<int>(vertices.rows());
  for (size_t k = 0; k < boundary_loops.size(); ++k) {
    const bool take = selection.whole_boundary || (k == 0 && selection.outer_boundary) ||
                      (k > 0 && selection.hole_boundaries);
    if (take) chosen.insert(boundary_loops[k].begin(), boundary_loops[k].end());
  }
  auto plan = [&](int v) { return Eigen::Vector2d(vertices(v, 0), vertices(v, 1)); };
  for (const auto& polyline : selection.boundary_polylines)
    for (const auto& loop : boundary_loops)
      for (int v : loop)
        if (polyline_distance(polyline, plan(v)) <= selection.tolerance) chosen.insert(v);
  for (const auto& polyline : selection.interior_polylines) {
    bool any = false;
    for (int v = 0; v < num_vertices; ++v)
      if (polyline_distance(polyline, plan(v)) <= selection.tolerance) chosen.insert(v), any = true;
    if (any || num_vertices == 0) continue;
    // No vertex that close: the nearest vertex to each of 8 samples per piece.
    std::vector<Eigen::Vector2d> samples = {polyline.front()};
    for (size_t i = 0; i + 1 < polyline.size(); ++i)
      for (int k = 1; k <= 8; ++k) samples.push_back(polyline[i] + (polyline[i + 1] - polyline[i]) * (k / 8.0));
    for (const auto& sample : samples) {
      int nearest = 0;
      for (int v = 1; v < num_vertices; ++v)
        if ((plan(v) - sample).squaredNorm() < (plan(nearest) - sample).squaredNorm()) nearest = v;
      chosen.insert(nearest);
    }
  }
  for (size_t k = 0; k < selection.indices.size(); ++k) {
    const int v = selection.indices[k];
    if (v < 0 || v >= num_vertices)
      throw InputError("bestfit.supports", "indices[" + std::to_string(k) + "]",
                       "is " + std::to_string(v) + ", not a vertex (there are " + std::to_string(num_vertices) + ")",
                       "give indices in 0.." + std::to_string(num_vertices - 1));
    chosen.insert(v);
  }
  return {chosen.begin(), chosen.end()};
}

}  // namespace voussoir
