#include "castor/theory/theory_simulation.hpp"

#include <sstream>

#include "castor/core/euler.hpp"

namespace castor::theory {

std::string theoryUnsupported(const scene::Scene& sc) {
  if (!sc.drive.enabled)
    return "drive.enabled = false leaves the reference's joints passive, while the theory prescribes the gait's joint "
           "motion; no theory run";
  return "";
}

TheorySimulation::TheorySimulation(const scene::Scene& sc) : TheorySimulation(sc, sc.theory) {}

TheorySimulation::TheorySimulation(const scene::Scene& sc, const scene::TheorySpec& spec)
    : scene_(sc), gait_(sc.makeGait()), dynamics_(sc, spec, gait_) {
  x_.p_W = sc.initial_position_W;
  x_.rpy_rad = Vec3(sc.initial_attitude.roll_rad, sc.initial_attitude.pitch_rad, sc.initial_attitude.yaw_rad);
  if (!sc.fixed_base) x_.v_B = rotationFromEuler(sc.initial_attitude).transpose() * sc.initial_velocity_W;
  dynamics_.evaluate(0.0, x_, &legs_start_);
}

void TheorySimulation::step() {
  const double h = scene_.dt_s, t = t_s_;
  auto f = [this](double ts, const StateVector& xv, LegOutputs* legs) {
    const Rates r = dynamics_.evaluate(ts, BodyState::unpack(xv), legs);
    cfd_extrapolated_ = cfd_extrapolated_ || r.cfd_extrapolated;
    StateVector d;
    d << r.eta_dot, r.nu_dot_B;
    return d;
  };
  const StateVector x0 = x_.pack();
  const StateVector k1 = f(t, x0, &legs_start_);
  const StateVector k2 = f(t + 0.5 * h, x0 + 0.5 * h * k1, nullptr);
  const StateVector k3 = f(t + 0.5 * h, x0 + 0.5 * h * k2, nullptr);
  const StateVector k4 = f(t + h, x0 + h * k3, nullptr);
  x_ = BodyState::unpack(x0 + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4));
  // Time accumulated step by step, as the reference's tick hooks count it, so that samples of
  // the two simulators carry bit-identical times.
  t_s_ += h;
  legs_now_valid_ = false;
}

io::PostureSample TheorySimulation::posture(const io::PostureSample* previous) const {
  const Mat3 R = rotationFromEuler({x_.rpy_rad.x(), x_.rpy_rad.y(), x_.rpy_rad.z()});
  return io::makePostureSample(t_s_, x_.p_W, R, R * x_.v_B, R * x_.omega_B, previous);
}

const LegOutputs& TheorySimulation::legsNow() {
  if (!legs_now_valid_) {
    dynamics_.evaluate(t_s_, x_, &legs_now_);
    legs_now_valid_ = true;
  }
  return legs_now_;
}

std::string TheorySimulation::divergence() const {
  if (!x_.pack().allFinite()) return "the theory's body state is not finite (NaN or infinity)";
  std::ostringstream msg;
  if (x_.v_B.norm() > scene_.limits.max_speed_mps) {
    msg << "the theory's body speed is " << x_.v_B.norm() << " m/s, above limits.max_speed = " << scene_.limits.max_speed_mps
        << " m/s";
    return msg.str();
  }
  if (x_.omega_B.norm() > scene_.limits.max_angular_speed_radps) {
    msg << "the theory's body angular speed is " << x_.omega_B.norm() << " rad/s, above limits.max_angular_speed = "
        << scene_.limits.max_angular_speed_radps << " rad/s";
    return msg.str();
  }
  return "";
}

}  // namespace castor::theory
