#pragma once
// The paper's posture model (3-35)...(3-41), the right-hand side of the theory's ODE: from the
// time and the body's state (eta, nu) to the rates (eta', nu'), plus the joint torques and hip
// wrenches at that instant.
//
// The legs' motion relative to the body is prescribed by the gait, so the legs' wrench on the
// body at the hips (3-35) is affine in the body's acceleration A = [a_O; alpha] (classical
// acceleration of the body frame origin O and angular acceleration, world frame):
//   W_hip(A) = W_hip(0) - K_legs(q) A,
// K_legs the legs' composite rigid-body inertia about O (every link's acceleration is
// A transported to it plus terms that do not depend on A). The body's own equation
//   K_body A + b_body(omega) = W_body + W_hip(A)
// then closes the algebraic loop (hip wrench <-> body acceleration) exactly:
//   (K_body + K_legs(q) + K_added) A = W_body + W_hip(0) - b_body - b_added.
// K_body + K_legs(q) is the whole robot's composite inertia at the current joint angles,
// robot::compositeRigidBodyMatrix: that is mass_matrix = "urdf", the theory at full fidelity.
// The paper instead uses a constant whole-robot M_RB, (3-31) or (3-32), in place of it, with the
// hip wrench of legs on a base that does not accelerate; then mass_matrix = "paper_full" or
// "paper_diagonal". The velocity-product terms (b, and those inside W_hip(0)) always come from the
// robot's own links through the Newton-Euler recursion, so the option changes only the matrix
// that multiplies the body's acceleration.
//
// Added mass M_A (diagonal, body axes, at the body's centre of mass) is inertia here, implicit,
// the way the reference treats it: translational force -M_A,t R^T a_com (a_com the absolute
// acceleration of the centre of mass), moment -(I_A alpha + omega x I_A omega); the rest of
// Fossen's added-mass Coriolis term, the Munk wrench, is an external load (hydro/munk_moment.hpp).
// The webs' added mass is inertia too: a point inertia m_a(t) n n^T at each web centre, moving with
// the gait, joins the matrix (ExternalLoads::footAddedMassMatrix_W) and its part at zero body
// acceleration is a limb load, so the loop stays exact with it.
//
// Options (scene [theory], each off = the theory at full fidelity):
//   mass_matrix           urdf | paper_full (3-31) | paper_diagonal (3-32), see above
//   kinematics            euler_rates (eta' = J(eta) nu) | small_angle (3-41), posture_kinematics.hpp
//   body_motion_feedback  false: the legs see the base of (3-1)...(3-3), no rotation, no
//                         acceleration, moving forward at the body's surge speed v_c0; the
//                         foot forces, joint torques and hip wrench follow from that motion (the
//                         legs' inertia still meets the body's acceleration through the mass
//                         matrix, so this switch isolates the velocity feedback)
//   hydrostatics          false: no weight and no buoyancy on any link (the paper's neutral body)
//   point_masses          limb inertias about their centres of mass set to zero (2-1...2-3)
//   foot_force_at_centre  one blade element per foot (3-20)
// A fixed-base scene keeps the body still (nu' = 0) and still reports torques and hip wrenches.

#include <limits>
#include <vector>

#include "castor/dynamics/newton_euler.hpp"
#include "castor/gait/gait.hpp"
#include "castor/robot/robot_model.hpp"
#include "castor/scene/scene.hpp"
#include "castor/theory/body_state.hpp"
#include "castor/theory/external_loads.hpp"

