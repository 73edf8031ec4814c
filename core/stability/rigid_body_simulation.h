#pragma once
// Does it stand, by simulation: the blocks as rigid bodies in Bullet (double
// precision), support blocks static, gravity along -z, Coulomb friction mu,
// small fixed steps until every block has been still for a while or a time
// limit. A cross-check of the rigid-block LP (rigid_block_equilibrium.h) with
// dynamics, and the motion for `voussoir simulate`.
//
// Each block is the convex hull of its corners (btConvexHullShape, contact
// manifolds by polyhedral clipping), or, when it is far from convex, the
// compound of its exact convex pieces; its centre of mass at block.centroid and mass
// block.mass; the result says per block how far it is from convex.
// A static floor under the lowest block catches what falls. An optional
// point load (point_load.h, as the LP's load margin takes it) pushes one block
// at every step: Bullet's friction is Coulomb's, without the LP's associative
// self-stress, so it shows the collapse of Panozzo Fig. 13 at stone friction.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/scene_fields.h"
#include "core/stability/point_load.h"

namespace voussoir {

struct RigidBodySimulationOptions {
  double friction = 0.7;
  double gravity = 9.81;
  // Fixed step (s) and constraint-solver iterations per step.
  double time_step = 1.0 / 1000;
  int solver_iterations = 200;
  // Stop a step's solver iterations early once the sum of the squared
  // impulse changes of one iteration is below this fraction of the squared
  // impulse of the mean free block's weight over a step (Bullet's
  // m_leastSquaresResidualThreshold); 0: always solver_iterations. With
  // every impulse carried over (warmstarting_factor 1) a resting assembly
  // starts each step at its last solution and stops after a few iterations.
  double solver_residual_fraction = 0;
  // Stop after this many simulated seconds, or once every free block has
  // moved slower than settle_speed x thickness per second (angular speed
  // times block size included) for settle_seconds.
  double max_seconds = 3;
  double settle_speed = 0.01;
  double settle_seconds = 0.5;
  // A block "moved" when it travelled more than this fraction of the
  // thickness (assembly.thickness, or the thinnest free block's extent).
  double moved_fraction = 0.01;
  // The verdict: it falls when a block travelled more than this fraction of
  // the thickness. Coarser than moved_fraction because Bullet's contacts
  // settle: arches of 10-40 voussoirs that the LP shows standing sag by
  // 3-15 % of their thickness at the crown and then hold.
  double fall_fraction = 0.25;
  // Poses recorded per simulated second (plus the first and last).
  double frames_per_second = 30;
  // Collision margin as a fraction of the thickness.
  double margin_fraction = 0.002;
  // Contacts between blocks: true, Bullet's separating-axis test with
  // polyhedral clipping (a full face manifold every step); false, GJK with
  // multipoint_iterations perturbed queries (cheaper per pair, the manifold
  // builds up over steps).
  bool polyhedral_contacts = true;
  int multipoint_iterations = 3;
  // Let Bullet put islands to sleep once all their blocks have been slower
  // than the settle speed for settle_seconds (steps then skip them).
  bool sleeping = false;
  // Bullet's tolerances are absolute (contact breaking 0.02, split-impulse
  // threshold 0.04, tuned for bodies near a metre): the world is scaled so
  // the thickness is this many units, gravity with it (x' = s x, g' = s g:
  // the same motion in the same time, Coulomb friction is scale-free); 0:
  // the scene's units as they are.
  // Default: the thickness of the tests' arches and boxes (0.25-0.3 m).
  double world_thickness = 0.25;
  // Share of each contact's impulse carried into the next step. Bullet's
  // default 0.85 forgets 15 % per step, which the solver rebuilds: arches and
  // long stacks sag (docs/stability.md, sixth pass). 1 alone does not keep
  // the unloaded Teaser standing; split impulse for every depth does, with
  // either factor ("Split impulse for every depth").
  double warmstarting_factor = 0.85;
  // A block whose hull exceeds its volume by more than this fraction is
  // simulated as the compound of its exact convex pieces (3 tetrahedra under
  // every cap triangle, when the points follow the blocks field's
  // intrados/extrados layout): as one hull it would overlap its neighbours
  // (curved bricks: 1-230 % excess on the Panozzo Table 1 examples).
  double convex_tolerance = 1e-3;
  // Gravity and the point load grow linearly from 0 over this many seconds:
  // a quasi-static start, where the solver (warm-started from the last step)
  // follows a slowly growing load instead of catching every block's full
  // weight in the first steps. The settle test starts once it is over. 0:
  // full from the start.
  double load_ramp_seconds = 0;
  // Steps of start_time_step for the first start_seconds, then time_step
  // (the contacts' warm-start impulses rescaled by the ratio); 0: time_step
  // throughout.
  double start_time_step = 0, start_seconds = 0;
  // Contact caching (contact_cache.h): a pair's narrow phase runs again once
  // a point of one block moved by more than this fraction of the thickness
  // relative to the other since it last ran (half the margin: well below
  // Bullet's contact breaking threshold, 2 % of a block's size; 1e-3 was
  // measured); 0: every step.
  double contact_cache_fraction = 0;
  // Penetrations deeper than split_impulse_depth x thickness are pushed out
  // by split impulse (positions only), shallower ones by Baumgarte's
  // velocity bias erp x depth / step, which stays in the velocities as
  // motion; < 0: Bullet's 0.04 world units (16 % of world_thickness).
  // Default 0, every depth by split impulse: with Bullet's threshold the
  // bias pumped the unloaded Teaser, which the LP shows standing, until
  // blocks dropped out at about 1 s (docs/stability.md, "Split impulse for
  // every depth").
  double split_impulse_depth = 0;
  // Bullet's contact breaking threshold (a global, set for the run and
  // restored after) as a fraction of the thickness: contacts farther apart
  // are dropped, and every bounding box is widened by it, so it decides how
  // many pairs the broad phase hands on (12 a block on the 1,214-block vault
  // at Bullet's 0.02 world units, 8 % of world_thickness); <= 0: Bullet's.
  double contact_breaking_fraction = 0;
  // The floor under the lowest block: a slab twenty times the assembly's size
  // (pairs only with what comes near it), or Bullet's infinite plane, whose
  // bounding box pairs it with every block and every piece of a compound each
  // step: empty manifolds that cost 12 % of a step on the 1,214-block vault
  // and change the order of the solver's rows, which can decide between
  // standing and a collapse (docs/stability.md).
  bool floor_slab = true;
  double erp = 0.2, split_erp = 0.2;
  // Bullet's nonsmooth nonlinear conjugate gradient solver
  // (btNNCGConstraintSolver) instead of plain sequential impulses.
  bool conjugate_gradient = false;
  // Gauss-Seidel's over-relaxation (Bullet's m_sor), the rows in random order
  // (SOLVER_RANDMIZE_ORDER), friction rows after each contact's normal row
  // (SOLVER_INTERLEAVE_CONTACT_AND_FRICTION_CONSTRAINTS).
  double over_relaxation = 1;
  bool random_order = false, interleave_friction = false;
  // A point load on a free block from the first step on, times load_factor
  // (the factor `voussoir stand` reports multiplies the same force), to find
  // by runs the load that makes an assembly collapse (Panozzo Fig. 13).
  std::optional<PointLoad> load;
  double load_factor = 1;
  // Record the CPU time of each of Bullet's profile zones over the steps
  // (bullet_step_profile.h; RigidBodySimulationResult::step_profile).
  bool profile_steps = false;
};

struct RigidBodySimulationResult {
  // Frame times (s) and per frame #B by 3 centroid displacements and #B
  // rotations (about the block's rest centroid).
  std::vector<double> times;
  std::vector<Eigen::MatrixX3d> displacements;
  std::vector<std::vector<Eigen::Quaterniond>> rotations;
  // Per block: largest displacement (scene units), largest rotation
  // (radians), and (hull volume - block volume) / block volume.
  std::vector<double> max_displacement, max_rotation, hull_excess;
  double thickness = 0;
  // The largest of max_displacement.
  double largest_displacement = 0;
  int moved_blocks = 0;
  bool stands = false;   // no block moved more than fall_fraction x thickness
  bool settled = false;  // stopped because everything was still
  int steps = 0;
  // Contact points in the world's manifolds after the last step.
  int contact_points = 0;
  // With options.sleeping: free blocks asleep after the last step (Bullet
  // deactivated their island: settled), and the first time every free block
  // was asleep (-1: never).
  int sleeping_blocks = 0;
  double all_asleep_time = -1;
  // Blocks simulated as compounds of their convex pieces.
  int compound_blocks = 0;
  // Largest |sum of the pieces' volumes - block volume| / block volume over
  // those blocks (0 for an exact decomposition).
  double max_piece_volume_error = 0;
  // After the last step: overlapping pairs in the broadphase, manifolds;
  // narrow phases run and skipped (options.contact_cache_fraction) in all.
  int overlapping_pairs = 0, manifolds = 0;
  long long narrow_phase_runs = 0, narrow_phase_reuses = 0;
  // wall_seconds and cpu_seconds (this process) include setup_seconds
  // (checks, hulls, the world).
  double simulated_seconds = 0, wall_seconds = 0, setup_seconds = 0, cpu_seconds = 0;
  // With options.profile_steps: (Bullet zone, CPU seconds over all steps),
  // inclusive of the zones each calls.
  std::vector<std::pair<std::string, double>> step_profile;
};

// Inputs:
//   assembly  checked with check_block_assembly (InputError naming the element)
//   options   friction (> 0), steps, limits
//   source    file name for error messages
RigidBodySimulationResult simulate_rigid_blocks(const BlockAssembly& assembly,
                                                const RigidBodySimulationOptions& options = {},
                                                const std::string& source = "blocks");

}  // namespace voussoir
