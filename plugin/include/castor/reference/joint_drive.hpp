#pragma once
// Drives the joints along the gait with explicit torques (physics.md 4.5: Bullet's joint-motor
// constraints cost about five times the step). Computed-torque control:
//   qdd_cmd = qdd_d + w^2 (q_d - q) + 2 zeta w (qd_d - qd)
//   tau     = RNEA(q, qd, qdd_cmd; base motion, external wrenches, gravity)
// using the same Newton-Euler recursion as the theory (dynamics/newton_euler.hpp), with the
// base's actual pose and velocity (not its acceleration, see joint_drive.cpp) and the
// hydrodynamic wrenches the water has just computed. The links' poses and velocities are the
// robot's current link states (BulletRobot::currentLinkStates, shared with the plugin), so the
// recursion only propagates accelerations. The feed-forward carries almost all of the torque, so modest gains track to well
// under 0.01 rad. Without feed-forward it is a PD with gains scaled by each joint's inertia.

#include <vector>

#include "castor/dynamics/newton_euler.hpp"
#include "castor/gait/gait.hpp"
#include "castor/reference/bullet_robot.hpp"
#include "castor/scene/scene.hpp"

namespace castor {
class Water;
}

namespace castor::reference {

/// The drive's gains; its defaults are a scene's ([drive] and [simulation] gravity, scene.hpp).
struct DriveConfig {
  double omega_radps = 2.0 * 3.141592653589793 * scene::DriveSpec{}.bandwidth_hz;  // closed-loop natural frequency
  double damping_ratio = scene::DriveSpec{}.damping_ratio;
  bool feedforward = scene::DriveSpec{}.feedforward;
  Vec3 gravity_W = Vec3(0, 0, -scene::kDefaultGravity_mps2);
};

class JointDrive {
 public:
  /// water may be null (no fluid); its link wrenches (one per model link) enter the feed-forward.
  JointDrive(BulletRobot& robot, const gait::Gait& gait, DriveConfig config, const Water* water);

  void apply(double t_s, double dt_s);

  const Eigen::VectorXd& torques() const { return tau_; }
  /// |q - q_d| at the start of the last step, per joint, rad.
  const Eigen::VectorXd& trackingError() const { return error_; }
  double maxTrackingError() const { return max_error_; }

  /// Per-joint offsets added to the gait's targets from now on (an outer controller's command,
  /// rad). The drive does not jump to them: each target offset follows its command through a
  /// critically damped second-order filter of `filter_hz` (o'' = w^2 (c - o) - 2 w o'), so the
  /// target stays continuous in angle and rate and its acceleration (fed forward) stays finite
  /// however often the command changes. Unset, the targets are the gait's alone.
  void setTargetOffsets(const Eigen::VectorXd& command_rad, double filter_hz);
  /// The filtered offsets now (zero until a command), rad.
  const Eigen::VectorXd& targetOffsets() const { return offset_; }

 private:
  BulletRobot& robot_;
  const gait::Gait& gait_;
  DriveConfig cfg_;
  const Water* water_;
  dynamics::NewtonEuler rnea_;
  Eigen::VectorXd q_, qd_, qdd_cmd_, pd_, tau_, error_, inertia_;
  std::vector<Wrench> ext_;
  std::vector<dynamics::LinkMotion> motion_;  // the robot's link states, in link frames
  std::vector<Mat3> R_PL_;                    // each link frame in its principal frame
  std::vector<char> principal_is_link_;       // R_PL_ is the identity (skip the product)
  double max_error_ = 0.0;
  bool offsets_on_ = false;
  double offset_w_radps_ = 0.0;
  Eigen::VectorXd offset_cmd_, offset_, offset_rate_;
};

}  // namespace castor::reference
