#pragma once
// Where a rigid-body simulation step goes: the CPU time of this thread in each
// of Bullet's profile zones (BT_PROFILE; Debian's Bullet 3.24 has, per step,
// "internalSingleStepSimulation" around collision detection
// "performDiscreteCollisionDetection" = bounding boxes "updateAabbs" + the broad
// phase + the narrow phase "dispatchAllCollisionPairs", then the solver
// "solveConstraints", "integrateTransforms", ...),
// recorded through Bullet's custom zone hooks (btSetCustomEnterProfileZoneFunc)
// while a BulletStepProfile is alive. Times are inclusive (a zone contains the
// zones it calls) and summed over every entry of the zone. One recorder at a
// time per process: Bullet's hooks are globals.

#include <string>
#include <utility>
#include <vector>

namespace voussoir {

class BulletStepProfile {
 public:
  BulletStepProfile();   // installs the hooks
  ~BulletStepProfile();  // restores Bullet's default ones
  BulletStepProfile(const BulletStepProfile&) = delete;
  BulletStepProfile& operator=(const BulletStepProfile&) = delete;
  // (zone name, CPU seconds) in order of first entry.
  std::vector<std::pair<std::string, double>> zones() const;
};

}  // namespace voussoir
