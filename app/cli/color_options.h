#pragma once
// The colour options of `render` and `export` (glTF): what the networks are
// coloured by, on which scale, over which range (app/viewer/color_map.h,
// docs/viewer.md "Colours").

#include <CLI/CLI.hpp>
#include <stdexcept>
#include <string>

#include "app/viewer/color_map.h"
#include "core/input_error.h"

namespace voussoir::cli {

struct ColorArguments {
  std::string quantity = "force-density", scale = "linear", range;

  bool given() const { return quantity != "force-density" || scale != "linear" || !range.empty(); }
  // Throws InputError naming the option when the range cannot be read or
  // does not suit the scale.
  viewer::ColorOptions options() const {
    viewer::ColorOptions result;
    result.quantity = viewer::color_quantity_named(quantity);
    result.scale = viewer::color_scale_named(scale);
    if (range.empty()) return result;
    try {
      result.range = viewer::parse_color_range(range);
      viewer::make_color_mapping(Eigen::VectorXd(), result.scale, result.range);  // the scale's own checks
    } catch (const std::invalid_argument& error) {
      throw InputError("command line", "--color-range " + range, error.what(),
                       "give LO,HI with LO < HI (LO > 0 on the log scale), e.g. --color-range 0.5,2");
    }
    return result;
  }
};

// Adds --color-by, --color-scale and --color-range; `arguments` must outlive
// the command (keep it in the callback's shared state).
inline void add_color_options(CLI::App* command, ColorArguments& arguments, const std::string& applies_to = "") {
  command->add_option("--color-by", arguments.quantity,
                      "Colour the networks by force-density q, horizontal-force (q x plan length) or axial-force "
                      "(q x length)" + applies_to)
      ->check(CLI::IsMember({"force-density", "horizontal-force", "axial-force"}))
      ->capture_default_str();
  command->add_option("--color-scale", arguments.scale,
                      "Colour scale: linear, log or quantile (equal numbers of edges per colour)" + applies_to)
      ->check(CLI::IsMember({"linear", "log", "quantile"}))
      ->capture_default_str();
  command->add_option("--color-range", arguments.range,
                      "LO,HI: the values at the ends of the colour scale, beyond them clamped (default: the data's "
                      "range)" + applies_to);
}

}  // namespace voussoir::cli
