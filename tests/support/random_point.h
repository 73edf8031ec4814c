#pragma once
// A random point (x, y) with its two draws in a fixed order. `Vector2d(d(r), d(r))` leaves that order to the
// compiler (C++ does not sequence a call's arguments): GCC draws y first, clang x. The tests' random cases were
// written, and tests/data/lawson_flips_recorded.txt recorded, with GCC's order, so y is drawn first here.

#include <Eigen/Core>

namespace voussoir::test_support {

template <class DistributionX, class DistributionY, class Engine>
Eigen::Vector2d random_point(DistributionX& x, DistributionY& y, Engine& engine) {
  const double drawn_y = y(engine);
  const double drawn_x = x(engine);
  return {drawn_x, drawn_y};
}

template <class Distribution, class Engine>
Eigen::Vector2d random_point(Distribution& coordinate, Engine& engine) {
  return random_point(coordinate, coordinate, engine);
}

}  // namespace voussoir::test_support
