#include "core/tna/height_scale.h"

#include <cmath>
#include <sstream>

namespace voussoir {

HeightScaleResult solve_height_scale(const Eigen::VectorXd& harmonic, const Eigen::VectorXd& particular,
                                     const std::vector<bool>& counted, double height) {
  HeightScaleResult result;
  const Eigen::Index n = harmonic.size();
  double highest_harmonic = -INFINITY;
  // Start at the smallest s where one line alone reaches H: g(s) >= H there.
  double s = INFINITY;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!counted[static_cast<size_t>(i)]) continue;
    highest_harmonic = std::max(highest_harmonic, harmonic(i));
    if (particular(i) > 0) s = std::min(s, (height - harmonic(i)) / particular(i));
  }
  if (!(height > highest_harmonic)) {
    std::ostringstream message;
    message << "the height " << height << " is not above " << highest_harmonic
            << ", the highest unsupported vertex without load, so no scale of the force densities reaches it";
    result.message = message.str();
    return result;
  }
  if (!std::isfinite(s)) {
    result.message = "no unsupported vertex rises with the loads (no load), so no scale reaches the height";
    return result;
  }
  auto highest = [&](double at) {
    Eigen::Index top = -1;
    for (Eigen::Index i = 0; i < n; ++i)
      if (counted[static_cast<size_t>(i)] &&
          (top < 0 || harmonic(i) + at * particular(i) > harmonic(top) + at * particular(top)))
        top = i;
    return top;
  };
  // Newton on the convex g from the right: each step lands on the root of the
  // active line, which is at or right of g's root; it stops when the active
  // line no longer changes.
  for (Eigen::Index top = highest(s); result.newton_steps < n + 1; ++result.newton_steps) {
    const double next = (height - harmonic(top)) / particular(top);
    const Eigen::Index next_top = highest(next);
    s = next;
    if (next_top == top || harmonic(next_top) + s * particular(next_top) <= height) {
      result.highest_vertex = static_cast<int>(top);
      break;
    }
    top = next_top;
  }
  result.s = s;
  result.success = result.highest_vertex >= 0 && s > 0 && std::isfinite(s);
  if (!result.success) result.message = "Newton's method on the highest vertex did not end";
  return result;
}

}  // namespace voussoir
