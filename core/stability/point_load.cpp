#include "core/stability/point_load.h"

#include <cmath>

#include "core/option_error.h"

namespace voussoir {

void check_point_load(const PointLoad& load, const std::vector<bool>& supports) {
  const int count = static_cast<int>(supports.size());
  const std::string element = "load block " + std::to_string(load.block);
  if (load.block < 0 || load.block >= count)
    throw OptionError(element, "is not a block (there are " + std::to_string(count) + ")",
                      "give a block index from 0 to " + std::to_string(count - 1));
  if (supports[load.block])
    throw OptionError(element, "is a support: supports are held fixed, a load there has no effect",
                      "load a free block");
  const double size = load.force.norm();
  if (!(size > 0) || !std::isfinite(size))
    throw OptionError("load", "is zero or not finite", "give a force vector FX,FY,FZ with a length > 0");
}

}  // namespace voussoir
