#include "core/stability/rigid_block_margins.h"

#include <cmath>

#include "core/input_error.h"
#include "core/stability/rigid_block_lp.h"

namespace voussoir {
namespace {

bool stands_with(const RigidBlockSystem& system, double mu) {
  RigidBlockLp lp;
  lp.friction = mu;
  const RigidBlockLpSolution solution = solve_rigid_block_lp(system, lp);
  if (solution.status > 1)
    throw NumericalFailure("rigid-block LP at mu = " + std::to_string(mu) + ": CLP stopped with status " +
                           std::to_string(solution.status) + " after " + std::to_string(solution.iterations) +
                           " iterations");
  return solution.status == 0;
}

}  // namespace

LoadMarginResult load_margin(const RigidBlockSystem& system, const PointLoad& load, const RigidBlockOptions& options,
                             double cap) {
  const std::string element = "load block " + std::to_string(load.block);
  if (load.block < 0 || load.block >= system.num_blocks)
    throw InputError("options", element, "is not a block (there are " + std::to_string(system.num_blocks) + ")",
                     "give a block index from 0 to " + std::to_string(system.num_blocks - 1));
  const int g = system.equation_group[load.block];
  if (g < 0)
    throw InputError("options", element, "is a support: supports are held fixed, a load there has no effect",
                     "load a free block");
  const double size = load.force.norm();
  if (!(size > 0) || !std::isfinite(size))
    throw InputError("options", "load", "is zero or not finite", "give a force vector FX,FY,FZ with a length > 0");
  if (!(options.friction > 0))
    throw InputError("options", "friction", "must be > 0", "give a friction coefficient mu > 0");

  RigidBlockLp lp;
  lp.objective = RigidBlockLp::Objective::LoadFactor;
  lp.friction = options.friction;
  const Eigen::Vector3d point = load.at_centroid ? system.centroids[load.block] : load.point;
  const Eigen::Vector3d force = load.force / system.force_scale;
  const Eigen::Vector3d moment = ((point - system.centroids[load.block]) / system.length_scale).cross(force);
  lp.load_column = Eigen::VectorXd::Zero(system.rhs.size());
  lp.load_column.segment<3>(6 * g) = force;
  lp.load_column.segment<3>(6 * g + 3) = moment;
  lp.load_cap = cap * system.force_scale / size;
  const RigidBlockLpSolution solution = solve_rigid_block_lp(system, lp);
  LoadMarginResult result;
  result.iterations = solution.iterations;
  if (solution.status == 1) {
    result.status = "does not stand";
    return result;
  }
  if (solution.status != 0)
    throw NumericalFailure("load-margin LP: CLP stopped with status " + std::to_string(solution.status) + " after " +
                           std::to_string(solution.iterations) + " iterations");
  result.factor = solution.x(solution.columns - 1);
  result.status = result.factor >= (1 - 1e-9) * lp.load_cap ? "unbounded" : "bounded";
  return result;
}

FrictionMarginResult smallest_friction(const RigidBlockSystem& system, const RigidBlockOptions&,
                                       const FrictionMarginOptions& margin) {
  if (!(margin.largest > 0) || !(margin.tolerance > 0))
    throw InputError("options", "friction margin", "needs largest > 0 and tolerance > 0", "give positive values");
  FrictionMarginResult result;
  result.lp_solves = 1;
  if (!stands_with(system, margin.largest)) {
    result.failing_friction = margin.largest;
    return result;
  }
  result.stands = true;
  double lo = 0, hi = margin.largest;
  ++result.lp_solves;
  if (stands_with(system, 0.0)) hi = 0;
  while (hi - lo > margin.tolerance) {
    const double mid = (lo + hi) / 2;
    ++result.lp_solves;
    (stands_with(system, mid) ? hi : lo) = mid;
  }
  result.friction = hi;
  result.failing_friction = lo;
  return result;
}

}  // namespace voussoir
