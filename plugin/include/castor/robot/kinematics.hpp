#pragma once
// Forward kinematics of a RobotModel from the root pose and joint angles, without Bullet.

#include <vector>

#include "castor/robot/robot_model.hpp"

namespace castor::robot {

/// Pose of the joint frame (= child link frame) of joint i relative to its parent link frame.
inline Pose jointTransform(const Joint& j, double q_rad) { return j.T_LpJ * Pose(Eigen::AngleAxisd(q_rad, j.axis_J)); }

/// World poses of every link frame, given the root link's world pose and the joint angles.
std::vector<Pose> linkPoses(const RobotModel& model, const Pose& T_W_root, const Eigen::VectorXd& q_rad);

/// Whole-robot centre of mass in the root link frame at the given joint angles.
Vec3 centreOfMass_root(const RobotModel& model, const Eigen::VectorXd& q_rad);

/// Whole-robot inertia about `point_root` (root-frame coordinates) at the given joint angles,
/// root axes, as the 6x6 rigid-body mass matrix of the robot frozen in that pose about that
/// point (Fossen 2011 eq. 3.44), ordered [translation, rotation].
Mat6 compositeRigidBodyMatrix(const RobotModel& model, const Eigen::VectorXd& q_rad, const Vec3& point_root);
/// The same from the links' poses in the root frame (linkPoses with the root at identity, or any
/// pass that computed them already), one per link.
Mat6 compositeRigidBodyMatrix(const RobotModel& model, const std::vector<Pose>& T_root_link, const Vec3& point_root);

}  // namespace castor::robot
