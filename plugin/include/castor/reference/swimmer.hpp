#pragma once
// castor in a Bullet world of your own: one call adds a scene's robot, its water and its joint
// drive to a btMultiBodyDynamicsWorld, and the returned Swimmer takes them out again when it is
// destroyed.
//
//   btMultiBodyDynamicsWorld world(...);               // yours
//   world.setGravity(btVector3(0, 0, -9.81));           // must equal the scene's gravity
//   auto swimmer = castor::addToWorld(world, castor::scene::loadScene("scenes/alternate.toml"));
//   for (int i = 0; i < 60; ++i) world.stepSimulation(1.0 / 60, 20, 1e-3);  // 1 ms internal steps
//   castor::io::PostureSample s = swimmer->posture();  // s.p_WBo, s.euler (roll, pitch, yaw), s.v_B, s.omega_B
//
// What the call keeps true that a program assembling BulletRobot, Water and JointDrive by
// hand has to keep itself (docs/physics.md §4.3, §4.5): the multibody carries the folded part of
// the body's added mass that the water assumes; gravity is the world's and the scene's alike
// (checked, not copied); the water's hook runs before the drive's, which reads the water's
// wrenches of the same step; the gait the web schedule reads lives as long as the hooks.
//
// The parts (the Bullet robot, the drive, the hooks) are castor's own: this header names them
// only, and castor's own code includes their headers to use them.

#include <memory>

#include "castor/control/gait_modulation.hpp"
#include "castor/gait/gait.hpp"
#include "castor/io/posture.hpp"
#include "castor/scene/scene.hpp"

class btMultiBody;
class btMultiBodyDynamicsWorld;

namespace castor {

class Water;

namespace reference {
class BulletRobot;
class JointDrive;
class TickHooks;
}  // namespace reference

class Swimmer {
 public:
  /// Prefer addToWorld. Throws InputError if the world's gravity differs from the scene's. With
  /// check_steps (what addToWorld does), the scene must pass checkStepStability, the world's last
  /// fixed step (if any) must be within stepLimit(scene), and every internal step longer than that
  /// is refused (TickHooks::limitStep). Without, the scene is simulated at whatever step the world
  /// takes (ReferenceSimulation: castor's own stability tests step past the limits on purpose).
  Swimmer(btMultiBodyDynamicsWorld& world, scene::Scene scene, bool check_steps = true);
  /// Removes its hooks and its multibody from the world.
  ~Swimmer();
  Swimmer(const Swimmer&) = delete;
  Swimmer& operator=(const Swimmer&) = delete;

  const scene::Scene& scene() const;
  const gait::Gait& gait() const;
  /// The gait's modulation when the scene runs a controller (docs/physics.md §4.9), else null:
  /// the drive's targets, the webs and the feet's added mass all follow it.
  const std::shared_ptr<control::ModulationSource>& modulation() const;
  btMultiBody* multiBody() const;
  /// The swimmer's water (castor/reference/water.hpp): its wrenches and feet of the last step.
  const Water& water() const;
  /// Simulated time since the swimmer was added, s (counts the world's internal steps).
  double time() const;
  /// The body's posture and velocities now (world position, Z-Y-X Euler angles, body-frame
  /// velocities); `previous` keeps the Euler angles continuous across +-pi.
  io::PostureSample posture(const io::PostureSample* previous = nullptr) const;

  // castor's own parts (reference/bullet_robot.hpp, joint_drive.hpp, tick_hooks.hpp).
  reference::BulletRobot& robot();
  const reference::BulletRobot& robot() const;
  const reference::JointDrive& drive() const;
  reference::JointDrive& drive();
  /// The world's pre-tick hooks this swimmer installed (MultiBodyStepper steps through them).
  reference::TickHooks& hooks();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Adds the scene's robot (initial pose, velocity and joint states), water and joint drive to
/// `world`. The scene's time step must pass checkStepStability (step_stability.hpp) and the
/// world's gravity must equal the scene's simulation.gravity (InputError naming the key, or both
/// gravities, otherwise). Several swimmers may share a world; each owns what its hooks refer to.
///
/// However the world is stepped, each internal step gets the water's and the drive's loads once
/// (TickHooks::keepForcesPerStep): stepSimulation(dt, n, h) with any n follows the trajectory of
/// single steps of h. An internal step longer than stepLimit(scene) (2.03 ms for
/// alternate.toml, set by the joint drive) is refused: stepSimulation throws InputError naming the limit
/// (a variable step, stepSimulation(1.0 / 60, 0), is one such step of 16.7 ms).
std::unique_ptr<Swimmer> addToWorld(btMultiBodyDynamicsWorld& world, scene::Scene scene);

}  // namespace castor
