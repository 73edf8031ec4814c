#include "app/viewer/view_guides.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace voussoir::viewer {
namespace {

// The round values around x: m x 10^k for m in 1, 2, 5 (and 10).
double round_step(double x, bool at_least) {
  if (!(x > 0) || !std::isfinite(x)) return 1;
  const double decade = std::pow(10.0, std::floor(std::log10(x)));
  const double steps[] = {1, 2, 5, 10};
  if (at_least) {
    for (double m : steps)
      if (m * decade >= x * (1 - 1e-12)) return m * decade;
    return 10 * decade;
  }
  double best = decade;
  for (double m : steps)
    if (m * decade <= x * (1 + 1e-12)) best = m * decade;
  return best;
}

}  // namespace

double round_step_at_least(double x) { return round_step(x, true); }
double round_step_at_most(double x) { return round_step(x, false); }

std::string round_value_text(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

GroundGrid ground_grid(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double ground_z) {
  GroundGrid grid;
  const double side = std::max(hi.x() - lo.x(), hi.y() - lo.y());
  grid.spacing = round_step_at_least(side / 10);
  grid.z = ground_z;
  for (int k = 0; k < 2; ++k) {
    grid.lo[k] = (std::floor(lo[k] / grid.spacing) - 1) * grid.spacing;
    grid.hi[k] = (std::ceil(hi[k] / grid.spacing) + 1) * grid.spacing;
  }
  grid.cells_x = static_cast<int>(std::lround((grid.hi.x() - grid.lo.x()) / grid.spacing));
  grid.cells_y = static_cast<int>(std::lround((grid.hi.y() - grid.lo.y()) / grid.spacing));
  return grid;
}

double ground_height(const Eigen::MatrixX3d& vertices, const std::vector<bool>& supported) {
  double lowest = INFINITY, lowest_support = INFINITY;
  for (Eigen::Index i = 0; i < vertices.rows(); ++i) {
    const double z = vertices(i, 2);
    if (!std::isfinite(z)) continue;
    lowest = std::min(lowest, z);
    if (static_cast<size_t>(i) < supported.size() && supported[i]) lowest_support = std::min(lowest_support, z);
  }
  if (std::isfinite(lowest_support)) return lowest_support;
  return std::isfinite(lowest) ? lowest : 0.0;
}

ScaleBar scale_bar(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const GroundGrid& grid) {
  ScaleBar bar;
  bar.length = round_step_at_most(std::max(hi.x() - lo.x(), hi.y() - lo.y()) / 3);
  if (!(hi.x() - lo.x() > 0 || hi.y() - lo.y() > 0)) bar.length = grid.spacing;
  const double y = hi.y() + 0.5 * grid.spacing;
  bar.end = {hi.x(), y, grid.z};
  bar.start = {hi.x() - bar.length, y, grid.z};
  return bar;
}

ArrowScale arrow_scale(const std::vector<double>& magnitudes, double longest, double reference_length) {
  ArrowScale scale;
  scale.reference_length = reference_length;
  double largest = 0;
  for (double m : magnitudes)
    if (std::isfinite(m)) largest = std::max(largest, std::abs(m));
  if (!(largest > 0) || !(longest > 0)) return scale;
  // A round force per reference length, at least the one that draws the largest `longest` long.
  scale.reference_force = round_step_at_least(largest * reference_length / longest);
  scale.length_per_force = reference_length / scale.reference_force;
  return scale;
}

Arrows force_arrows(const Eigen::MatrixX3d& points, const Eigen::MatrixX3d& forces, const ArrowScale& scale,
                    bool head_at_point) {
  Arrows arrows;
  if (scale.length_per_force <= 0) return arrows;
  for (Eigen::Index i = 0; i < std::min(points.rows(), forces.rows()); ++i) {
    const Eigen::Vector3d vector = scale.length_per_force * forces.row(i).transpose();
    if (!(vector.norm() > 0) || !vector.allFinite()) continue;
    const Eigen::Vector3d p = points.row(i).transpose();
    arrows.tails.push_back(head_at_point ? Eigen::Vector3d(p - vector) : p);
    arrows.heads.push_back(head_at_point ? p : Eigen::Vector3d(p + vector));
    arrows.vertices.push_back(static_cast<int>(i));
  }
  return arrows;
}

}  // namespace voussoir::viewer
