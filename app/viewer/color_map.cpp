#include "app/viewer/color_map.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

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

namespace {

// Piecewise-linear interpolation of y over ascending x, clamped at the ends.
double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
  if (at <= x.front()) return y.front();
  if (at >= x.back()) return y.back();
  const size_t k = static_cast<size_t>(std::upper_bound(x.begin(), x.end(), at) - x.begin());
  const double s = (at - x[k - 1]) / (x[k] - x[k - 1]);
  return y[k - 1] + s * (y[k] - y[k - 1]);
}

// Distinct values and their mean ranks over (n - 1).
void quantile_knots(std::vector<double> values, ColorMapping& mapping) {
  std::sort(values.begin(), values.end());
  const double last = std::max<double>(1, static_cast<double>(values.size()) - 1);
  for (size_t a = 0; a < values.size();) {
    size_t b = a;
    while (b < values.size() && values[b] == values[a]) ++b;
    mapping.knots.push_back(values[a]);
    mapping.positions.push_back(0.5 * static_cast<double>(a + b - 1) / last);
    a = b;
  }
}

}  // namespace

double ColorMapping::normalise(double value) const {
  if (std::isnan(value)) return 0;
  if (single_value) return 0.5;
  value = std::clamp(value, lo, hi);
  double t = 0;
  if (scale == ColorScale::Log) t = (std::log(value) - std::log(lo)) / (std::log(hi) - std::log(lo));
  else if (scale == ColorScale::Quantile && knots.size() >= 2) t = interpolate(knots, positions, value);
  else t = (value - lo) / (hi - lo);  // may overflow to inf over +-1e308: clamped below
  return std::isfinite(t) ? std::clamp(t, 0.0, 1.0) : (value >= hi ? 1.0 : 0.0);
}

double ColorMapping::value_at(double t) const {
  if (!std::isfinite(t)) t = 0;
  t = std::clamp(t, 0.0, 1.0);
  if (single_value) return lo;
  if (scale == ColorScale::Log) return std::exp(std::log(lo) + t * (std::log(hi) - std::log(lo)));
  if (scale == ColorScale::Quantile && knots.size() >= 2) return interpolate(positions, knots, t);
  return lo + t * hi - t * lo;  // no hi - lo, which overflows over +-1e308
}

ColorMapping make_color_mapping(const Eigen::VectorXd& values, ColorScale scale,
                                const std::optional<std::array<double, 2>>& range) {
  if (range && !((*range)[0] < (*range)[1]) )
    throw std::invalid_argument("the colour range's low end must be below its high end");
  if (range && scale == ColorScale::Log && !((*range)[0] > 0))
    throw std::invalid_argument("a logarithmic colour range must start above 0 (e.g. 0.01,HI)");
  ColorMapping mapping;
  mapping.scale = scale;
  std::vector<double> finite;
  double smallest_positive = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < values.size(); ++i)
    if (std::isfinite(values[i])) {
      finite.push_back(values[i]);
      if (values[i] > 0) smallest_positive = std::min(smallest_positive, values[i]);
    }
  const ScalarRange data = range_of(values);
  if (range) {
    mapping.lo = (*range)[0];
    mapping.hi = (*range)[1];
  } else if (scale == ColorScale::Log && !std::isfinite(smallest_positive)) {
    mapping.scale = ColorScale::Linear;
    mapping.note = "no positive value: shown linear";
    mapping.lo = data.min;
    mapping.hi = data.max;
  } else {
    mapping.lo = scale == ColorScale::Log ? smallest_positive : data.min;
    mapping.hi = data.max;
  }
  if (!range && !finite.empty() && mapping.lo == mapping.hi) mapping.single_value = true;
  if (mapping.scale == ColorScale::Quantile) {
    for (double& v : finite) v = std::clamp(v, mapping.lo, mapping.hi);
    quantile_knots(std::move(finite), mapping);
  }
  return mapping;
}

std::array<float, 4> mapped_color(const ColorMapping& mapping, double value) {
  const Rgb rgb = viridis(mapping.normalise(value));
  return {rgb[0], rgb[1], rgb[2], 1.0f};
}

ColorScale color_scale_named(const std::string& name) {
  if (name == "linear") return ColorScale::Linear;
  if (name == "log") return ColorScale::Log;
  if (name == "quantile") return ColorScale::Quantile;
  throw std::invalid_argument("colour scale \"" + name + "\" is not linear, log or quantile");
}

std::string color_scale_name(ColorScale scale) {
  switch (scale) {
    case ColorScale::Log: return "log";
    case ColorScale::Quantile: return "quantile";
    case ColorScale::Linear: break;
  }
  return "linear";
}

ColorQuantity color_quantity_named(const std::string& name) {
  if (name == "force-density") return ColorQuantity::ForceDensity;
  if (name == "horizontal-force") return ColorQuantity::HorizontalForce;
  if (name == "axial-force") return ColorQuantity::AxialForce;
  throw std::invalid_argument("colour quantity \"" + name + "\" is not force-density, horizontal-force or axial-force");
}

std::string color_quantity_name(ColorQuantity quantity) {
  switch (quantity) {
    case ColorQuantity::HorizontalForce: return "horizontal-force";
    case ColorQuantity::AxialForce: return "axial-force";
    case ColorQuantity::ForceDensity: break;
  }
  return "force-density";
}

std::array<double, 2> parse_color_range(const std::string& text) {
  const size_t comma = text.find(',');
  std::array<double, 2> range{NAN, NAN};
  try {
    size_t used_lo = 0, used_hi = 0;
    if (comma != std::string::npos) {
      range[0] = std::stod(text.substr(0, comma), &used_lo);
      range[1] = std::stod(text.substr(comma + 1), &used_hi);
    }
    if (used_lo != comma || used_hi != text.size() - comma - 1) range = {NAN, NAN};
  } catch (const std::exception&) {
    range = {NAN, NAN};
  }
  if (!std::isfinite(range[0]) || !std::isfinite(range[1]))
    throw std::invalid_argument("colour range \"" + text + "\" is not LO,HI with two finite numbers, e.g. 0,2");
  if (!(range[0] < range[1]))
    throw std::invalid_argument("colour range \"" + text + "\": LO must be below HI");
  return range;
}

std::string color_quantity_legend(ColorQuantity quantity, ColorScale scale) {
  std::string label;
  switch (quantity) {
    case ColorQuantity::HorizontalForce: label = "horizontal force q|e| (scene units)"; break;
    case ColorQuantity::AxialForce: label = "axial force q|e3d| (scene units)"; break;
    case ColorQuantity::ForceDensity: label = "force density q (scene units)"; break;
  }
  if (scale != ColorScale::Linear) label += ", " + color_scale_name(scale) + " scale";
  return label;
}

}  // namespace voussoir::viewer
