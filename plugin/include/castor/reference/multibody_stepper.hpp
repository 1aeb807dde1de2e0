#pragma once
// One internal step of a btMultiBodyDynamicsWorld that holds only multibodies without colliders
// or constraints, as the reference simulator's world does, without the parts of
// stepSimulation that such a world does not use. Per call, stepSimulation also predicts the
// collider transforms for continuous collision detection, runs the broadphase and the
// narrowphase, builds simulation islands, sorts constraints, calls the constraint solver with
// nothing to solve, recomputes every link's world transform for colliders (twice), and opens
// and closes Bullet's profiler samples around each. What remains, per multibody and in
// Bullet's order, is
//   pre-tick hooks (TickHooks), constraint forces cleared, gravity m g added to every link,
//   articulated-body accelerations and velocity update, applied forces cleared, constraint
//   velocity deltas applied (none), positions integrated with the new velocities,
// which are the same floating-point operations, so trajectories are identical to
// stepSimulation(dt, 0, dt) (the reference tests and benchmarks/README.md check this).
// A world that holds anything else (collision objects, constraints, actions, a post-tick
// callback other than TickHooks', sleeping or RK4 multibodies, joint feedback) is stepped with
// stepSimulation. Both refuse a step longer than a TickHooks' limit (TickHooks::limitStep).
// Link world transforms cached for colliders (btMultibodyLink::m_cachedWorldTransform) are not
// refreshed on the lean path; nothing without colliders reads them.

#include <LinearMath/btAlignedObjectArray.h>
#include <LinearMath/btMatrix3x3.h>
#include <LinearMath/btVector3.h>

class btMultiBodyDynamicsWorld;

namespace castor::reference {

class TickHooks;

class MultiBodyStepper {
 public:
  /// `hooks` must be installed on `world` (they run before every internal step).
  MultiBodyStepper(btMultiBodyDynamicsWorld& world, TickHooks& hooks);

  /// Advances the world by one internal step of dt_s.
  void step(double dt_s);
  /// True if the next step takes the lean path (the world holds multibodies only).
  bool lean() const;

 private:
  btMultiBodyDynamicsWorld& world_;
  TickHooks& hooks_;
  btAlignedObjectArray<btScalar> scratch_r_;
  btAlignedObjectArray<btVector3> scratch_v_;
  btAlignedObjectArray<btMatrix3x3> scratch_m_;
};

}  // namespace castor::reference
