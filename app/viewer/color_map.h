#pragma once
// Colour maps for scalar quantities on structures (force densities, weights).
//
// `viridis` is the perceptually uniform map of matplotlib (sampled at 9
// stops, linear in between); `ScalarRange` maps a quantity's values to [0, 1]
// over the range shown by the legend. GL-free.

#include <Eigen/Core>
#include <array>

namespace voussoir::viewer {

using Rgb = std::array<float, 3>;

// t in [0, 1] (clamped) -> RGB in [0, 1].
Rgb viridis(double t);

struct ScalarRange {
  double min = 0, max = 1;
  // Normalised position of `value` in the range (0.5 when the range is empty).
  double normalise(double value) const;
};

// The range of `values` (finite entries only); [0, 1] when there are none.
ScalarRange range_of(const Eigen::VectorXd& values);

}  // namespace voussoir::viewer
