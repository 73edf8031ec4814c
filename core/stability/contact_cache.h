#pragma once
// Contact caching for the rigid-body simulation (rigid_body_simulation.h):
// a pair's narrow phase (Bullet's separating-axis test and hull clipping, most
// of a step on block assemblies) runs again only once the pair's relative pose
// has moved by more than a tolerance since it last ran. In between, the
// persistent manifolds keep their points, which follow the two bodies
// (btPersistentManifold::refreshContactPoints: distances from the points fixed
// on each body). Resting blocks barely move against each other, so most steps
// skip the narrow phase; a pair that moves (sliding, tipping, a collapse) runs
// it every step as before. The same idea as the contact caches of game
// engines (persistent contacts reused under small relative motion).

#include <btBulletCollisionCommon.h>

#include <memory>
#include <vector>

namespace voussoir {

struct ContactCacheCounts {
  long long runs = 0;    // narrow phases run
  long long reuses = 0;  // steps a pair kept its contacts
};

// Wraps the dispatcher's algorithms for convex-hull and compound pairs.
// tolerance (world units): the largest displacement of any point of one body
// relative to the other (|dt| + |d angle| x its radius) before the narrow
// phase runs again; keep it below the contact breaking threshold, so that a
// gap wider than the threshold cannot close unseen. The returned object owns
// the wrappers and the counts; it must outlive the world's pairs.
class ContactCache {
 public:
  ContactCache(btCollisionDispatcher& dispatcher, btCollisionConfiguration& configuration, double tolerance);
  ~ContactCache();
  const ContactCacheCounts& counts() const { return counts_; }

 private:
  ContactCacheCounts counts_;
  std::vector<std::unique_ptr<btCollisionAlgorithmCreateFunc>> functions_;
};

}  // namespace voussoir
