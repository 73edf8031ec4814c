#include "core/stability/contact_cache.h"

#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>

#include <cmath>
#include <new>

namespace voussoir {
namespace {

// One pair's algorithm (Bullet's, inner) behind the cache.
class CachedPairAlgorithm : public btCollisionAlgorithm {
 public:
  CachedPairAlgorithm(const btCollisionAlgorithmConstructionInfo& info, btCollisionAlgorithm* inner, double tolerance,
                      double radius, ContactCacheCounts& counts)
      : btCollisionAlgorithm(info), inner_(inner), tolerance_(tolerance), radius_(radius), counts_(counts) {}
  ~CachedPairAlgorithm() override {
    inner_->~btCollisionAlgorithm();
    m_dispatcher->freeCollisionAlgorithm(inner_);
  }

  void processCollision(const btCollisionObjectWrapper* body0, const btCollisionObjectWrapper* body1,
                        const btDispatcherInfo& info, btManifoldResult* result) override {
    const btTransform relative = body0->getWorldTransform().inverseTimes(body1->getWorldTransform());
    if (valid_) {
      // |(R - R0) p + dt| <= |R - R0|_F |p| + |dt| for body1's points p.
      double turn = 0;
      for (int row = 0; row < 3; ++row) turn += (relative.getBasis()[row] - basis_[row]).length2();
      if ((relative.getOrigin() - origin_).length() + std::sqrt(turn) * radius_ <= tolerance_) {
        ++counts_.reuses;
        refresh(result);
        return;
      }
    }
    ++counts_.runs;
    inner_->processCollision(body0, body1, info, result);
    origin_ = relative.getOrigin();
    basis_ = relative.getBasis();
    valid_ = true;
  }

  btScalar calculateTimeOfImpact(btCollisionObject* body0, btCollisionObject* body1, const btDispatcherInfo& info,
                                 btManifoldResult* result) override {
    return inner_->calculateTimeOfImpact(body0, body1, info, result);
  }

  void getAllContactManifolds(btManifoldArray& manifolds) override { inner_->getAllContactManifolds(manifolds); }

 private:
  // The manifolds' points to the bodies' current poses (what Bullet's own
  // algorithms do first); points that separated or slid apart are dropped.
  void refresh(btManifoldResult* result) {
    manifolds_.resize(0);
    inner_->getAllContactManifolds(manifolds_);
    for (int m = 0; m < manifolds_.size(); ++m)
      if (manifolds_[m]->getNumContacts() > 0) {
        result->setPersistentManifold(manifolds_[m]);
        result->refreshContactPoints();
      }
    result->setPersistentManifold(nullptr);
  }

  btCollisionAlgorithm* inner_;
  double tolerance_, radius_;
  ContactCacheCounts& counts_;
  bool valid_ = false;
  btVector3 origin_;
  btMatrix3x3 basis_;
  btManifoldArray manifolds_;
};

class CachedPairCreateFunc : public btCollisionAlgorithmCreateFunc {
 public:
  CachedPairCreateFunc(btCollisionAlgorithmCreateFunc* inner, double tolerance, ContactCacheCounts& counts)
      : inner_(inner), tolerance_(tolerance), counts_(counts) {}

  btCollisionAlgorithm* CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& info,
                                                 const btCollisionObjectWrapper* body0,
                                                 const btCollisionObjectWrapper* body1) override {
    btCollisionAlgorithm* inner = inner_->CreateCollisionAlgorithm(info, body0, body1);
    if (!inner) return nullptr;
    // Points of body1 lie within radius of its origin.
    btVector3 center;
    btScalar radius;
    body1->getCollisionShape()->getBoundingSphere(center, radius);
    // Not from the dispatcher's pool (its blocks have the size of Bullet's
    // own algorithms); freeCollisionAlgorithm frees either kind.
    void* memory = btAlignedAlloc(sizeof(CachedPairAlgorithm), 16);
    return new (memory) CachedPairAlgorithm(info, inner, tolerance_, center.length() + radius, counts_);
  }

 private:
  btCollisionAlgorithmCreateFunc* inner_;
  double tolerance_;
  ContactCacheCounts& counts_;
};

}  // namespace

ContactCache::ContactCache(btCollisionDispatcher& dispatcher, btCollisionConfiguration& configuration,
                           double tolerance) {
  const int hull = CONVEX_HULL_SHAPE_PROXYTYPE, compound = COMPOUND_SHAPE_PROXYTYPE;
  for (auto [a, b] : {std::pair{hull, hull}, {hull, compound}, {compound, hull}, {compound, compound}}) {
    functions_.push_back(
        std::make_unique<CachedPairCreateFunc>(configuration.getCollisionAlgorithmCreateFunc(a, b), tolerance, counts_));
    dispatcher.registerCollisionCreateFunc(a, b, functions_.back().get());
  }
}

ContactCache::~ContactCache() = default;

}  // namespace voussoir
