#pragma once
// Recursive Newton-Euler inverse dynamics for a tree of rigid links with revolute joints on a
// moving base (Craig, Introduction to Robotics, 3rd ed., sec. 6.5; Featherstone, Rigid Body
// Dynamics Algorithms, sec. 5.3), in world coordinates:
//   outward pass  w_c = w_p + z q',  dw_c = dw_p + z q'' + w_p x z q'
//                 a_o = a_p + dw_p x r_po + w_p x (w_p x r_po),  a_c = a_o + dw_c x r_oc + w_c x (w_c x r_oc)
//   inward pass   f_i = m a_c - m g - F_ext + sum_children f_k
//                 n_i = I dw + w x I w - M_ext + r_oc x f_i... (moments about the joint origin)
//                 tau_i = z . n_i
// This is the paper's leg recursion (3-1)...(3-28) for a general chain, without its slips
// (physics.md 5): every link's inertial force and moment are kept, and the base may move.
// f_i and n_i are what the parent exerts on the child through joint i; the child exerts the
// negatives on the parent (for a hip: the leg's wrench on the body, eq. 3-35).

#include <vector>

#include "castor/core/types.hpp"
#include "castor/robot/robot_model.hpp"

namespace castor::dynamics {

/// Motion of the root link frame, world coordinates.
struct BaseMotion {
  robot::Pose T_W_root = robot::Pose::Identity();
  Vec3 v_W = Vec3::Zero();      // velocity of the root frame origin, m/s
  Vec3 omega_W = Vec3::Zero();  // rad/s
  Vec3 a_W = Vec3::Zero();      // acceleration of the root frame origin, m/s^2
  Vec3 alpha_W = Vec3::Zero();  // rad/s^2
};

/// Per-link kinematics from the outward pass, world coordinates, at each link's centre of mass.
struct LinkKinematics {
  robot::Pose T_WL = robot::Pose::Identity();  // link frame
  Vec3 p_com_W = Vec3::Zero();
  Vec3 v_com_W = Vec3::Zero();
  Vec3 omega_W = Vec3::Zero();
  Vec3 a_com_W = Vec3::Zero();
  Vec3 alpha_W = Vec3::Zero();
};

/// A link's pose and velocity as a simulator already has them: what the outward pass would
/// compute from q and qd. World coordinates.
struct LinkMotion {
  Mat3 R_WL = Mat3::Identity();  // link frame orientation
  Vec3 p_com_W = Vec3::Zero();   // centre of mass, m
  Vec3 v_com_W = Vec3::Zero();   // centre-of-mass velocity, m/s
  Vec3 omega_W = Vec3::Zero();   // rad/s
};

struct JointWrench {
  Vec3 force_W = Vec3::Zero();   // exerted by the parent link on the child, N
  Vec3 moment_W = Vec3::Zero();  // about the joint origin, N m
  Vec3 origin_W = Vec3::Zero();  // joint origin position
  double torque_Nm = 0.0;        // component along the joint axis: the actuator torque
};

class NewtonEuler {
 public:
  explicit NewtonEuler(const robot::RobotModel& model);

  /// Outward pass only: link poses, velocities and accelerations.
  void kinematics(const BaseMotion& base, const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd);

  /// Full inverse dynamics. ext_W[i]: external force on link i at its centre of mass and moment
  /// about it (fluid forces, buoyancy, ...), world frame; gravity_W acts on every link's mass.
  void inverseDynamics(const BaseMotion& base, const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                       const std::vector<Wrench>& ext_W, const Vec3& gravity_W);

  /// The same inverse dynamics with every link's pose and velocity given (one LinkMotion per
  /// link, consistent with qd) instead of computed from q: only the accelerations are propagated
  /// outward, from the root's origin accelerating at a_root_W, alpha_root_W. For a caller whose
  /// simulator has the link states at hand (the joint drive), this skips a joint transform (a
  /// sine and a cosine) and a pose product per joint.
  void inverseDynamics(const std::vector<LinkMotion>& motion, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                       const Vec3& a_root_W, const Vec3& alpha_root_W, const std::vector<Wrench>& ext_W, const Vec3& gravity_W);

  /// The outward half of the LinkMotion inverse dynamics above: every link's acceleration from
  /// the root's origin accelerating at a_root_W, alpha_root_W, into links(); no wrenches.
  void accelerations(const std::vector<LinkMotion>& motion, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                     const Vec3& a_root_W, const Vec3& alpha_root_W);

  /// The accelerations of the last kinematics() again, the base now accelerating at base.a_W,
  /// base.alpha_W: base pose and velocity, q and qd must be the last call's. Poses and velocities
  /// are kept, so this costs no joint transform; the result is kinematics()'s to the bit.
  void reaccelerate(const BaseMotion& base, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd);
  /// The inward pass on the last outward pass (kinematics, reaccelerate or accelerations): what
  /// inverseDynamics does after its own outward pass.
  void forces(const std::vector<Wrench>& ext_W, const Vec3& gravity_W) { inwardPass(ext_W, gravity_W); }

  const std::vector<LinkKinematics>& links() const { return links_; }
  const std::vector<JointWrench>& joints() const { return joints_; }
  /// Joint torques from the last inverseDynamics call.
  Eigen::VectorXd torques() const;

  /// Sum of the wrenches the root's child joints exert on the root, world frame, moment about
  /// the root's centre of mass (the paper's tau_hip of (3-35) when the children are the legs).
  Wrench wrenchOnRootFromChildren() const;

 private:
  void inwardPass(const std::vector<Wrench>& ext_W, const Vec3& gravity_W);

  const robot::RobotModel& model_;
  std::vector<LinkKinematics> links_;
  std::vector<JointWrench> joints_;
  std::vector<Vec3> z_W_;  // joint axes, world frame
};

}  // namespace castor::dynamics
