#pragma once
// Colour maps for scalar quantities on structures (force densities, forces,
// weights). GL-free.
//
// `viridis` is the perceptually uniform map of matplotlib (sampled at 9
// stops, linear in between). `ColorMapping` maps a quantity's values to
// [0, 1] on a linear, logarithmic or quantile (rank) scale over the data's
// range or a range the user gives; values outside the range clamp to its
// ends, and no input (NaN, infinities, non-positive values on a log scale)
// gives NaN.

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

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

// How values are spread over the colours:
//   Linear    t = (v - lo) / (hi - lo);
//   Log       t = (ln v - ln lo) / (ln hi - ln lo), lo the smallest positive
//             value (or the user's lo); v <= lo gives 0, so zero and
//             negative values take the lowest colour;
//   Quantile  t = the rank of v among the data's finite values clamped to
//             [lo, hi], over (n - 1), interpolated linearly between
//             consecutive distinct values (ties take their mean rank), so
//             each colour band holds about as many edges.
enum class ColorScale { Linear, Log, Quantile };

// What edges are coloured by: force density q, horizontal force q x plan
// length |e| (what engineers read off a TNA force diagram: the length of the
// dual edge), or axial force q x length in space (thrust in the bar).
enum class ColorQuantity { ForceDensity, HorizontalForce, AxialForce };

struct ColorOptions {
  ColorQuantity quantity = ColorQuantity::ForceDensity;
  ColorScale scale = ColorScale::Linear;
  std::optional<std::array<double, 2>> range;  // user's [lo, hi]; none: the data's range
};

struct ColorMapping {
  ColorScale scale = ColorScale::Linear;
  double lo = 0, hi = 1;         // the range shown (after the log scale's positive clamp)
  std::vector<double> knots;     // Quantile: the distinct clamped values, ascending
  std::vector<double> positions; // Quantile: their mean rank over (n - 1), ascending in [0, 1]
  bool single_value = false;     // every value is the same: one colour, no gradient
  std::string note;              // why the scale shown differs from the one asked for (empty: it does not)

  // Position in [0, 1] of `value` (0.5 for a single value; 0 for NaN).
  double normalise(double value) const;
  // The value at position t in [0, 1] (legend ticks); inverse of normalise.
  double value_at(double t) const;
};

// The mapping of `values` (#N, non-finite entries ignored) on `scale` over
// `range` or the values' own range. A user range with lo >= hi, or with
// lo <= 0 on the log scale, throws std::invalid_argument saying what to
// change; data with no positive value on the log scale is shown linear (note).
ColorMapping make_color_mapping(const Eigen::VectorXd& values, ColorScale scale,
                                const std::optional<std::array<double, 2>>& range = std::nullopt);

// RGBA of `value` under `mapping` (viridis).
std::array<float, 4> mapped_color(const ColorMapping& mapping, double value);

// "linear", "log", "quantile" -> the scale; std::invalid_argument otherwise.
ColorScale color_scale_named(const std::string& name);
std::string color_scale_name(ColorScale scale);
// "force-density", "horizontal-force", "axial-force" -> the quantity.
ColorQuantity color_quantity_named(const std::string& name);
std::string color_quantity_name(ColorQuantity quantity);
// "LO,HI" (finite, LO < HI) -> the range; std::invalid_argument otherwise.
std::array<double, 2> parse_color_range(const std::string& text);

// Legend title of a quantity, with its units: the scenes carry none, so
// "(scene units)": force per length for q, force for the forces.
std::string color_quantity_legend(ColorQuantity quantity, ColorScale scale);

}  // namespace voussoir::viewer
