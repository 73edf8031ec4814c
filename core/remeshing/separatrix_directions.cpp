#include "core/remeshing/separatrix_directions.h"

#include <cmath>

namespace voussoir {

std::vector<Eigen::Vector2d> separatrix_directions(const CrossFieldSampler& field, const Eigen::Vector2d& point,
                                                   int index, double radius) {
  // The signed angle from the radial direction to the nearest cross
  // direction, in (-45, 45] degrees, at 360 points of the circle. It falls
  // through zero once per separatrix and jumps by 90 degrees in between.
  constexpr int samples = 360;
  std::vector<double> offset(samples);
  for (int j = 0; j < samples; ++j) {
    const double phi = 2 * M_PI * j / samples;
    const Eigen::Vector2d radial(std::cos(phi), std::sin(phi));
    const Eigen::Vector2d q = point + radius * radial;
    const int t = field.locate(q);
    if (t < 0) return {};
    const Eigen::Vector2d d = field.direction(q, t, radial);
    offset[j] = std::atan2(radial.x() * d.y() - radial.y() * d.x(), radial.dot(d));
  }
  std::vector<Eigen::Vector2d> directions;
  for (int j = 0; j < samples; ++j) {
    const double a = offset[j], b = offset[(j + 1) % samples];
    const bool crosses = (a > 0 && b <= 0) || (a < 0 && b >= 0);
    if (!crosses || std::abs(a - b) > M_PI / 6) continue;  // a jump, not a zero
    const double phi = 2 * M_PI * (j + a / (a - b)) / samples;
    directions.emplace_back(std::cos(phi), std::sin(phi));
  }
  if (static_cast<int>(directions.size()) != 4 - index) return {};
  return directions;
}

}  // namespace voussoir
