#include "core/stability/rigid_body_simulation.h"

#include <btBulletDynamicsCommon.h>
#include <BulletDynamics/ConstraintSolver/btNNCGConstraintSolver.h>
#include <LinearMath/btConvexHullComputer.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <ctime>
#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <utility>

#include "core/option_error.h"
#include "core/stability/block_assembly_checks.h"
#include "core/stability/block_geometry.h"
#include "core/stability/bullet_step_profile.h"
#include "core/stability/contact_cache.h"

namespace voussoir {
namespace {

// The corners of a block relative to its centroid.
std::vector<Eigen::Vector3d> block_corners(const BlockAssembly& assembly, int b) {
  std::set<int> ids;
  for (const auto& face : assembly.blocks[b].faces) ids.insert(face.begin(), face.end());
  std::vector<Eigen::Vector3d> corners;
  for (int p : ids) corners.push_back(assembly.points.row(p).transpose() - assembly.blocks[b].centroid);
  return corners;
}

// (hull volume - polyhedron volume) / polyhedron volume.
double hull_excess(const BlockAssembly& assembly, int b, const std::vector<Eigen::Vector3d>& corners) {
  double volume;
  Eigen::Vector3d centroid;
  polyhedron_volume_centroid(assembly.points, assembly.blocks[b].faces, volume, centroid);
  btConvexHullComputer hull;
  hull.compute(corners[0].data(), sizeof(Eigen::Vector3d), static_cast<int>(corners.size()), 0, 0);
  double hull_volume = 0;
  for (int f = 0; f < hull.faces.size(); ++f) {
    const btConvexHullComputer::Edge* first = &hull.edges[hull.faces[f]];
    const btVector3& p0 = hull.vertices[first->getSourceVertex()];
    for (const btConvexHullComputer::Edge* e = first->getNextEdgeOfFace(); e->getTargetVertex() != first->getSourceVertex();
         e = e->getNextEdgeOfFace()) {
      const btVector3& p1 = hull.vertices[e->getSourceVertex()];
      const btVector3& p2 = hull.vertices[e->getTargetVertex()];
      hull_volume += p0.dot(p1.cross(p2)) / 6.0;
    }
  }
  return volume > 0 ? (hull_volume - volume) / volume : 0.0;
}

// A block's convex pieces (corners relative to its centroid), exactly: the
// prism under every extrados cap triangle (points v and #V + v of the blocks
// field, core/blocks/extrude_blocks.h) cut into 3 tetrahedra along the
// diagonals the block's side faces use (intrados point of the lower index to
// extrados point of the higher), so neighbours' pieces meet on their shared
// triangles and never overlap (one hull per prism would: side faces twist by
// up to half the thickness). Empty when the block does not follow that layout
// (e.g. generated assemblies).
std::vector<std::vector<Eigen::Vector3d>> cap_tetrahedra(const BlockAssembly& assembly, int b) {
  const int half = static_cast<int>(assembly.points.rows() / 2);
  const auto& faces = assembly.blocks[b].faces;
  auto on = [&](const std::vector<int>& face, bool extrados) {
    return std::all_of(face.begin(), face.end(), [&](int p) { return (p >= half) == extrados; });
  };
  std::set<std::vector<int>> intrados;
  for (const auto& face : faces)
    if (on(face, false)) intrados.insert(std::vector<int>(face.rbegin(), face.rend()));
  std::vector<std::vector<Eigen::Vector3d>> pieces;
  auto point = [&](int p) -> Eigen::Vector3d { return assembly.points.row(p).transpose() - assembly.blocks[b].centroid; };
  for (const auto& face : faces) {
    if (!on(face, true)) continue;
    std::vector<int> twin(face);
    for (int& p : twin) p -= half;
    // The intrados twin is the same polygon reversed: any rotation of it.
    bool found = false;
    for (size_t r = 0; r < twin.size() && !found; ++r) {
      std::rotate(twin.begin(), twin.begin() + 1, twin.end());
      found = intrados.count(twin) > 0;
    }
    if (!found) return {};
    // A planar polygon cap: any fan (its twin is planar too).
    for (size_t k = 1; k + 1 < twin.size(); ++k) {
      std::array<int, 3> v = {twin[0], twin[k], twin[k + 1]};
      std::sort(v.begin(), v.end());
      const int a = v[0], c = v[2], bb = v[1];
      for (const std::array<int, 4>& tet : {std::array<int, 4>{a, bb, c, c + half},
                                            std::array<int, 4>{a, bb, bb + half, c + half},
                                            std::array<int, 4>{a, a + half, bb + half, c + half}})
        pieces.push_back({point(tet[0]), point(tet[1]), point(tet[2]), point(tet[3])});
    }
  }
  return pieces;
}

// The hull of points (scaled), shrunk by the margin so that hull + margin is
// the solid and neighbours start touching, not overlapping.
std::unique_ptr<btConvexHullShape> shrunk_hull(std::vector<Eigen::Vector3d> points, double scale, double margin) {
  for (Eigen::Vector3d& point : points) point *= scale;
  btConvexHullComputer shrunk;
  shrunk.compute(points[0].data(), sizeof(Eigen::Vector3d), static_cast<int>(points.size()), margin, 0.5);
  auto shape = std::make_unique<btConvexHullShape>();
  for (int k = 0; k < shrunk.vertices.size(); ++k) shape->addPoint(shrunk.vertices[k], false);
  shape->recalcLocalAabb();
  shape->setMargin(margin);
  shape->initializePolyhedralFeatures();
  return shape;
}

double assembly_thickness(const BlockAssembly& assembly) {
  if (assembly.thickness > 0) return assembly.thickness;
  double thinnest = std::numeric_limits<double>::infinity();
  for (int b = 0; b < static_cast<int>(assembly.blocks.size()); ++b)
    if (!assembly.blocks[b].support) {
      const auto box = block_bounds(assembly, b);
      thinnest = std::min(thinnest, (box.col(1) - box.col(0)).minCoeff());
    }
  return thinnest;
}

// The Bullet world and the bodies it owns.
struct World {
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  std::unique_ptr<ContactCache> cache;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver;
  std::unique_ptr<btDiscreteDynamicsWorld> dynamics;
  btDiscreteDynamicsWorld& world;
  std::vector<std::unique_ptr<btCollisionShape>> shapes, parts;
  std::vector<std::unique_ptr<btDefaultMotionState>> states;
  std::vector<std::unique_ptr<btRigidBody>> bodies;
  bool sleeping = false;
  // cache_tolerance: world units, 0 for no contact cache.
  World(bool conjugate_gradient, double cache_tolerance)
      : cache(cache_tolerance > 0 ? std::make_unique<ContactCache>(dispatcher, configuration, cache_tolerance) : nullptr),
        solver(conjugate_gradient ? new btNNCGConstraintSolver : new btSequentialImpulseConstraintSolver),
        dynamics(std::make_unique<btDiscreteDynamicsWorld>(&dispatcher, &broadphase, solver.get(), &configuration)),
        world(*dynamics) {}
  ~World() {
    for (auto& body : bodies) world.removeRigidBody(body.get());
  }
  btRigidBody* add(std::unique_ptr<btCollisionShape> shape, const btTransform& pose, double mass, double friction) {
    btVector3 inertia(0, 0, 0);
    if (mass > 0) shape->calculateLocalInertia(mass, inertia);
    states.push_back(std::make_unique<btDefaultMotionState>(pose));
    btRigidBody::btRigidBodyConstructionInfo info(mass, states.back().get(), shape.get(), inertia);
    // Bullet multiplies the two bodies' coefficients.
    info.m_friction = std::sqrt(friction);
    info.m_restitution = 0;
    bodies.push_back(std::make_unique<btRigidBody>(info));
    if (!sleeping) bodies.back()->setActivationState(DISABLE_DEACTIVATION);
    world.addRigidBody(bodies.back().get());
    shapes.push_back(std::move(shape));
    return bodies.back().get();
  }
};

// unit: scene units per world unit.
void record_frame(const std::vector<btRigidBody*>& bodies, const BlockAssembly& assembly, double time, double unit,
                  RigidBodySimulationResult& result) {
  const int count = static_cast<int>(bodies.size());
  Eigen::MatrixX3d displacement(count, 3);
  std::vector<Eigen::Quaterniond> rotation(count);
  for (int b = 0; b < count; ++b) {
    const btTransform& pose = bodies[b]->getWorldTransform();
    const btVector3& o = pose.getOrigin();
    const btQuaternion q = pose.getRotation();
    displacement.row(b) = unit * Eigen::RowVector3d(o.x(), o.y(), o.z()) - assembly.blocks[b].centroid.transpose();
    rotation[b] = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized();
  }
  result.times.push_back(time);
  result.displacements.push_back(std::move(displacement));
  result.rotations.push_back(std::move(rotation));
}

// A block's collision shape: its hull, or the compound of its exact convex
// pieces when the hull exceeds it by more than options.convex_tolerance.
std::unique_ptr<btCollisionShape> block_shape(const BlockAssembly& assembly, int b, const RigidBodySimulationOptions& options,
                                              double scale, double margin, World& world,
                                              RigidBodySimulationResult& result) {
  const std::vector<Eigen::Vector3d> corners = block_corners(assembly, b);
  result.hull_excess.push_back(hull_excess(assembly, b, corners));
  // A block far from convex would overlap its neighbours as one hull.
  std::vector<std::vector<Eigen::Vector3d>> pieces;
  if (result.hull_excess.back() > options.convex_tolerance) pieces = cap_tetrahedra(assembly, b);
  if (pieces.size() <= 1) return shrunk_hull(corners, scale, margin);
  auto compound = std::make_unique<btCompoundShape>(true, static_cast<int>(pieces.size()));
  btTransform identity;
  identity.setIdentity();
  double volume = 0;
  for (auto& piece : pieces) {
    volume += std::abs((piece[1] - piece[0]).cross(piece[2] - piece[0]).dot(piece[3] - piece[0])) / 6;
    world.parts.push_back(shrunk_hull(std::move(piece), scale, margin));
    compound->addChildShape(identity, world.parts.back().get());
  }
  ++result.compound_blocks;
  const double block_volume = assembly.blocks[b].volume;
  if (block_volume > 0)
    result.max_piece_volume_error = std::max(result.max_piece_volume_error, std::abs(volume - block_volume) / block_volume);
  return compound;
}

// The world's settings from the options (header: scale, friction, solver);
// weight_impulse: the mean free block's weight times a step, thickness:
// world units.
void configure_world(World& world, const RigidBodySimulationOptions& options, double scale, double weight_impulse,
                     double thickness) {
  world.sleeping = options.sleeping;
  if (!options.polyhedral_contacts)
    world.configuration.setConvexConvexMultipointIterations(options.multipoint_iterations,
                                                            options.multipoint_iterations);
  world.world.setGravity(btVector3(0, 0, -options.gravity * scale));
  btContactSolverInfo& solver = world.world.getSolverInfo();
  solver.m_numIterations = options.solver_iterations;
  solver.m_splitImpulse = true;
  if (options.split_impulse_depth >= 0)
    solver.m_splitImpulsePenetrationThreshold = -options.split_impulse_depth * thickness;
  solver.m_erp = options.erp;
  solver.m_sor = options.over_relaxation;
  if (options.random_order) solver.m_solverMode |= SOLVER_RANDMIZE_ORDER;
  if (options.interleave_friction) solver.m_solverMode |= SOLVER_INTERLEAVE_CONTACT_AND_FRICTION_CONSTRAINTS;
  solver.m_erp2 = options.split_erp;
  solver.m_warmstartingFactor = options.warmstarting_factor;
  solver.m_leastSquaresResidualThreshold = options.solver_residual_fraction * weight_impulse * weight_impulse;
  // Two cached friction directions per contact: with one, stacks and
  // arches creep at joints that the LP shows hold.
  solver.m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS | SOLVER_ENABLE_FRICTION_DIRECTION_CACHING;
  world.world.getDispatchInfo().m_enableSatConvex = options.polyhedral_contacts;
  // Bullet's sleeping time is a global; islands sleep after settle_seconds.
  if (options.sleeping) gDeactivationTime = options.settle_seconds;
}

// Every block as a body (supports static) and a static floor under the
// lowest; returns the blocks' bodies in block order.
std::vector<btRigidBody*> add_bodies(const BlockAssembly& assembly, const RigidBodySimulationOptions& options,
                                     double scale, double margin, World& world, RigidBodySimulationResult& result) {
  std::vector<btRigidBody*> bodies;
  double lowest = std::numeric_limits<double>::infinity();
  for (int b = 0; b < static_cast<int>(assembly.blocks.size()); ++b) {
    const auto& block = assembly.blocks[b];
    btTransform pose;
    pose.setIdentity();
    pose.setOrigin(scale * btVector3(block.centroid.x(), block.centroid.y(), block.centroid.z()));
    bodies.push_back(world.add(block_shape(assembly, b, options, scale, margin, world, result), pose,
                               block.support ? 0.0 : block.mass, options.friction));
    lowest = std::min(lowest, scale * block_bounds(assembly, b)(2, 0));
  }
  btTransform floor_pose;
  floor_pose.setIdentity();
  if (!options.floor_slab) {
    world.add(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), lowest - margin), floor_pose, 0.0,
              options.friction);
    return bodies;
  }
  // A slab twenty times the assembly's size (half-extents ten times; header).
  const Eigen::RowVector3d low = scale * assembly.points.colwise().minCoeff(),
                           high = scale * assembly.points.colwise().maxCoeff();
  const Eigen::RowVector3d center = (low + high) / 2, half = 10 * (high - low).cwiseMax(margin);
  floor_pose.setOrigin(btVector3(center.x(), center.y(), lowest - margin - half.z()));
  auto floor = std::make_unique<btBoxShape>(btVector3(half.x(), half.y(), half.z()));
  floor->setMargin(margin);
  floor->initializePolyhedralFeatures();
  world.add(std::move(floor), floor_pose, 0.0, options.friction);
  return bodies;
}

