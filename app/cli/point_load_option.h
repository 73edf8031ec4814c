#pragma once
// --load-block B --load FX,FY,FZ of `voussoir stand` and `voussoir simulate`:
// the point load (core/stability/point_load.h) both take in the same terms.

#include <cmath>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "core/input_error.h"
#include "core/option_error.h"
#include "core/stability/point_load.h"

namespace voussoir::cli {

// FX,FY,FZ: three finite numbers, else InputError naming --load.
inline Eigen::Vector3d parse_force(const std::string& text) {
  std::stringstream stream(text);
  std::string part;
  std::vector<double> values;
  while (std::getline(stream, part, ',')) {
    try {
      size_t used = 0;
      values.push_back(std::stod(part, &used));
      if (used != part.size()) values.clear();
    } catch (const std::exception&) {
      values.clear();
    }
    if (values.empty() || !std::isfinite(values.back())) break;
  }
  if (values.size() != 3 || !std::isfinite(values[2]) || text.back() == ',')
    throw InputError("--load", text, "is not a force FX,FY,FZ", "write three finite numbers, e.g. --load 1000,0,0");
  return {values[0], values[1], values[2]};
}

// Inputs:
//   load_block  --load-block (-1: not given)
//   load        --load text FX,FY,FZ ("" : not given)
// Neither given: no load. Throws OptionError when only one is given,
// InputError when the force is not three finite numbers.
inline std::optional<PointLoad> point_load_option(int load_block, const std::string& load) {
  if ((load_block >= 0) != !load.empty())
    throw OptionError("--load-block / --load", "one is given without the other",
                      "give both: --load-block B --load FX,FY,FZ");
  if (load.empty()) return std::nullopt;
  PointLoad point_load;
  point_load.block = load_block;
  point_load.force = parse_force(load);
  return point_load;
}

}  // namespace voussoir::cli
