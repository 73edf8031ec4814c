#include "core/compas/arch_pattern.h"

#include <cmath>
#include <string>

#include "core/input_error.h"

namespace voussoir {

Scene arch_pattern(const ArchPatternOptions& options) {
  const std::string source = "pattern arch";
  const double H = options.rise, L = options.span;
  if (options.n < 2) throw InputError(source, "--n", "must be at least 2", "give 2 or more vertices");
  if (options.n > 20000000) throw InputError(source, "--n", "is above 20,000,000", "give fewer vertices");
  if (!(L > 0)) throw InputError(source, "--span", "must be positive", "give a span > 0");
  const bool circle = options.spacing == ArchPatternOptions::Spacing::Circle;
  if (circle && !(H > 0)) throw InputError(source, "--rise", "must be positive", "give a rise > 0");
  if (circle && L < 2 * H)
    throw InputError(source, "--rise", "is above half the span: no circular arc has that rise",
                     "give a rise of at most span / 2, or --spacing equal");
  const int n = options.n;
  Scene mesh;
  mesh.vertices = Eigen::MatrixX3d::Zero(n, 3);
  // The circle through both springings and the crown: radius H/2 + L^2/(8H),
  // the arc spanning 2 atan2(L/2, radius - H) symmetrically about the vertical.
  const double radius = circle ? H / 2 + L * L / (8 * H) : 0;
  const double half_angle = circle ? std::atan2(L / 2, radius - H) : 0;
  const double first = (M_PI - 2 * half_angle) / 2, step = 2 * half_angle / (n - 1);
  for (int i = 0; i < n; ++i)
    mesh.vertices(i, 0) = circle ? L / 2 - radius * std::cos(first + i * step) + options.x0
                                 : options.x0 + i * L / (n - 1);
  mesh.edges_from_file = true;
  mesh.edges.resize(n - 1, 2);
  for (int i = 0; i + 1 < n; ++i) mesh.edges.row(i) << i, i + 1;
  mesh.supports = {0, n - 1};
  return mesh;
}

}  // namespace voussoir
