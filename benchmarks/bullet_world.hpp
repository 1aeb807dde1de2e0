#pragma once
// Bullet worlds for the benchmarks, built from the library's public parts the way a user's
// program would (water.hpp): a btMultiBodyDynamicsWorld, one TickHooks, and per robot a
// BulletRobot with its own Water and JointDrive on the hooks. ReferenceSimulation builds
// the same parts for one robot; here a world can hold several, or run without the fluid.

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>

#include <memory>
#include <vector>

#include "castor/gait/gait.hpp"
#include "castor/reference/bullet_robot.hpp"
#include "castor/reference/joint_drive.hpp"
#include "castor/reference/multibody_stepper.hpp"
#include "castor/reference/tick_hooks.hpp"
#include "castor/reference/water.hpp"
#include "castor/scene/scene.hpp"

namespace castor::bench {

/// The scene used by the suite: scenes/alternate.toml (all hydrodynamic forces of the paper
/// scenes on), with optional --set style overrides ("feet.left_foot.blade_elements=4").
scene::Scene paperScene(const std::vector<std::string>& overrides = {});

/// One robot of a scene in a world: Bullet multibody, and, unless `fluid` is false, the
/// hydrodynamics plugin; the joint drive always.
class Swimmer {
 public:
  /// offset_W shifts the scene's initial position (several robots side by side).
  Swimmer(const scene::Scene& scene, btMultiBodyDynamicsWorld& world, reference::TickHooks& hooks, bool fluid,
          const Vec3& offset_W = Vec3::Zero());
  ~Swimmer();
  Swimmer(const Swimmer&) = delete;
  Swimmer& operator=(const Swimmer&) = delete;

  reference::BulletRobot& robot() { return *robot_; }
  Water* water() { return water_.get(); }
  const reference::JointDrive& drive() const { return *drive_; }

 private:
  btMultiBodyDynamicsWorld& world_;
  gait::Gait gait_;
  std::unique_ptr<reference::BulletRobot> robot_;
  std::unique_ptr<Water> water_;
  std::unique_ptr<reference::JointDrive> drive_;
};

/// A world with `robots` copies of the scene's robot 1 m apart along y.
class SwimmerWorld {
 public:
  SwimmerWorld(const scene::Scene& scene, int robots, bool fluid);
  ~SwimmerWorld();

  /// One internal step of scene.dt, as ReferenceSimulation::step takes it (MultiBodyStepper).
  void step();
  /// The same step through btMultiBodyDynamicsWorld::stepSimulation(dt, 0, dt).
  void stepSimulation();
  btMultiBodyDynamicsWorld& world() { return world_; }
  double maxTrackingError() const;
  Swimmer& swimmer(int i) { return *swimmers_[static_cast<std::size_t>(i)]; }

 private:
  const scene::Scene& scene_;
  btDefaultCollisionConfiguration config_;
  btCollisionDispatcher dispatcher_{&config_};
  btDbvtBroadphase broadphase_;
  btMultiBodyConstraintSolver solver_;
  btMultiBodyDynamicsWorld world_{&dispatcher_, &broadphase_, &solver_, &config_};
  std::unique_ptr<reference::TickHooks> hooks_;
  std::unique_ptr<reference::MultiBodyStepper> stepper_;
  std::vector<std::unique_ptr<Swimmer>> swimmers_;
};

}  // namespace castor::bench
