#pragma once
// The reference simulator (physics.md 2): the robot as a btMultiBody in a btMultiBodyDynamicsWorld,
// its water (castor/reference/water.hpp) and the joint drive on the world's pre-tick hook, built
// from a scene.

#include <memory>
#include <string>
#include <vector>

#include "castor/gait/gait.hpp"
#include "castor/io/posture.hpp"
#include "castor/reference/bullet_robot.hpp"
#include "castor/reference/water.hpp"
#include "castor/scene/scene.hpp"

class btMultiBodyDynamicsWorld;

namespace castor {
class Swimmer;
}

namespace castor::reference {

class JointDrive;
class MultiBodyStepper;
class TickHooks;

class ReferenceSimulation {
 public:
  explicit ReferenceSimulation(const scene::Scene& scene);
  ~ReferenceSimulation();

  /// One internal step of scene.dt (MultiBodyStepper: stepSimulation without the collision and
  /// constraint machinery this world does not use).
  void step();
  double time() const { return t_s_; }

  io::PostureSample posture(const io::PostureSample* previous) const;
  /// The body frame (URDF root link frame): its attitude, its origin's position and velocity and
  /// the body's angular velocity, world axes; what posture() reports, before Euler angles.
  struct BodyFrameState {
    Mat3 R_WB = Mat3::Identity();
    Vec3 p_WBo = Vec3::Zero(), v_W = Vec3::Zero(), omega_W = Vec3::Zero();
  };
  BodyFrameState bodyFrameState() const;
  Eigen::VectorXd jointPositions() const;
  const Eigen::VectorXd& jointTorques() const;
  double maxTrackingError() const;
  const std::vector<FootReport>& feet() const;
  const Water& water() const;
  const gait::Gait& gait() const;
  /// The gait's modulation under a [control] controller, else null (Swimmer::modulation).
  const std::shared_ptr<control::ModulationSource>& modulation() const;
  BulletRobot& robot();
  Eigen::VectorXd jointVelocities() const;
  /// Offsets added to the joints' gait targets (JointDrive::setTargetOffsets), rad.
  void setJointTargetOffsets(const Eigen::VectorXd& command_rad, double filter_hz);
  const Eigen::VectorXd& jointTargetOffsets() const;
  btMultiBodyDynamicsWorld& world() { return *world_; }

  /// Empty while the state is finite and within the scene's limits; otherwise names the
  /// quantity, its value and the limit.
  std::string divergence() const;

 private:
  struct BulletParts;
  const scene::Scene& scene_;
  std::unique_ptr<BulletParts> parts_;
  btMultiBodyDynamicsWorld* world_ = nullptr;
  std::unique_ptr<Swimmer> swimmer_;  // the robot, its water and drive (castor/reference/swimmer.hpp)
  std::unique_ptr<MultiBodyStepper> stepper_;
  double t_s_ = 0.0;
};

}  // namespace castor::reference
