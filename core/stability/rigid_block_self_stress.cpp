#include "core/stability/rigid_block_self_stress.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/option_error.h"
#include "core/stability/rigid_block_lp.h"

namespace voussoir {

SelfStressResult rigid_block_self_stress(const RigidBlockSystem& system, const RigidBlockOptions& options,
                                         int through) {
  if (through < -1 || through >= system.num_blocks || (through >= 0 && system.equation_group[through] < 0))
    throw OptionError("self-stress block " + std::to_string(through), "is not a free block",
                      "give a free block, or -1 for a self-stress anywhere");
  // The equilibrium rows with no weight, and one more: sum f_n = 1.
  RigidBlockSystem unloaded = system;
  const int normalisation = static_cast<int>(system.rhs.size());
  unloaded.rhs = Eigen::VectorXd::Zero(normalisation + 1);
  unloaded.rhs(normalisation) = 1;
  // Interfaces between two supports carry nothing the rows see: left out.
  for (size_t i = 0; i < system.frames.size(); ++i) {
    const int a = system.interface_a[i], b = system.interface_b[i];
    if (through >= 0 ? a != through && b != through : system.equation_group[a] < 0 && system.equation_group[b] < 0)
      continue;
    for (int c = system.first_contact[i]; c < system.first_contact[i + 1]; ++c) {
      unloaded.rows.push_back(normalisation);
      unloaded.columns.push_back(3 * c);
      unloaded.values.push_back(1.0);
    }
  }
  RigidBlockLp lp;
  lp.objective = RigidBlockLp::Objective::Feasibility;
  // A vertex: the self-stress on the fewest contacts the simplex finds.
  lp.method = RigidBlockLp::Method::BarrierCrossover;
  lp.friction = options.friction;
  lp.inscribed_pyramid = options.inscribed_pyramid;
  const RigidBlockLpSolution solution = solve_rigid_block_lp(unloaded, lp);
  SelfStressResult result;
  result.iterations = solution.iterations;
  if (solution.status == 1) return result;
  if (solution.status != 0)
    throw NumericalFailure("self-stress LP: CLP stopped with status " + std::to_string(solution.status) + " after " +
                           std::to_string(solution.iterations) + " iterations");
  result.exists = true;
  // Sum f_n = 1 (a mean block weight): 1e-9 of it is round-off; the ratio
  // is taken where f_n is well above CLP's tolerance (1e-7).
  blocks_carrying_force(system, solution.x, 1e-9, result.blocks, result.supports);
  for (Eigen::Index c = 0; c < system.contact_points.rows(); ++c) {
    const Eigen::Vector3d f = solution.x.segment<3>(3 * c);
    if (f(0) > 1e-5) result.largest_friction_ratio = std::max(result.largest_friction_ratio, f.tail<2>().norm() / f(0));
  }
  return result;
}

}  // namespace voussoir
