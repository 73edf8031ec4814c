#include "core/stability/rigid_body_simulation.h"

#include <btBulletDynamicsCommon.h>
#include <LinearMath/btConvexHullComputer.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <set>

#include "core/input_error.h"
#include "core/stability/block_assembly_checks.h"
#include "core/stability/block_geometry.h"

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
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &configuration};
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btDefaultMotionState>> states;
  std::vector<std::unique_ptr<btRigidBody>> bodies;
  bool sleeping = false;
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

void record_frame(const std::vector<btRigidBody*>& bodies, const BlockAssembly& assembly, double time,
                  RigidBodySimulationResult& result) {
  const int count = static_cast<int>(bodies.size());
  Eigen::MatrixX3d displacement(count, 3);
  std::vector<Eigen::Quaterniond> rotation(count);
  for (int b = 0; b < count; ++b) {
    const btTransform& pose = bodies[b]->getWorldTransform();
    const btVector3& o = pose.getOrigin();
    const btQuaternion q = pose.getRotation();
    displacement.row(b) = Eigen::RowVector3d(o.x(), o.y(), o.z()) - assembly.blocks[b].centroid.transpose();
    rotation[b] = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized();
  }
  result.times.push_back(time);
  result.displacements.push_back(std::move(displacement));
  result.rotations.push_back(std::move(rotation));
}

}  // namespace

RigidBodySimulationResult simulate_rigid_blocks(const BlockAssembly& assembly,
                                                const RigidBodySimulationOptions& options,
                                                const std::string& source) {
  const auto start = std::chrono::steady_clock::now();
  check_block_assembly(assembly, source);
  if (!(options.friction > 0) || !std::isfinite(options.friction))
    throw InputError("options", "friction", "is " + std::to_string(options.friction) + ": blocks would have no grip",
                     "give a friction coefficient mu > 0");
  if (!(options.time_step > 0) || !(options.max_seconds >= 0))
    throw InputError("options", "time step", "must be > 0 with a time limit >= 0", "give positive times");
  RigidBodySimulationResult result;
  result.thickness = assembly_thickness(assembly);
  const int count = static_cast<int>(assembly.blocks.size());
  auto world = std::make_unique<World>();
  world->sleeping = options.sleeping;
  if (!options.polyhedral_contacts)
    world->configuration.setConvexConvexMultipointIterations(options.multipoint_iterations,
                                                             options.multipoint_iterations);
  world->world.setGravity(btVector3(0, 0, -options.gravity));
  world->world.getSolverInfo().m_numIterations = options.solver_iterations;
  world->world.getSolverInfo().m_splitImpulse = true;
  // Two cached friction directions per contact: with one, stacks and
  // arches creep at joints that the LP shows hold.
  world->world.getSolverInfo().m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS | SOLVER_ENABLE_FRICTION_DIRECTION_CACHING;
  world->world.getDispatchInfo().m_enableSatConvex = options.polyhedral_contacts;

  const double margin = options.margin_fraction * result.thickness;
  // Bullet's sleeping time is a global; islands sleep after settle_seconds.
  if (options.sleeping) gDeactivationTime = options.settle_seconds;
  std::vector<btRigidBody*> bodies;
  double lowest = std::numeric_limits<double>::infinity();
  for (int b = 0; b < count; ++b) {
    const auto& block = assembly.blocks[b];
    const std::vector<Eigen::Vector3d> corners = block_corners(assembly, b);
    result.hull_excess.push_back(hull_excess(assembly, b, corners));
    // The hull shrunk by the margin, so that hull + margin is the block and
    // neighbours start touching, not overlapping.
    btConvexHullComputer shrunk;
    shrunk.compute(corners[0].data(), sizeof(Eigen::Vector3d), static_cast<int>(corners.size()), margin, 0.5);
    auto shape = std::make_unique<btConvexHullShape>();
    for (int k = 0; k < shrunk.vertices.size(); ++k) shape->addPoint(shrunk.vertices[k], false);
    shape->recalcLocalAabb();
    shape->setMargin(margin);
    shape->initializePolyhedralFeatures();
    btTransform pose;
    pose.setIdentity();
    pose.setOrigin(btVector3(block.centroid.x(), block.centroid.y(), block.centroid.z()));
    bodies.push_back(world->add(std::move(shape), pose, block.support ? 0.0 : block.mass, options.friction));
    lowest = std::min(lowest, block_bounds(assembly, b)(2, 0));
  }
  btTransform floor_pose;
  floor_pose.setIdentity();
  world->add(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), lowest - margin), floor_pose, 0.0,
             options.friction);

  result.max_displacement.assign(count, 0.0);
  result.max_rotation.assign(count, 0.0);
  std::vector<double> sizes(count);
  for (int b = 0; b < count; ++b) {
    const auto box = block_bounds(assembly, b);
    sizes[b] = (box.col(1) - box.col(0)).norm();
  }
  if (options.sleeping) {
    const double speed = options.settle_speed * result.thickness;
    for (int b = 0; b < count; ++b) bodies[b]->setSleepingThresholds(speed, speed / std::max(sizes[b], 1e-12));
  }
  record_frame(bodies, assembly, 0.0, result);
  result.setup_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double frame_interval = 1.0 / options.frames_per_second;
  double time = 0, still_since = 0, next_frame = frame_interval;
  const double speed_limit = options.settle_speed * result.thickness;
  while (time < options.max_seconds) {
    world->world.stepSimulation(options.time_step, 0);
    time += options.time_step;
    ++result.steps;
    bool still = true;
    for (int b = 0; b < count; ++b) {
      if (assembly.blocks[b].support) continue;
      const btTransform& pose = bodies[b]->getWorldTransform();
      const btVector3& o = pose.getOrigin();
      const Eigen::Vector3d moved = Eigen::Vector3d(o.x(), o.y(), o.z()) - assembly.blocks[b].centroid;
      result.max_displacement[b] = std::max(result.max_displacement[b], moved.norm());
      result.max_rotation[b] = std::max(result.max_rotation[b], static_cast<double>(pose.getRotation().getAngleShortestPath()));
      const double speed = bodies[b]->getLinearVelocity().length() + bodies[b]->getAngularVelocity().length() * sizes[b];
      if (!std::isfinite(speed))
        throw NumericalFailure("rigid-body simulation: block " + std::to_string(b) + " reached a non-finite speed at t = " +
                               std::to_string(time) + " s (step " + std::to_string(options.time_step) + " s)");
      still = still && speed < speed_limit;
    }
    if (!still) still_since = time;
    if (time >= next_frame) {
      record_frame(bodies, assembly, time, result);
      next_frame += frame_interval;
    }
    if (time - still_since >= options.settle_seconds) {
      result.settled = true;
      break;
    }
  }
  if (result.times.back() < time) record_frame(bodies, assembly, time, result);
  result.simulated_seconds = time;
  double largest = 0;
  for (int b = 0; b < count; ++b) {
    if (result.max_displacement[b] > options.moved_fraction * result.thickness) ++result.moved_blocks;
    largest = std::max(largest, result.max_displacement[b]);
  }
  result.stands = largest <= options.fall_fraction * result.thickness;
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace voussoir
