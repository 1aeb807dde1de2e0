#pragma once
// Builds a floating-base (or fixed-base) btMultiBody from a RobotModel and translates its state
// back into model terms. Bullet puts each link's frame at its centre of mass on its principal
// axes (frame P); the URDF link frame is L. T_LP is kept per link so nothing outside this file
// needs to know Bullet's layout.

#include <memory>
#include <vector>

#include "castor/core/types.hpp"
#include "castor/robot/robot_model.hpp"

class btMultiBody;

namespace castor::reference {

/// A link's principal frame P (origin at its centre of mass, axes its principal axes) in world.
struct LinkState {
  Mat3 R_WP = Mat3::Identity();  // orientation
  Vec3 p_WPo = Vec3::Zero();     // centre of mass, m
  Vec3 v_W = Vec3::Zero();       // centre-of-mass velocity, m/s
  Vec3 omega_W = Vec3::Zero();   // rad/s
};

class BulletRobot {
 public:
  /// extra_body_mass_kg and extra_body_inertia_L (body link axes, about its centre of mass) are
  /// added to the root link: the folded part of the added mass (hydro/added_mass.hpp).
  BulletRobot(const robot::RobotModel& model, bool fixed_base, const robot::Pose& T_W_root, double extra_body_mass_kg = 0.0,
              const Mat3& extra_body_inertia_L = Mat3::Zero());
  ~BulletRobot();
  BulletRobot(const BulletRobot&) = delete;
  BulletRobot& operator=(const BulletRobot&) = delete;

  btMultiBody* multiBody() const { return mb_.get(); }
  /// The folded added mass it was built with (extra_body_mass_kg, extra_body_inertia_L).
  double foldedBodyMass_kg() const { return folded_mass_kg_; }
  const Mat3& foldedBodyInertia_L() const { return folded_inertia_L_; }
  const robot::RobotModel& model() const { return model_; }
  /// Bullet's index for a model link: -1 for the root (Bullet's base), link - 1 otherwise.
  static int bulletIndex(int link) { return link - 1; }
  /// Principal (Bullet) frame of a link in its URDF link frame.
  const robot::Pose& T_LP(int link) const { return T_LP_[static_cast<std::size_t>(link)]; }

  /// Poses and velocities of every link's centre of mass, one outward pass over Bullet's cached
  /// joint transforms (valid between steps, for the current joint positions). `out` is resized.
  void linkStates(std::vector<LinkState>& out) const;
  /// linkStates for Bullet's current state, computed on first use and then reused until the
  /// state it came from (base pose, joint positions, velocities) changes: the hydrodynamics plugin
  /// and the joint drive share one pass per step. The reference stays valid until the next call.
  const std::vector<LinkState>& currentLinkStates() const;

  /// Root link frame (URDF frame) pose and the velocity of its origin, world frame.
  robot::Pose rootPose_W() const;
  Vec3 rootOriginVelocity_W() const;
  Vec3 rootOmega_W() const;

  double jointPosition(int j) const;
  double jointVelocity(int j) const;
  void setJointState(int j, double q, double qd);
  void addJointTorque(int j, double tau);
  /// Adds a wrench to every link: w_W has one entry per model link, w_W[link], the force at the
  /// link's centre of mass and the moment, world frame.
  void addLinkWrenches(const std::vector<Wrench>& w_W);

 private:
  robot::RobotModel model_;
  double folded_mass_kg_ = 0.0;
  Mat3 folded_inertia_L_ = Mat3::Zero();
  std::unique_ptr<btMultiBody> mb_;
  std::vector<robot::Pose> T_LP_;
  robot::Pose T_P0L0_ = robot::Pose::Identity();  // root link frame in the root's principal frame
  // currentLinkStates' cache and the Bullet state it was computed from.
  bool updateStateKey() const;  // stores the state's key; true if it differs from the stored one
  mutable std::vector<LinkState> current_;
  mutable std::vector<double> current_key_;
};

}  // namespace castor::reference
