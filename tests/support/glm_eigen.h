#pragma once
// A viewer's glm point as an Eigen one, to compare with the engine's geometry.

#include <Eigen/Dense>
#include <glm/vec3.hpp>

namespace voussoir::test_support {

inline Eigen::Vector3d to_eigen(const glm::vec3& p) { return {p.x, p.y, p.z}; }

}  // namespace voussoir::test_support
