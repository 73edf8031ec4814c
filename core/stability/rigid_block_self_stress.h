#pragma once
// Does the rigid-block LP (rigid_block_equilibrium.h) admit a self-stress:
// contact forces, not all zero, no tension, inside the friction pyramids,
// that hold every free block with no load at all (A f = 0)? Then any
// multiple of it can be added to any state, and friction grows with it, so a
// block on its path can be clamped against loads of any size: the load
// factor (rigid_block_margins.h) comes out unbounded. Between fixed supports
// a straight strut through the blocks is one (flat_lintel); a semicircular
// arch has none. Livesley 1978 (the LP); that such states exist only through
// the associative reading of friction is Drucker 1954 and Gilbert, Casapulla
// and Ahmed 2006: loosely laid blocks carry no prestress.
//
// One LP: A f = 0 with the normal forces summing to one mean free-block
// weight (f >= 0 in the pyramids); feasible iff a self-stress exists. With a
// block given, only the normal forces on that block's interfaces are summed:
// feasible iff a self-stress clamps that block.

#include <vector>

#include "core/stability/rigid_block_equilibrium.h"

namespace voussoir {

struct SelfStressResult {
  bool exists = false;
  // When it exists: the free blocks and supports whose interfaces carry the
  // self-stress found (a vertex of the LP, so a small one), and its largest
  // |f_t| / f_n over the contacts carrying more than 1e-5 of it.
  std::vector<int> blocks, supports;
  double largest_friction_ratio = 0;
  int iterations = 0;
};

// Inputs:
//   system   precompute_rigid_blocks
//   options  friction, pyramid
//   through  a free block the self-stress must press on, or -1 for any
// Throws OptionError when `through` is not a free block, NumericalFailure
// when CLP stops without a verdict.
SelfStressResult rigid_block_self_stress(const RigidBlockSystem& system, const RigidBlockOptions& options = {},
                                         int through = -1);

}  // namespace voussoir
