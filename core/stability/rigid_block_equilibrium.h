#pragma once
// Does it stand? The rigid-block equilibrium LP (Livesley 1978; Whiting,
// Ochsendorf and Durand 2009; what compas_rbe computes), solved with COIN-OR
// CLP. Panozzo Sec. 6 cuts the blocks; this checks the cut assembly.
//
// Unknowns: at every corner k of every interface polygon a contact force in
// the interface frame (n from block a into b, t1 the downhill direction of the
// plane, t2 = n x t1): f_n >= 0 (no tension), f_t1, f_t2 free within the
// 4-sided friction pyramid |f_t1| <= mu f_n, |f_t2| <= mu f_n.
// Equations: for every free (non-support) block, 3 forces and 3 moments about
// its centroid of the contact forces (+F on b, -F on a) and its weight
// (mass x gravity along -z at the centroid) sum to zero.
// The LP's unknowns are the pyramid's 4 edges (1, +-mu, +-mu) with weights
// >= 0 at every corner (the pyramid is their cone), so it has only the
// equilibrium rows; the forces are reported in (f_n, f_t1, f_t2).
// Objective: minimise the sum of normal forces (the least total compression
// that carries the weights; any feasible point proves the assembly stands).
// Forces are scaled by the mean free-block weight and moments by the mean
// block size, so CLP's tolerances are relative. docs/stability.md.
//
// When the LP is infeasible, a relaxed LP with a slack (+/-) on every
// equation, minimising the total slack, names the blocks that cannot be held
// (and, being always feasible, confirms the verdict without a slow proof of
// infeasibility).
//
// precompute_rigid_blocks builds the frames and the equilibrium matrix once;
// solve_rigid_block_equilibrium and the margins (rigid_block_margins.h) solve
// LPs on it.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "core/scene_fields.h"

namespace voussoir {

struct RigidBlockOptions {
  // Coulomb friction coefficient mu of every interface (> 0).
  double friction = 0.7;
  // The friction pyramid: false, |f_t1| <= mu f_n and |f_t2| <= mu f_n
  // (contains Coulomb's cone |f_t| <= mu f_n, exact along t1 and t2); true,
  // |f_t1| + |f_t2| <= mu f_n (inside the cone, exact along t1 and t2 too).
  // The cone's verdict lies between the two: standing with the inscribed
  // pyramid proves it stands, failing with the default proves it fails.
  bool inscribed_pyramid = false;
  // Gravity (m/s^2): weight = mass x gravity along -z.
  double gravity = 9.81;
  // A block fails when its summed equation slack in the relaxed LP exceeds
  // this fraction of the mean free-block weight.
  double slack_tolerance = 1e-6;
  // Solve the relaxed LP when the assembly does not stand.
  bool find_failing_blocks = true;
};

// The precomputed system (geometry only; mu enters when an LP is built).
struct RigidBlockSystem {
  int num_blocks = 0;
  // Free block -> its equation group (rows 6 g .. 6 g + 5), -1 for supports.
  std::vector<int> equation_group;
  std::vector<int> free_blocks;
  // Per interface: frame columns n, t1, t2 and its first contact.
  std::vector<Eigen::Matrix3d> frames;
  std::vector<int> first_contact;  // #interfaces + 1 offsets
  std::vector<int> interface_a, interface_b;
  // #C by 3 contact points (interface polygon corners).
  Eigen::MatrixX3d contact_points;
  // Equilibrium matrix (6 #free by 3 #C) as triplets, columns 3 c + {n, t1, t2}.
  std::vector<int> rows, columns;
  std::vector<double> values;
  // 6 #free right-hand side (scaled weights).
  Eigen::VectorXd rhs;
  // Force unit (mean free-block weight) and length unit (mean block size).
  double force_scale = 1, length_scale = 1;
  std::vector<Eigen::Vector3d> centroids;
};

// Inputs:
//   assembly  blocks with masses and centroids, interfaces (checked with
//             check_block_assembly: throws InputError naming the element)
//   gravity   m/s^2
//   source    file name for error messages
RigidBlockSystem precompute_rigid_blocks(const BlockAssembly& assembly, double gravity = 9.81,
                                         const std::string& source = "blocks");

struct InterfaceForces {
  int a = -1, b = -1;
  // Columns n (a into b), t1, t2.
  Eigen::Matrix3d frame = Eigen::Matrix3d::Identity();
  // #corners by 3: f_n, f_t1, f_t2 at each polygon corner (force units).
  Eigen::MatrixX3d corner_forces;
  // The resultant force on b (world frame) and where its normal part acts
  // (the centre of pressure; the polygon's mean corner when f_n sums to 0).
  Eigen::Vector3d resultant = Eigen::Vector3d::Zero();
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
};

struct RigidBlockResult {
  bool stands = false;
  // "stands", "does not stand" (primal infeasible).
  std::string status;
  double friction = 0;
  int variables = 0, equations = 0, pyramid_edges = 0, iterations = 0;
  // Sum of normal forces (force units) when it stands.
  double total_normal_force = 0;
  // Largest |equation residual| of the solution over the force scale.
  double max_relative_residual = 0;
  // Per interface, when it stands.
  std::vector<InterfaceForces> interfaces;
  // Relaxed LP (when it does not stand): per block its summed slack over the
  // force scale (0 for supports) and the blocks above the tolerance.
  std::vector<double> block_slack;
  std::vector<int> failing_blocks;
  double total_slack = 0;
  double seconds = 0;
};

// Solves the LP (and the relaxed one when it does not stand). Throws
// InputError for mu <= 0, NumericalFailure when CLP stops without a verdict.
RigidBlockResult solve_rigid_block_equilibrium(const RigidBlockSystem& system,
                                               const RigidBlockOptions& options = {});

// precompute_rigid_blocks + solve_rigid_block_equilibrium.
RigidBlockResult rigid_block_equilibrium(const BlockAssembly& assembly, const RigidBlockOptions& options = {},
                                         const std::string& source = "blocks");

}  // namespace voussoir
