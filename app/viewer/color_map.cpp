#include "app/viewer/color_map.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace voussoir::viewer {

Rgb viridis(double t) {
  static const float stops[9][3] = {
      {0.267f, 0.005f, 0.329f}, {0.279f, 0.175f, 0.483f}, {0.230f, 0.322f, 0.546f},
      {0.173f, 0.449f, 0.558f}, {0.128f, 0.567f, 0.551f}, {0.153f, 0.683f, 0.501f},
      {0.360f, 0.785f, 0.387f}, {0.668f, 0.862f, 0.196f}, {0.993f, 0.906f, 0.144f}};
  if (!std::isfinite(t)) t = 0;
  t = std::clamp(t, 0.0, 1.0) * 8.0;
  const int i = std::min(7, static_cast<int>(t));
  const float s = static_cast<float>(t - i);
  Rgb rgb;
  for (int c = 0; c < 3; ++c) rgb[c] = stops[i][c] * (1 - s) + stops[i + 1][c] * s;
  return rgb;
}

double ScalarRange::normalise(double value) const {
  if (!(max > min)) return 0.5;
  return std::clamp((value - min) / (max - min), 0.0, 1.0);
}

ScalarRange range_of(const Eigen::VectorXd& values) {
  ScalarRange range{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) continue;
    range.min = std::min(range.min, values[i]);
    range.max = std::max(range.max, values[i]);
  }
  if (range.min > range.max) return {0, 1};
  return range;
}

}  // namespace voussoir::viewer
