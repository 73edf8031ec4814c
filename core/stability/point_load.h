#pragma once
// A point load on one free block of a BlockAssembly: the load whose largest
// factor the rigid-block LP seeks (rigid_block_margins.h, load_margin) and
// the force the simulation applies at every step (rigid_body_simulation.h),
// so `voussoir stand` and `voussoir simulate` take it in the same terms.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace voussoir {

// A force (N) on one free block, at its centroid or at a given point.
struct PointLoad {
  int block = -1;
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  bool at_centroid = true;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
};

// Throws OptionError when the block is out of range or a support, or the
// force is zero or not finite.
// Inputs:
//   load      the load
//   supports  #B flags: block b is a support (held fixed)
void check_point_load(const PointLoad& load, const std::vector<bool>& supports);

}  // namespace voussoir
