// The contact cache (core/stability/contact_cache.h): a resting pair runs its
// narrow phase once and then keeps its contacts, which follow the bodies; a
// pair moved by more than the tolerance runs it again.

#include <gtest/gtest.h>

#include <btBulletDynamicsCommon.h>

#include <memory>
#include <vector>

#include "core/stability/contact_cache.h"

namespace voussoir {
namespace {

// A unit cube as a convex hull with polyhedral features (as the simulation
// builds its blocks).
std::unique_ptr<btConvexHullShape> cube() {
  auto shape = std::make_unique<btConvexHullShape>();
  for (int k = 0; k < 8; ++k) shape->addPoint(btVector3(k & 1 ? 0.5 : -0.5, k & 2 ? 0.5 : -0.5, k & 4 ? 0.5 : -0.5), false);
  shape->recalcLocalAabb();
  shape->setMargin(0.001);
  shape->initializePolyhedralFeatures();
  return shape;
}

struct CubeOnCube {
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  ContactCache cache;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &configuration};
  std::unique_ptr<btConvexHullShape> lower_shape = cube(), upper_shape = cube();
  std::unique_ptr<btDefaultMotionState> lower_state, upper_state;
  std::unique_ptr<btRigidBody> lower, upper;

  explicit CubeOnCube(double tolerance) : cache(dispatcher, configuration, tolerance) {
    world.getDispatchInfo().m_enableSatConvex = true;
    world.setGravity(btVector3(0, 0, -9.81));
    btTransform pose;
    pose.setIdentity();
    lower_state = std::make_unique<btDefaultMotionState>(pose);
    lower = std::make_unique<btRigidBody>(0.0, lower_state.get(), lower_shape.get());
    // The cores overlap by 1e-4: Bullet's separating-axis test reports
    // contacts only between overlapping cores (the margins lie outside).
    pose.setOrigin(btVector3(0.1, 0, 0.9999));
    upper_state = std::make_unique<btDefaultMotionState>(pose);
    btVector3 inertia;
    upper_shape->calculateLocalInertia(1.0, inertia);
    upper = std::make_unique<btRigidBody>(1.0, upper_state.get(), upper_shape.get(), inertia);
    upper->setActivationState(DISABLE_DEACTIVATION);
    world.addRigidBody(lower.get());
    world.addRigidBody(upper.get());
  }
  ~CubeOnCube() {
    world.removeRigidBody(upper.get());
    world.removeRigidBody(lower.get());
  }
  int contacts() {
    int points = 0;
    for (int m = 0; m < dispatcher.getNumManifolds(); ++m) points += dispatcher.getManifoldByIndexInternal(m)->getNumContacts();
    return points;
  }
};

TEST(ContactCache, ARestingPairKeepsItsContacts) {
  CubeOnCube scene(1e-3);
  for (int step = 0; step < 100; ++step) scene.world.stepSimulation(1.0 / 1000, 0);
  const ContactCacheCounts settled = scene.cache.counts();
  for (int step = 0; step < 100; ++step) scene.world.stepSimulation(1.0 / 1000, 0);
  // At rest: no narrow phase in the second 100 steps, every step reused.
  EXPECT_EQ(scene.cache.counts().runs, settled.runs);
  EXPECT_EQ(scene.cache.counts().reuses, settled.reuses + 100);
  // The face-on-face manifold: the 4 corners of the overlap, carrying the cube.
  EXPECT_EQ(scene.contacts(), 4);
  EXPECT_NEAR(scene.upper->getWorldTransform().getOrigin().z(), 1.0, 1e-2);
  EXPECT_LT(scene.upper->getLinearVelocity().length(), 1e-2);
}

TEST(ContactCache, APairMovedPastTheToleranceRunsAgain) {
  CubeOnCube scene(1e-3);
  for (int step = 0; step < 100; ++step) scene.world.stepSimulation(1.0 / 1000, 0);
  const long long runs = scene.cache.counts().runs;
  // Slid sideways by twice the tolerance: the next step runs it once.
  btTransform pose = scene.upper->getWorldTransform();
  pose.setOrigin(pose.getOrigin() + btVector3(2e-3, 0, 0));
  scene.upper->setWorldTransform(pose);
  scene.world.stepSimulation(1.0 / 1000, 0);
  EXPECT_EQ(scene.cache.counts().runs, runs + 1);
  // Turned by 2e-3 rad about z: the bound on its points' motion,
  // |R - R0|_F x the bounding radius (0.87), is 2.5e-3.
  pose = scene.upper->getWorldTransform();
  pose.setRotation(btQuaternion(btVector3(0, 0, 1), 2e-3) * pose.getRotation());
  scene.upper->setWorldTransform(pose);
  scene.world.stepSimulation(1.0 / 1000, 0);
  EXPECT_EQ(scene.cache.counts().runs, runs + 2);
}

}  // namespace
}  // namespace voussoir