namespace castor::theory {

/// What the legs do at one instant.
struct LegOutputs {
  Eigen::VectorXd torque_Nm;          // every joint, robot model order (the actuator torques)
  Eigen::VectorXd qd_radps;           // the joints' rates at the same instant (the gait's)
  std::vector<int> root_joints;       // joints whose parent is the body (the hips), model order
  std::vector<Wrench> hip_on_body_B;  // per root joint: the leg's wrench on the body, body axes,
                                      // moment about the body's centre of mass (3-35, one leg)
  Wrench hips_on_body_B;              // their sum, tau_hip of (3-35)
};

struct Rates {
  Vec6 eta_dot = Vec6::Zero();   // [x y z roll pitch yaw]'
  Vec6 nu_dot_B = Vec6::Zero();  // [u v w p q r]'
  Vec6 accel_W = Vec6::Zero();   // A = [a_O; alpha], world frame
  bool cfd_extrapolated = false;
};

class PostureDynamics {
 public:
  /// Uses scene.robot, its gait, force laws and limits; `spec` picks the model (scene.theory by
  /// default, another one for an ablation). `gait` must outlive this object.
  PostureDynamics(const scene::Scene& scene, const scene::TheorySpec& spec, const gait::Gait& gait);

  const scene::TheorySpec& spec() const { return spec_; }
  const robot::RobotModel& model() const { return model_; }
  const gait::Gait& gait() const { return gait_; }
  const ExternalLoads& loads() const { return loads_; }
  bool fixedBase() const { return fixed_base_; }
  /// The paper's M_RB, (3-31) or (3-32), body axes about the centre of mass (zero for "urdf").
  const Mat6& paperMassMatrix_B() const { return M_paper_B_; }
  /// The body's added mass, diagonal, body axes at its centre of mass (zero without added mass).
  const Mat6& addedMass_B() const { return M_added_B_; }

  /// Rates at time t_s and state x; if `legs` is given, also the leg outputs at the solved body
  /// acceleration (one more Newton-Euler pass).
  Rates evaluate(double t_s, const BodyState& x, LegOutputs* legs);

  /// The leg outputs at (t_s, x) when the body's acceleration accel_W (Rates::accel_W) is already
  /// known, from another evaluation of the same rates: one Newton-Euler pass out and one in.
  void legOutputs(double t_s, const BodyState& x, const Vec6& accel_W, LegOutputs& legs);

  /// The 6x6 matrix multiplying A, world axes about the body frame origin, at joint angles q
  /// (public for tests: the loop closure is checked against Newton-Euler with unit accelerations).
  Mat6 massMatrix_W(const Mat3& R_WB, const Eigen::VectorXd& q) const;
  /// The same with the webs' added mass at time t_s (their area then) added: the matrix evaluate uses.
  Mat6 massMatrix_W(const Mat3& R_WB, const Eigen::VectorXd& q, double t_s) const;

 private:
  /// The gait's q, qd, qdd at t_s.
  void jointTargets(double t_s);
  /// crb_root_ at q_ (for mass_matrix = "urdf") from the outward pass's link poses.
  void compositeInertiaFromPass(const robot::Pose& T_W_root);
  /// The base motion the legs see: the body's velocity, or only its surge without feedback.
  dynamics::BaseMotion legsBase(const BodyState& x, const Mat3& R_WB) const;
  Mat6 massMatrixFromComposite_W(const Mat3& R_WB, const Mat6& crb_root) const;
  void fillLegOutputs(const Mat3& R_WB, LegOutputs& legs) const;

  scene::TheorySpec spec_;
  robot::RobotModel model_;  // the theory's copy (point masses applied)
  const gait::Gait& gait_;
  ExternalLoads loads_;
  dynamics::NewtonEuler ne_;
  bool fixed_base_;
  Mat6 M_paper_B_ = Mat6::Zero();  // (3-31) or (3-32), used for the paper's mass matrices
  Mat6 M_added_B_ = Mat6::Zero();  // diagonal added mass at the centre of mass, body axes
  Eigen::VectorXd q_, qd_, qdd_;   // gait targets at targets_t_s_
  Mat6 crb_root_ = Mat6::Zero();   // whole-robot composite inertia at q_, root axes and origin
  bool crb_valid_ = false;         // crb_root_ is that of q_
  std::vector<robot::Pose> poses_root_;
  double targets_t_s_ = std::numeric_limits<double>::quiet_NaN();
  std::vector<Wrench> ext_W_;
  std::vector<Wrench> ext_flow_W_;  // velocityLoads of the outward pass, kept for the re-acceleration
};

}  // namespace castor::theory
