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

namespace {

std::vector<int> parentLinks(const robot::RobotModel& m) {
  std::vector<int> p;
  for (const auto& j : m.joints) p.push_back(j.parent_link);
  return p;
}

}  // namespace

TheorySimulation::TheorySimulation(const scene::Scene& sc) : TheorySimulation(sc, sc.theory) {}

TheorySimulation::TheorySimulation(const scene::Scene& sc, const scene::TheorySpec& spec, Evaluation evaluation)
    : scene_(sc),
      gait_(sc.makeGait()),
      modulation_(sc.control.enabled()
                      ? std::make_shared<control::ModulationSource>(control::hipJoints(gait_, parentLinks(sc.robot)),
                                                                    sc.gait.frequency_hz, gait_.numLegs())
                      : nullptr),
      dynamics_(sc, spec, gait_),
      evaluation_(evaluation),
      leg_motion_(dynamics_),
      table_(leg_motion_, sc.gait, sc.dt_s, evaluation == Evaluation::tabulated),
      body_frame_(dynamics_) {
  if (modulation_) gait_.attach(modulation_);
  x_.p_W = sc.initial_position_W;
  x_.rpy_rad = Vec3(sc.initial_attitude.roll_rad, sc.initial_attitude.pitch_rad, sc.initial_attitude.yaw_rad);
  if (!sc.fixed_base) x_.v_B = rotationFromEuler(sc.initial_attitude).transpose() * sc.initial_velocity_W;
  x_start_ = x_;
}

void TheorySimulation::step() {
  const double h = scene_.dt_s, t = t_s_;
  const std::int64_t j = 2 * steps_;  // half-step index of t (leg_terms_table.hpp)
  const bool modulated = gait_.modulated();
  auto f = [&](std::int64_t half_step, double ts, const StateVector& xv) {
    Rates r;
    if (evaluation_ == Evaluation::newton_euler) {
      r = dynamics_.evaluate(ts, BodyState::unpack(xv), nullptr);
    } else {
      // A modulated gait is not periodic: its terms are computed afresh (LegTermsTable::fresh).
      const LegTermsTable::View v = modulated ? table_.fresh(ts) : table_.at(half_step, ts);
      r = body_frame_.evaluate(v, ts, BodyState::unpack(xv));
    }
    cfd_extrapolated_ = cfd_extrapolated_ || r.cfd_extrapolated;
    StateVector d;
    d << r.eta_dot, r.nu_dot_B;
    return d;
  };
  const StateVector x0 = x_.pack();
  const StateVector k1 = f(j, t, x0);
  const StateVector k2 = f(j + 1, t + 0.5 * h, x0 + 0.5 * h * k1);
  const StateVector k3 = f(j + 1, t + 0.5 * h, x0 + 0.5 * h * k2);
  const StateVector k4 = f(j + 2, t + h, x0 + h * k3);
  x_start_ = x_;
  t_start_s_ = t;
  x_ = BodyState::unpack(x0 + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4));
  // Time accumulated step by step, as the reference's tick hooks count it, so that samples of
  // the two simulators carry bit-identical times.
  t_s_ += h;
  ++steps_;
  legs_now_valid_ = false;
  legs_start_valid_ = false;
}

io::PostureSample TheorySimulation::posture(const io::PostureSample* previous) const {
  const Mat3 R = rotationFromEuler({x_.rpy_rad.x(), x_.rpy_rad.y(), x_.rpy_rad.z()});
  return io::makePostureSample(t_s_, x_.p_W, R, R * x_.v_B, R * x_.omega_B, previous);
}

const LegOutputs& TheorySimulation::legsAtStepStart() {
  if (!legs_start_valid_) {
    dynamics_.evaluate(t_start_s_, x_start_, &legs_start_);
    legs_start_valid_ = true;
  }
  return legs_start_;
}

const LegOutputs& TheorySimulation::legsNow() {
  if (!legs_now_valid_) {
    rates_now_ = dynamics_.evaluate(t_s_, x_, &legs_now_);
    legs_now_valid_ = true;
  }
  return legs_now_;
}

const Rates& TheorySimulation::ratesNow() {
  legsNow();
  return rates_now_;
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
    msg << "the theory's body angular speed is " << x_.omega_B.norm()
        << " rad/s, above limits.max_angular_speed = " << scene_.limits.max_angular_speed_radps << " rad/s";
    return msg.str();
  }
  return "";
}

}  // namespace castor::theory
