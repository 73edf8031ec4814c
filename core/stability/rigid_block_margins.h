#pragma once
// Margins of the rigid-block equilibrium (rigid_block_equilibrium.h):
// (a) how many times a given point load it carries before no admissible
//     contact forces exist: one LP maximising the load factor lambda;
// (b) the least friction coefficient with which it stands: bisection on mu
//     (standing is monotone in mu: the pyramid only grows), each step the
//     relaxed LP (always feasible; it stands when the total slack is within
//     options.slack_tolerance). Steps whose verdict is already implied (mu at
//     or above the largest |f_t| / f_n of forces found standing; at or below
//     the largest mu that a failing probe's dual still proves infeasible (a
//     Farkas certificate whose pyramid-edge rows stay satisfied); or the
//     known verdict at options.friction) take no LP, so the result is the
//     bisection's, with fewer LPs; probes close to an earlier one can
//     warm-start the primal simplex from its basis.
//     mu enters the LP multiplied by the tangential unknowns (or the edge
//     weights), so the least mu is not one LP.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/stability/point_load.h"
#include "core/stability/rigid_block_equilibrium.h"

namespace voussoir {

struct LoadMarginResult {
  // "bounded": lambda is the largest factor; "unbounded": the assembly
  // carries the load alone, without its weight, so any multiple is carried
  // (reported as the cap, e.g. pushing a block down on its support, or a
  // block clamped on a straight strut between supports); "above cap": lambda
  // reached the cap but the load alone is not carried, so the factor is
  // finite and above it; "does not stand": infeasible even unloaded
  // (lambda = 0).
  std::string status;
  double factor = 0;
  int iterations = 0;
  // "unbounded": the least-compression forces that carry the load without
  // weight (the ray along which lambda grows): the free blocks and supports
  // on that load path, the load block first; the rest carry nothing.
  std::vector<int> path_blocks, path_supports;
};

// Inputs:
//   system   precompute_rigid_blocks
//   load     the load direction and size (lambda multiplies it)
//   options  friction, gravity
//   cap      lambda's cap as a multiple of the mean block weight over |force|
// Unbounded is decided exactly: lambda's LP is unbounded iff the load alone
// is carried (contact forces f in the pyramids that balance P by themselves,
// its recession direction), so a factor
// at the cap is confirmed by that LP and its load path is reported.
// Throws InputError when the block is out of range or a support, or the
// force is zero.
LoadMarginResult load_margin(const RigidBlockSystem& system, const PointLoad& load,
                             const RigidBlockOptions& options = {}, double cap = 1e6);

struct FrictionMarginOptions {
  // Bisection on [0, largest] until the bracket is shorter than tolerance.
  double largest = 10;
  double tolerance = 1e-4;
  // A probe within this fraction of mu of an earlier one warm-starts the
  // primal simplex from its basis; 0: every probe by the barrier from
  // scratch. Off by default: the primal simplex from the barrier's basis is
  // slower than the barrier from scratch even across a small step, and only a
  // chain of warm starts is fast, which still needs its first cold solve
  // (figures: docs/stability.md, "Margins").
  double warm_start_fraction = 0;
  // A failing probe's dual (a certificate of infeasibility) also fails
  // every mu up to the largest it still certifies, so those probes take no
  // LP; false: each failing probe implies only the mu below it.
  bool certificates = true;
  // A verdict already known (e.g. the equilibrium LP at options.friction):
  // it stands (or not) with mu = known_friction; 0 when none is known.
  double known_friction = 0;
  bool known_stands = false;
};

struct FrictionMarginResult {
  // False when it does not stand even with mu = largest.
  bool stands = false;
  // The least mu known to stand (within tolerance above the true one), and
  // the largest known not to (0 when it stands without friction).
  double friction = 0, failing_friction = 0;
  int lp_solves = 0;
  // Per LP solved: mu, verdict, simplex or barrier iterations, seconds, and
  // whether it started from the previous probe's basis.
  struct Probe {
    double friction = 0;
    bool stands = false, warm = false;
    int iterations = 0;
    double seconds = 0;
  };
  std::vector<Probe> probes;
};

FrictionMarginResult smallest_friction(const RigidBlockSystem& system, const RigidBlockOptions& options = {},
                                       const FrictionMarginOptions& margin = {});

}  // namespace voussoir
