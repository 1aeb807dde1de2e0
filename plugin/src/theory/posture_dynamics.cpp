#include "castor/theory/posture_dynamics.hpp"

#include <Eigen/LU>

#include "castor/core/euler.hpp"
#include "castor/robot/kinematics.hpp"
#include "castor/theory/paper_mass_matrix.hpp"
#include "castor/theory/posture_kinematics.hpp"
#include "spatial.hpp"

namespace castor::theory {

namespace {

using spatial::toWorldAxes;
using spatial::transportToOrigin;

robot::RobotModel theoryModel(const robot::RobotModel& m, const scene::TheorySpec& spec) {
  robot::RobotModel out = m;
  if (spec.point_masses)
    for (std::size_t i = 1; i < out.links.size(); ++i) out.links[i].inertial.inertia_com_L.setZero();
  return out;
}

}  // namespace

PostureDynamics::PostureDynamics(const scene::Scene& sc, const scene::TheorySpec& spec, const gait::Gait& gait)
    : spec_(spec),
      model_(theoryModel(sc.robot, spec)),
      gait_(gait),
      loads_(sc, spec, gait, model_),
      ne_(model_),
      fixed_base_(sc.fixed_base) {
  using MM = scene::TheorySpec::MassMatrix;
  if (spec.mass_matrix == MM::paper_full) M_paper_B_ = paperMassMatrixFull();
  if (spec.mass_matrix == MM::paper_diagonal) M_paper_B_ = paperMassMatrixDiagonal();
  if (sc.added_mass) M_added_B_ = sc.body.added_mass.asDiagonal();
  const auto n = static_cast<Eigen::Index>(model_.numJoints());
  q_.setZero(n);
  qd_.setZero(n);
  qdd_.setZero(n);
}

void PostureDynamics::jointTargets(double t_s) {
  // Everything here depends on time only; RK4 evaluates stages 2 and 3 at the same time, and
  // stage 4 at the next step's stage 1 time.
  if (t_s == targets_t_s_ && !gait_.modulated()) return;  // a modulated gait moves between steps
  targets_t_s_ = t_s;
  crb_valid_ = false;
  for (Eigen::Index j = 0; j < q_.size(); ++j) {
    const gait::JointTarget d = gait_.joint(static_cast<std::size_t>(j), t_s);
    q_[j] = d.q_rad;
    qd_[j] = d.qd_radps;
    qdd_[j] = d.qdd_radps2;
  }
}

void PostureDynamics::compositeInertiaFromPass(const robot::Pose& T_W_root) {
  // The legs' inertia at q_, from the link poses the outward pass just computed (in the root frame).
  if (crb_valid_ || spec_.mass_matrix != scene::TheorySpec::MassMatrix::urdf) return;
  const robot::Pose T_root_W = T_W_root.inverse(Eigen::Isometry);
  poses_root_.resize(ne_.links().size());
  for (std::size_t i = 0; i < poses_root_.size(); ++i) poses_root_[i] = T_root_W * ne_.links()[i].T_WL;
  crb_root_ = robot::compositeRigidBodyMatrix(model_, poses_root_, Vec3::Zero());
  crb_valid_ = true;
}

dynamics::BaseMotion PostureDynamics::legsBase(const BodyState& x, const Mat3& R_WB) const {
  dynamics::BaseMotion base;
  base.T_W_root.linear() = R_WB;
  base.T_W_root.translation() = x.p_WBo;
  if (fixed_base_) return base;  // the body is held: the legs see a still base
  const Vec3 omega_W = R_WB * x.omega_B;
  if (spec_.body_motion_feedback) {
    base.v_W = R_WB * x.v_B;
    base.omega_W = omega_W;
  } else {
    // (3-1)...(3-3): omega_0 = 0, omega_0' = 0, v_0 = [v_c0 0 0] with v_c0 the centre of
    // mass's forward speed; the legs then see neither the body's rotation nor its sway.
    const Vec3 v_com_W = R_WB * x.v_B + omega_W.cross(R_WB * model_.links[0].inertial.com_L);
    base.v_W = R_WB.col(0) * R_WB.col(0).dot(v_com_W);
  }
  return base;
}

void PostureDynamics::legOutputs(double t_s, const BodyState& x, const Vec6& accel_W, LegOutputs& legs) {
  const Mat3 R = rotationFromEuler({x.rpy_rad.x(), x.rpy_rad.y(), x.rpy_rad.z()});
  jointTargets(t_s);
  dynamics::BaseMotion base = legsBase(x, R);
  if (!fixed_base_ && spec_.body_motion_feedback) {
    base.a_W = accel_W.head<3>();
    base.alpha_W = accel_W.tail<3>();
  }
  ne_.kinematics(base, q_, qd_, qdd_);
  loads_.limbLoads(t_s, ne_.links(), ext_W_);
  ne_.forces(ext_W_, loads_.gravity_W());
  fillLegOutputs(R, legs);
}

Mat6 PostureDynamics::massMatrix_W(const Mat3& R_WB, const Eigen::VectorXd& q) const {
  return massMatrixFromComposite_W(R_WB, spec_.mass_matrix == scene::TheorySpec::MassMatrix::urdf
                                             ? robot::compositeRigidBodyMatrix(model_, q, Vec3::Zero())
                                             : Mat6::Zero());
}

Mat6 PostureDynamics::massMatrix_W(const Mat3& R_WB, const Eigen::VectorXd& q, double t_s) const {
  Mat6 M = massMatrix_W(R_WB, q);
  if (loads_.footMasses().empty()) return M;
  dynamics::NewtonEuler ne(model_);
  dynamics::BaseMotion base;
  base.T_W_root.linear() = R_WB;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(q.size());
  ne.kinematics(base, q, zero, zero);
  return M + loads_.footAddedMassMatrix_W(t_s, ne.links(), Vec3::Zero());
}

Mat6 PostureDynamics::massMatrixFromComposite_W(const Mat3& R_WB, const Mat6& crb_root) const {
  const Vec3 c_W = R_WB * model_.links[0].inertial.com_L;
  const Mat6 added_O = transportToOrigin(toWorldAxes(M_added_B_, R_WB), c_W);
  if (spec_.mass_matrix == scene::TheorySpec::MassMatrix::urdf) return toWorldAxes(crb_root, R_WB) + added_O;
  // The paper's M_RB is the whole robot's, about the (body's) centre of mass.
  return transportToOrigin(toWorldAxes(M_paper_B_, R_WB), c_W) + added_O;
}

Rates PostureDynamics::evaluate(double t_s, const BodyState& x, LegOutputs* legs) {
  Rates rates;
  const Mat3 R = rotationFromEuler({x.rpy_rad.x(), x.rpy_rad.y(), x.rpy_rad.z()});
  const robot::Inertial& body = model_.links[0].inertial;
  const Vec3 c_W = R * body.com_L;  // origin -> body centre of mass
  const Vec3 omega_W = R * x.omega_B;
  const Vec3 v_com_W = R * x.v_B + omega_W.cross(c_W);

  jointTargets(t_s);
  dynamics::BaseMotion base = legsBase(x, R);
  // Outward pass for the link velocities the force laws need, then the full recursion with the
  // base acceleration set to zero: W_hip(0).
  ne_.kinematics(base, q_, qd_, qdd_);
  compositeInertiaFromPass(base.T_W_root);
  loads_.velocityLoads(t_s, ne_.links(), ext_W_);
  const bool reaccelerate = legs && !fixed_base_ && spec_.body_motion_feedback;
  if (reaccelerate && !loads_.footMasses().empty()) ext_flow_W_ = ext_W_;  // the webs' added mass is redone there
  loads_.addAccelerationLoads(t_s, ne_.links(), ext_W_);
  ne_.forces(ext_W_, loads_.gravity_W());

  if (!fixed_base_) {
    const Wrench hip = ne_.wrenchOnRootFromChildren();  // about the body's centre of mass
    const ExternalLoads::BodyLoad load = loads_.bodyLoad(t_s, R, x.p_WBo + c_W, v_com_W, omega_W);
    rates.cfd_extrapolated = load.cfd_extrapolated;
    Vec3 F = hip.force_N + load.wrench_W.force_N;
    Vec3 M_com = hip.moment_Nm + load.wrench_W.moment_Nm;
    // Velocity-product terms of the body link and of its added mass, at the centre of mass.
    const Vec3 a_com_bias = omega_W.cross(omega_W.cross(c_W));
    const Mat3 M_At_W = R * M_added_B_.topLeftCorner<3, 3>() * R.transpose();
    const Mat3 I_W = R * (body.inertia_com_L + M_added_B_.bottomRightCorner<3, 3>()) * R.transpose();
    F -= body.mass_kg * a_com_bias + M_At_W * a_com_bias;
    M_com -= omega_W.cross(I_W * omega_W);
    Vec6 W;  // about the body frame origin
    W << F, M_com + c_W.cross(F);
    Mat6 M_W = massMatrixFromComposite_W(R, crb_root_);
    if (!loads_.footMasses().empty()) M_W += loads_.footAddedMassMatrix_W(t_s, ne_.links(), x.p_WBo);
    rates.accel_W = M_W.partialPivLu().solve(W);
    rates.nu_dot_B.head<3>() = R.transpose() * rates.accel_W.head<3>() - x.omega_B.cross(x.v_B);
    rates.nu_dot_B.tail<3>() = R.transpose() * rates.accel_W.tail<3>();
    Vec6 nu;
    nu << x.v_B, x.omega_B;
    rates.eta_dot = postureRate(spec_.kinematics, x.rpy_rad, nu);
  }

  if (legs) {
    if (reaccelerate) {
      // The legs ride on the body's actual acceleration; their loads depend on velocities only.
      base.a_W = rates.accel_W.head<3>();
      base.alpha_W = rates.accel_W.tail<3>();
      ne_.reaccelerate(base, qd_, qdd_);
      // The webs' added-mass force follows the feet's acceleration, now with the body's.
      if (!loads_.footMasses().empty()) {
        ext_W_ = ext_flow_W_;
        loads_.addAccelerationLoads(t_s, ne_.links(), ext_W_);
      }
      ne_.forces(ext_W_, loads_.gravity_W());
    }
    fillLegOutputs(R, *legs);
  }
  return rates;
}

void PostureDynamics::fillLegOutputs(const Mat3& R_WB, LegOutputs& legs) const {
  legs.torque_Nm = ne_.torques();
  legs.qd_radps = qd_;
  legs.root_joints.clear();
  legs.hip_on_body_B.clear();
  legs.hips_on_body_B = Wrench{};
  const Vec3 p_com_W = ne_.links()[0].p_com_W;
  for (std::size_t i = 0; i < model_.joints.size(); ++i) {
    if (model_.joints[i].parent_link != 0) continue;
    const dynamics::JointWrench& jw = ne_.joints()[i];
    // The body pushes on the leg with (force_W, moment_W about the joint); the leg pushes back
    // with the negative, here moved to the body's centre of mass (P x F, physics.md 5 on 3-35).
    Wrench on_body;
    on_body.force_N = -(R_WB.transpose() * jw.force_W);
    on_body.moment_Nm = -(R_WB.transpose() * (jw.moment_W + (jw.origin_W - p_com_W).cross(jw.force_W)));
    legs.root_joints.push_back(static_cast<int>(i));
    legs.hip_on_body_B.push_back(on_body);
    legs.hips_on_body_B += on_body;
  }
}

}  // namespace castor::theory