// The point load for the next step (Bullet clears forces after each step):
// F' = s F in the world scaled by s (x' = s x at the same masses and times),
// at the load point carried with the block.
void apply_load(const BlockAssembly& assembly, const RigidBodySimulationOptions& options, double scale, double ramp,
                btRigidBody& body) {
  const PointLoad& load = *options.load;
  const Eigen::Vector3d force = ramp * options.load_factor * scale * load.force;
  const btVector3 f(force.x(), force.y(), force.z());
  if (load.at_centroid) {
    body.applyCentralForce(f);
    return;
  }
  const Eigen::Vector3d arm = scale * (load.point - assembly.blocks[load.block].centroid);
  body.applyForce(f, body.getWorldTransform().getBasis() * btVector3(arm.x(), arm.y(), arm.z()));
}

// A number as a message shows it (-0.1, 1e-09).
std::string shown(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// A number option outside [low, high] (each end open or closed), named with
// its accepted range: an OptionError.
struct NumberRange {
  double low, high;
  bool low_open = false, high_open = false;
  bool holds(double value) const {
    return std::isfinite(value) && (low_open ? value > low : value >= low) && (high_open ? value < high : value <= high);
  }
  std::string text() const {
    if (std::isinf(high)) return std::string(low_open ? "> " : ">= ") + shown(low);
    return std::string(low_open ? "(" : "[") + shown(low) + ", " + shown(high) + (high_open ? ")" : "]");
  }
};
constexpr double kUnbounded = std::numeric_limits<double>::infinity();

void check_number(const std::string& name, double value, const NumberRange& range, const std::string& fix = "") {
  if (range.holds(value)) return;
  if (std::isinf(range.low)) throw OptionError(name, "is " + shown(value) + ", not finite", "give a finite number");
  throw OptionError(name, "is " + shown(value) + ", outside its range " + range.text(),
                    fix.empty() ? "give a finite number in " + range.text() : fix);
}

void check_whole(const std::string& name, int value, int low, int high) {
  if (value >= low && value <= high) return;
  throw OptionError(name, "is " + std::to_string(value) + ", outside its range [" + std::to_string(low) + ", " +
                              std::to_string(high) + "]",
                    "give a whole number from " + std::to_string(low) + " to " + std::to_string(high));
}

// Steps at most: --seconds / --time-step beyond this is a step given in the
// wrong unit (1e-9 s: 3e9 steps, years on an assembly of a few hundred
// blocks) and a time that would stop advancing once the step falls below
// its round-off.
constexpr double kMaxSteps = 1e7;

// Every option, named (the command line's name where it has one) with its
// range, before any work; the scene's blocks are checked by check_block_assembly.
void check_options(const BlockAssembly& assembly, const RigidBodySimulationOptions& options) {
  if (!(options.friction > 0) || !std::isfinite(options.friction))
    throw OptionError("friction", "is " + std::to_string(options.friction) + ": blocks would have no grip",
                      "give a friction coefficient mu > 0");
  const NumberRange positive{0, kUnbounded, true}, non_negative{0, kUnbounded}, unit{0, 1};
  check_number("seconds", options.max_seconds, positive, "give --seconds, the longest simulated time, > 0");
  check_number("time step", options.time_step, {0, options.max_seconds, true},
               "give --time-step in (0, --seconds]: a step no longer than the time simulated");
  if (options.max_seconds / options.time_step > kMaxSteps)
    throw OptionError("time step",
                      "is " + shown(options.time_step) + " s: --seconds " + shown(options.max_seconds) + " would take " +
                          shown(options.max_seconds / options.time_step) + " steps, more than 1e7",
                      "give --time-step >= --seconds / 1e7 (the default 0.001 s)");
  check_number("start_time_step", options.start_time_step, {0, options.max_seconds});
  if (options.start_time_step > 0 && options.start_seconds / options.start_time_step > kMaxSteps)
    throw OptionError("start_time_step", "makes more than 1e7 steps of start_seconds",
                      "give start_time_step >= start_seconds / 1e7");
  const NumberRange finite{-kUnbounded, kUnbounded, true, true};
  const std::pair<const char*, std::pair<double, NumberRange>> numbers[] = {
      {"start_seconds", {options.start_seconds, non_negative}},
      {"load_ramp_seconds", {options.load_ramp_seconds, non_negative}},
      {"gravity", {options.gravity, non_negative}},
      {"solver_residual_fraction", {options.solver_residual_fraction, non_negative}},
      {"settle_speed", {options.settle_speed, non_negative}},
      {"settle_seconds", {options.settle_seconds, non_negative}},
      {"moved_fraction", {options.moved_fraction, non_negative}},
      {"fall_fraction", {options.fall_fraction, non_negative}},
      {"frames_per_second", {options.frames_per_second, {0, 1000, true}}},
      {"margin_fraction", {options.margin_fraction, non_negative}},
      {"world_thickness", {options.world_thickness, non_negative}},
      {"warmstarting_factor", {options.warmstarting_factor, unit}},
      {"convex_tolerance", {options.convex_tolerance, non_negative}},
      {"contact_cache_fraction", {options.contact_cache_fraction, non_negative}},
      {"split_impulse_depth", {options.split_impulse_depth, finite}},  // < 0: Bullet's own
      {"contact_breaking_fraction", {options.contact_breaking_fraction, finite}},  // <= 0: Bullet's own
      {"erp", {options.erp, unit}},
      {"split_erp", {options.split_erp, unit}},
      {"over_relaxation", {options.over_relaxation, {0, 2, true, true}}},
  };
  for (const auto& [name, number] : numbers) check_number(name, number.first, number.second);
  check_whole("solver_iterations", options.solver_iterations, 1, 100000);
  check_whole("multipoint_iterations", options.multipoint_iterations, 0, 1000);
  if (options.load) {
    std::vector<bool> supports(assembly.blocks.size());
    for (size_t b = 0; b < supports.size(); ++b) supports[b] = assembly.blocks[b].support;
    check_point_load(*options.load, supports);
    if (!(options.load_factor >= 0) || !std::isfinite(options.load_factor))
      throw OptionError("load factor", "is " + std::to_string(options.load_factor), "give a finite factor >= 0");
  }
}

// After a step: the largest displacement and rotation so far per free block;
// whether every free block is slower than speed_limit, and how many sleep.
bool track_motion(const BlockAssembly& assembly, const std::vector<btRigidBody*>& bodies, const std::vector<double>& sizes,
                  double scale, double speed_limit, double time, double time_step,
                  RigidBodySimulationResult& result) {
  bool still = true;
  result.sleeping_blocks = 0;
  for (int b = 0; b < static_cast<int>(bodies.size()); ++b) {
    if (assembly.blocks[b].support) continue;
    const btTransform& pose = bodies[b]->getWorldTransform();
    const btVector3& o = pose.getOrigin();
    const Eigen::Vector3d moved = Eigen::Vector3d(o.x(), o.y(), o.z()) / scale - assembly.blocks[b].centroid;
    result.max_displacement[b] = std::max(result.max_displacement[b], moved.norm());
    result.max_rotation[b] = std::max(result.max_rotation[b], static_cast<double>(pose.getRotation().getAngleShortestPath()));
    const double speed = bodies[b]->getLinearVelocity().length() + bodies[b]->getAngularVelocity().length() * sizes[b];
    if (!std::isfinite(speed))
      throw NumericalFailure("rigid-body simulation: block " + std::to_string(b) + " reached a non-finite speed at t = " +
                             std::to_string(time) + " s (step " + std::to_string(time_step) + " s)");
    still = still && speed < speed_limit;
    result.sleeping_blocks += bodies[b]->getActivationState() == ISLAND_SLEEPING;
  }
  return still;
}

// Warm-start impulses are per step: times ratio when the step changes.
void rescale_impulses(btCollisionDispatcher& dispatcher, double ratio) {
  for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
    btPersistentManifold& manifold = *dispatcher.getManifoldByIndexInternal(m);
    for (int k = 0; k < manifold.getNumContacts(); ++k) {
      btManifoldPoint& point = manifold.getContactPoint(k);
      point.m_appliedImpulse *= ratio;
      point.m_appliedImpulseLateral1 *= ratio;
      point.m_appliedImpulseLateral2 *= ratio;
    }
  }
}

}  // namespace

