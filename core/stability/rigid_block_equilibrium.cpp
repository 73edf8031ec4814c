#include "core/stability/rigid_block_equilibrium.h"

#include <chrono>
#include <cmath>

#include "core/option_error.h"
#include "core/stability/block_assembly_checks.h"
#include "core/stability/block_geometry.h"
#include "core/stability/rigid_block_lp.h"

namespace voussoir {
namespace {

// n from a into b, t1 downhill in the interface plane (so sliding under
// gravity is along a pyramid axis and mu is exact there), t2 = n x t1.
Eigen::Matrix3d interface_frame(const BlockAssembly& assembly, const BlockAssembly::Interface& interface) {
  const Eigen::Vector3d n = polygon_area_vector(assembly.points, interface.polygon).normalized();
  Eigen::Vector3d t1 = -Eigen::Vector3d::UnitZ() + n.z() * n;
  if (t1.norm() < 1e-6) {
    const Eigen::Vector3d edge = (assembly.points.row(interface.polygon[1]) - assembly.points.row(interface.polygon[0]))
                                     .transpose();
    t1 = edge - edge.dot(n) * n;
  }
  t1.normalize();
  Eigen::Matrix3d frame;
  frame << n, t1, n.cross(t1);
  return frame;
}

void check_friction(double mu) {
  if (!(mu > 0) || !std::isfinite(mu))
    throw OptionError("friction", "is " + std::to_string(mu) + ": blocks would have no grip",
                     "give a friction coefficient mu > 0 (0.7 is typical of stone on stone)");
}

std::vector<InterfaceForces> interface_forces(const RigidBlockSystem& system, const Eigen::VectorXd& x) {
  std::vector<InterfaceForces> forces(system.frames.size());
  for (size_t i = 0; i < forces.size(); ++i) {
    InterfaceForces& f = forces[i];
    f.a = system.interface_a[i];
    f.b = system.interface_b[i];
    f.frame = system.frames[i];
    const int first = system.first_contact[i], count = system.first_contact[i + 1] - first;
    f.corner_forces.resize(count, 3);
    double normal = 0;
    Eigen::Vector3d weighted = Eigen::Vector3d::Zero(), mean = Eigen::Vector3d::Zero();
    for (int k = 0; k < count; ++k) {
      const Eigen::Vector3d local = x.segment<3>(3 * (first + k)) * system.force_scale;
      const Eigen::Vector3d p = system.contact_points.row(first + k).transpose();
      f.corner_forces.row(k) = local.transpose();
      f.resultant += f.frame * local;
      normal += local(0);
      weighted += local(0) * p;
      mean += p / count;
    }
    f.point = normal > 1e-12 * system.force_scale ? Eigen::Vector3d(weighted / normal) : mean;
  }
  return forces;
}

// The relaxed LP: per block its summed slack, the blocks above tolerance.
RigidBlockLpSolution relaxed_lp(const RigidBlockSystem& system, const RigidBlockOptions& options,
                                RigidBlockResult& result) {
  RigidBlockLp lp;
  lp.objective = RigidBlockLp::Objective::Slack;
  lp.friction = options.friction;
  lp.inscribed_pyramid = options.inscribed_pyramid;
  const RigidBlockLpSolution relaxed = solve_rigid_block_lp(system, lp);
  if (relaxed.status != 0)
    throw NumericalFailure("rigid-block relaxed LP: CLP stopped with status " + std::to_string(relaxed.status) +
                           " after " + std::to_string(relaxed.iterations) + " iterations (it is always feasible)");
  result.iterations += relaxed.iterations;
  result.total_slack = relaxed.objective;
  result.block_slack.assign(system.num_blocks, 0.0);
  const int contact_columns = 3 * static_cast<int>(system.contact_points.rows());
  for (int b : system.free_blocks) {
    const int g = system.equation_group[b];
    double slack = 0;
    for (int r = 6 * g; r < 6 * g + 6; ++r) slack += relaxed.x(contact_columns + 2 * r) + relaxed.x(contact_columns + 2 * r + 1);
    result.block_slack[b] = slack;
    if (slack > options.slack_tolerance) result.failing_blocks.push_back(b);
  }
  return relaxed;
}

}  // namespace

RigidBlockSystem precompute_rigid_blocks(const BlockAssembly& assembly, double gravity, const std::string& source) {
  check_block_assembly(assembly, source);
  RigidBlockSystem system;
  system.num_blocks = static_cast<int>(assembly.blocks.size());
  system.equation_group.assign(system.num_blocks, -1);
  double weight_sum = 0, size_sum = 0;
  for (int b = 0; b < system.num_blocks; ++b) {
    const auto& block = assembly.blocks[b];
    system.centroids.push_back(block.centroid);
    const auto box = block_bounds(assembly, b);
    size_sum += block.volume > 0 ? std::cbrt(block.volume) : (box.col(1) - box.col(0)).maxCoeff();
    if (block.support) continue;
    system.equation_group[b] = static_cast<int>(system.free_blocks.size());
    system.free_blocks.push_back(b);
    weight_sum += block.mass * gravity;
  }
  system.force_scale = weight_sum / system.free_blocks.size();
  system.length_scale = size_sum / system.num_blocks;
  if (!(system.force_scale > 0) || !(system.length_scale > 0))
    throw InputError(source, "blocks", "the blocks have no weight or no size", "check masses, volumes and gravity");

  system.rhs = Eigen::VectorXd::Zero(6 * static_cast<Eigen::Index>(system.free_blocks.size()));
  for (int b : system.free_blocks)
    system.rhs(6 * system.equation_group[b] + 2) = assembly.blocks[b].mass * gravity / system.force_scale;

  int contacts = 0;
  for (const auto& interface : assembly.interfaces) contacts += static_cast<int>(interface.polygon.size());
  system.contact_points.resize(contacts, 3);
  int c = 0;
  for (const auto& interface : assembly.interfaces) {
    const Eigen::Matrix3d frame = interface_frame(assembly, interface);
    system.frames.push_back(frame);
    system.first_contact.push_back(c);
    system.interface_a.push_back(interface.a);
    system.interface_b.push_back(interface.b);
    for (int p : interface.polygon) {
      const Eigen::Vector3d point = assembly.points.row(p).transpose();
      system.contact_points.row(c) = point.transpose();
      // +F acts on b, -F on a.
      for (auto [block, sign] : {std::pair{interface.b, 1.0}, std::pair{interface.a, -1.0}}) {
        const int g = system.equation_group[block];
        if (g < 0) continue;
        const Eigen::Vector3d arm = (point - assembly.blocks[block].centroid) / system.length_scale;
        for (int j = 0; j < 3; ++j) {
          const Eigen::Vector3d d = sign * frame.col(j), m = arm.cross(d);
          for (int i = 0; i < 3; ++i) {
            for (auto [row, v] : {std::pair{6 * g + i, d(i)}, std::pair{6 * g + 3 + i, m(i)}})
              if (v != 0) {
                system.rows.push_back(row);
                system.columns.push_back(3 * c + j);
                system.values.push_back(v);
              }
          }
        }
      }
      ++c;
    }
  }
  system.first_contact.push_back(c);
  return system;
}

RigidBlockResult solve_rigid_block_equilibrium(const RigidBlockSystem& system, const RigidBlockOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  check_friction(options.friction);
  RigidBlockLp lp;
  lp.friction = options.friction;
  lp.inscribed_pyramid = options.inscribed_pyramid;
  lp.confirm_infeasible = false;
  RigidBlockLpSolution solution = solve_rigid_block_lp(system, lp);
  RigidBlockResult result;
  result.friction = options.friction;
  result.variables = 3 * static_cast<int>(system.contact_points.rows());
  result.equations = static_cast<int>(system.rhs.size());
  result.pyramid_edges = 4 * static_cast<int>(system.contact_points.rows());
  result.iterations = solution.iterations;
  if (solution.status == 1 || solution.status == 4) {
    // The relaxed LP (always feasible) settles the verdict and names the
    // failing blocks; only a relaxed optimum within tolerance, where the
    // barrier was wrong, needs the primal simplex from scratch.
    relaxed_lp(system, options, result);
    if (result.total_slack <= options.slack_tolerance) {
      lp.confirm_infeasible = true;
      solution = solve_rigid_block_lp(system, lp);
      result.iterations += solution.iterations;
      result.total_slack = 0;
      result.block_slack.clear();
      result.failing_blocks.clear();
    } else {
      solution.status = 1;
    }
    if (!options.find_failing_blocks) result.failing_blocks.clear();
  }
  if (solution.status == 0) {
    result.stands = true;
    result.status = "stands";
    result.total_normal_force = solution.objective * system.force_scale;
    result.max_relative_residual =
        result.equations > 0 ? rigid_block_residual(system, solution.x.head(result.variables)).maxCoeff() : 0.0;
    result.interfaces = interface_forces(system, solution.x);
  } else if (solution.status == 1) {
    result.status = "does not stand";
  } else {
    throw NumericalFailure("rigid-block LP: CLP stopped with status " + std::to_string(solution.status) + " after " +
                           std::to_string(solution.iterations) + " iterations, objective " +
                           std::to_string(solution.objective) + " (no verdict on " +
                           std::to_string(result.variables) + " unknowns, " + std::to_string(result.equations) +
                           " equations)");
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

RigidBlockResult rigid_block_equilibrium(const BlockAssembly& assembly, const RigidBlockOptions& options,
                                         const std::string& source) {
  return solve_rigid_block_equilibrium(precompute_rigid_blocks(assembly, options.gravity, source), options);
}

}  // namespace voussoir
