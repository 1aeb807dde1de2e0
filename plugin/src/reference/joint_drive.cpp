#include "castor/reference/joint_drive.hpp"

#include <cmath>
#include <stdexcept>

#include "castor/reference/water.hpp"

namespace castor::reference {

JointDrive::JointDrive(BulletRobot& robot, const gait::Gait& gait, DriveConfig config, const Water* water)
    : robot_(robot), gait_(gait), cfg_(config), water_(water), rnea_(robot.model()) {
  const auto n = static_cast<Eigen::Index>(robot.model().numJoints());
  q_.setZero(n);
  qd_.setZero(n);
  qdd_cmd_.setZero(n);
  pd_.setZero(n);
  tau_.setZero(n);
  error_.setZero(n);
  inertia_.setZero(n);
  offset_cmd_.setZero(n);
  offset_.setZero(n);
  offset_rate_.setZero(n);
  ext_.assign(robot.model().links.size(), Wrench{});
  motion_.resize(robot.model().links.size());
  for (std::size_t i = 0; i < robot.model().links.size(); ++i) {
    R_PL_.push_back(robot.T_LP(static_cast<int>(i)).linear().transpose());
    principal_is_link_.push_back(R_PL_.back() == Mat3::Identity());
  }
  // Diagonal of the fixed-base joint-space inertia at the gait's offsets: M_jj = tau_j for a unit
  // acceleration of joint j alone (only used without feed-forward).
  Eigen::VectorXd q0(n), zero = Eigen::VectorXd::Zero(n);
  for (Eigen::Index j = 0; j < n; ++j) q0[j] = gait.motion(static_cast<std::size_t>(j)).offset_rad;
  for (Eigen::Index j = 0; j < n; ++j) {
    Eigen::VectorXd e = zero;
    e[j] = 1.0;
    rnea_.inverseDynamics(dynamics::BaseMotion{}, q0, zero, e, ext_, Vec3::Zero());
    inertia_[j] = rnea_.torques()[j];
  }
}

void JointDrive::setTargetOffsets(const Eigen::VectorXd& command_rad, double filter_hz) {
  if (command_rad.size() != offset_cmd_.size() || !command_rad.allFinite() || !(filter_hz > 0.0))
    throw std::invalid_argument("JointDrive::setTargetOffsets: one finite offset per joint and a positive filter frequency");
  offset_cmd_ = command_rad;
  offset_w_radps_ = 2.0 * M_PI * filter_hz;
  offsets_on_ = true;
}

void JointDrive::apply(double t_s, double dt_s) {
  const auto n = q_.size();
  const double w = cfg_.omega_radps, z = cfg_.damping_ratio;
  for (Eigen::Index j = 0; j < n; ++j) {
    const int ji = static_cast<int>(j);
    q_[j] = robot_.jointPosition(ji);
    qd_[j] = robot_.jointVelocity(ji);
    gait::JointTarget d = gait_.joint(static_cast<std::size_t>(j), t_s);
    if (offsets_on_) {
      // Semi-implicit Euler on the filter; stable and well damped while w dt << 1 (5 Hz at 1 kHz: 0.03).
      const double wo = offset_w_radps_;
      const double acc = wo * wo * (offset_cmd_[j] - offset_[j]) - 2.0 * wo * offset_rate_[j];
      offset_rate_[j] += acc * dt_s;
      offset_[j] += offset_rate_[j] * dt_s;
      d.q_rad += offset_[j];
      d.qd_radps += offset_rate_[j];
      d.qdd_radps2 += acc;
    }
    const double e = d.q_rad - q_[j], ed = d.qd_radps - qd_[j];
    error_[j] = std::abs(e);
    max_error_ = std::max(max_error_, error_[j]);
    pd_[j] = w * w * e + 2.0 * z * w * ed;
    qdd_cmd_[j] = d.qdd_radps2 + pd_[j];
  }
  if (cfg_.feedforward) {
    const std::vector<LinkState>& states = robot_.currentLinkStates();
    for (std::size_t i = 0; i < motion_.size(); ++i) {
      const LinkState& s = states[i];
      dynamics::LinkMotion& m = motion_[i];
      m.R_WL = principal_is_link_[i] ? s.R_WP : Mat3(s.R_WP * R_PL_[i]);
      m.p_com_W = s.p_WPo;
      m.v_com_W = s.v_W;
      m.omega_W = s.omega_W;
    }
    // The base's acceleration is left out (the root's origin is taken as unaccelerated): fed
    // back from the previous step it closes a loop through the legs' reaction on the body that is
    // unstable for legs swept back (measured: divergence within 0.1 s at a hip offset of 30 deg);
    // without it the PD absorbs the difference and tracking stays below 1e-3 rad.
    if (water_) ext_ = water_->wrenches_W();
    rnea_.inverseDynamics(motion_, qd_, qdd_cmd_, Vec3::Zero(), Vec3::Zero(), ext_, cfg_.gravity_W);
    for (Eigen::Index j = 0; j < n; ++j) tau_[j] = rnea_.joints()[static_cast<std::size_t>(j)].torque_Nm;
  } else {
    tau_ = inertia_.cwiseProduct(pd_);
  }
  for (Eigen::Index j = 0; j < n; ++j) robot_.addJointTorque(static_cast<int>(j), tau_[j]);
}

}  // namespace castor::reference