RigidBodySimulationResult simulate_rigid_blocks(const BlockAssembly& assembly,
                                                const RigidBodySimulationOptions& options,
                                                const std::string& source) {
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  check_block_assembly(assembly, source);
  if (assembly.thickness < 0)
    throw InputError(source, "blocks.thickness", "is " + shown(assembly.thickness) + ", below 0",
                     "give the shell's thickness > 0, or 0 to take the thinnest free block's extent");
  check_options(assembly, options);
  RigidBodySimulationResult result;
  result.thickness = assembly_thickness(assembly);
  const int count = static_cast<int>(assembly.blocks.size());
  // World units per scene unit (header: Bullet's absolute tolerances).
  const double scale = options.world_thickness > 0 ? options.world_thickness / result.thickness : 1.0;
  // Bullet's contact breaking threshold is a global: this run's, then back.
  struct RestoreBreakingThreshold {
    btScalar saved = gContactBreakingThreshold;
    ~RestoreBreakingThreshold() { gContactBreakingThreshold = saved; }
  } restore_breaking_threshold;
  if (options.contact_breaking_fraction > 0)
    gContactBreakingThreshold = options.contact_breaking_fraction * result.thickness * scale;
  auto world = std::make_unique<World>(options.conjugate_gradient,
                                       options.contact_cache_fraction * result.thickness * scale);
  double free_mass = 0;
  int free_blocks = 0;
  for (const auto& block : assembly.blocks)
    if (!block.support) free_mass += block.mass, ++free_blocks;
  const double weight_impulse = free_blocks > 0 ? free_mass / free_blocks * options.gravity * scale * options.time_step : 0;
  configure_world(*world, options, scale, weight_impulse, result.thickness * scale);
  const double margin = options.margin_fraction * result.thickness * scale;
  const std::vector<btRigidBody*> bodies = add_bodies(assembly, options, scale, margin, *world, result);

  result.max_displacement.assign(count, 0.0);
  result.max_rotation.assign(count, 0.0);
  std::vector<double> sizes(count);
  for (int b = 0; b < count; ++b) {
    const auto box = block_bounds(assembly, b);
    sizes[b] = scale * (box.col(1) - box.col(0)).norm();
  }
  const double speed_limit = options.settle_speed * result.thickness * scale;
  if (options.sleeping)
    for (int b = 0; b < count; ++b) bodies[b]->setSleepingThresholds(speed_limit, speed_limit / std::max(sizes[b], 1e-12));
  record_frame(bodies, assembly, 0.0, 1 / scale, result);
  result.setup_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double frame_interval = 1.0 / options.frames_per_second;
  double time = 0, still_since = 0, next_frame = frame_interval, previous_step = 0;
  const double ramp_end = options.load_ramp_seconds;
  std::optional<BulletStepProfile> profile;
  if (options.profile_steps) profile.emplace();
  while (time < options.max_seconds) {
    const double step =
        options.start_time_step > 0 && time < options.start_seconds ? options.start_time_step : options.time_step;
    if (previous_step > 0 && step != previous_step) rescale_impulses(world->dispatcher, step / previous_step);
    previous_step = step;
    const double ramp = ramp_end > 0 ? std::min(1.0, (time + step) / ramp_end) : 1.0;
    if (ramp_end > 0 && time < ramp_end) world->world.setGravity(btVector3(0, 0, -ramp * options.gravity * scale));
    if (options.load) apply_load(assembly, options, scale, ramp, *bodies[options.load->block]);
    world->world.stepSimulation(step, 0);
    time += step;
    ++result.steps;
    const bool still = track_motion(assembly, bodies, sizes, scale, speed_limit, time, step, result);
    if (result.all_asleep_time < 0 && free_blocks > 0 && result.sleeping_blocks == free_blocks) result.all_asleep_time = time;
    if (!still || time < ramp_end) still_since = time;
    if (time >= next_frame) {
      record_frame(bodies, assembly, time, 1 / scale, result);
      next_frame += frame_interval;
    }
    if (time - still_since >= options.settle_seconds) {
      result.settled = true;
      break;
    }
  }
  if (profile) result.step_profile = profile->zones();
  if (result.times.back() < time) record_frame(bodies, assembly, time, 1 / scale, result);
  result.manifolds = world->dispatcher.getNumManifolds();
  for (int m = 0; m < result.manifolds; ++m)
    result.contact_points += world->dispatcher.getManifoldByIndexInternal(m)->getNumContacts();
  result.overlapping_pairs = world->broadphase.getOverlappingPairCache()->getNumOverlappingPairs();
  if (world->cache) {
    result.narrow_phase_runs = world->cache->counts().runs;
    result.narrow_phase_reuses = world->cache->counts().reuses;
  }
  result.simulated_seconds = time;
  double largest = 0;
  for (int b = 0; b < count; ++b) {
    if (result.max_displacement[b] > options.moved_fraction * result.thickness) ++result.moved_blocks;
    largest = std::max(largest, result.max_displacement[b]);
  }
  result.largest_displacement = largest;
  result.stands = largest <= options.fall_fraction * result.thickness;
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.cpu_seconds = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  return result;
}

}  // namespace voussoir
