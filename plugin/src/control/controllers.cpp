#include "castor/control/controllers.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

#include "castor/core/euler.hpp"

namespace castor::control {

PidGains defaultGains(ControllerType t) {
  switch (t) {
    // Tuned on the shipped disturbance scenes (README): heading_hold on the cross current, pitch_hold in the gust.
    case ControllerType::heading_hold: return {2.0, 0.5, 1.0, 0.3};
    case ControllerType::pitch_hold: return {4.0, 0.5, 2.0, 0.3};
    case ControllerType::depth_hold: return {1.0, 0.1, 2.0, 0.3};
    default: return {8.0, 1.0, 2.0, 0.3};
  }
}

const char* controllerName(ControllerType t) {
  switch (t) {
    case ControllerType::none: return "none";
    case ControllerType::heading_hold: return "heading_hold";
    case ControllerType::pitch_hold: return "pitch_hold";
    case ControllerType::depth_hold: return "depth_hold";
    case ControllerType::external: return "external";
  }
  return "?";
}

double Pid::update(double error, double measurement, double dt) {
  const double lim = g_.output_limit;
  const double d_meas = first_ ? 0.0 : (measurement - last_measurement_) / dt;
  first_ = false;
  last_measurement_ = measurement;
  const double p = g_.kp * error, d = -g_.kd * d_meas;
  const double candidate = integral_ + g_.ki * error * dt;
  const double unsat = p + candidate + d;
  // Conditional integration: no growth that would push a saturated output further.
  const bool pushes = (unsat > lim && error * g_.ki > 0.0) || (unsat < -lim && error * g_.ki < 0.0);
  if (!pushes) integral_ = std::clamp(candidate, -lim, lim);
  return std::clamp(p + integral_ + d, -lim, lim);
}

void AttitudeEstimator::update(const Vec3& gyro_B, const Vec3& f_B, double dt) {
  // Tilt from the specific force: at rest it is g along the world's up, in body axes.
  const double roll_acc = std::atan2(f_B.y(), f_B.z());
  const double pitch_acc = std::atan2(-f_B.x(), std::hypot(f_B.y(), f_B.z()));
  if (first_) {
    R_WB_ = rotationFromEuler({roll_acc, pitch_acc, 0.0});
    rpy_ = Vec3(roll_acc, pitch_acc, 0.0);
    first_ = false;
    return;
  }
  // The attitude itself is integrated (R <- R exp([w dt]x)), not its Euler angles: with the
  // stroke's +-12 deg yaw and its roll, first-order Euler-rate integration rectifies the coupled
  // oscillations into a pitch drift (measured on the gust scene's reference IMU record at 100 Hz:
  // 7.4 deg in 40 s, against 0.06 deg for the rotation).
  const Vec3 phi = gyro_B * dt;
  const double th = phi.norm();
  if (th > 0.0) R_WB_ = R_WB_ * Eigen::AngleAxisd(th, phi / th).toRotationMatrix();
  const EulerZYX e = eulerFromRotation(R_WB_);
  const double k = std::min(1.0, dt / tau_s_);
  const EulerZYX corrected{e.roll_rad + k * (roll_acc - e.roll_rad), e.pitch_rad + k * (pitch_acc - e.pitch_rad), e.yaw_rad};
  R_WB_ = rotationFromEuler(corrected);
  rpy_ = Vec3(corrected.roll_rad, corrected.pitch_rad, unwrapNear(corrected.yaw_rad, rpy_.z()));
}

double MovingAverage::add(double x) {
  window_.push_back(x);
  sum_ += x;
  if (window_.size() > n_) {
    sum_ -= window_.front();
    window_.pop_front();
  }
  return sum_ / static_cast<double>(window_.size());
}

namespace {

// What every shipped controller shares: the estimate of the quantity it holds, its cycle
// average, the setpoint (the first estimate unless the scene gives one) and the PID.
class HoldController : public Controller {
 public:
  HoldController(const ControlSpec& spec, double f0_hz)
      : spec_(spec),
        pid_(spec.pid),
        average_(static_cast<std::size_t>(std::max(1.0, std::round(spec.rate_hz / f0_hz)))),
        estimator_(spec.tilt_time_constant_s),
        dt_s_(1.0 / spec.rate_hz) {}

  GaitModulation update(double t_s, const SensorReadings& r) override {
    const double raw = measure(r);
    const double y = spec_.cycle_average ? average_.add(raw) : raw;
    if (!have_setpoint_) {
      setpoint_ = spec_.setpoint_given ? spec_.setpoint : raw;
      have_setpoint_ = true;
    }
    (void)t_s;
    return modulation(pid_.update(errorSign() * (setpoint_ - y), errorSign() * y, dt_s_));
  }

 protected:
  // The estimated quantity now.
  virtual double measure(const SensorReadings& r) = 0;
  // The modulation for PID output u.
  virtual GaitModulation modulation(double u) const = 0;
  // +1: u grows as the quantity falls below the setpoint; -1 the other way.
  virtual double errorSign() const { return 1.0; }

  // Attitude: the true one with ideal sensors, else the IMU's estimate.
  Vec3 attitude(const SensorReadings& r) {
    if (r.rpy_rad) {
      Vec3 a = *r.rpy_rad;
      if (have_yaw_) a.z() = unwrapNear(a.z(), last_yaw_);
      last_yaw_ = a.z();
      have_yaw_ = true;
      return a;
    }
    estimator_.update(r.gyro_radps_B.value_or(Vec3::Zero()), r.specific_force_mps2_B.value_or(Vec3(0, 0, 9.81)), dt_s_);
    return estimator_.rpy();
  }

  ControlSpec spec_;
  Pid pid_;
  MovingAverage average_;
  AttitudeEstimator estimator_;
  double dt_s_;
  double setpoint_ = 0.0;
  bool have_setpoint_ = false;
  double last_yaw_ = 0.0;
  bool have_yaw_ = false;
};

// Index of the leg called `name`, or -1.
int legNamed(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

// Yaw positive turns left (about world +z): a stronger right stroke turns the body left, so a
// heading below the setpoint (u > 0) strengthens the right leg. It steers by one left and one
// right leg, so the gait must have exactly those two.
class HeadingHold : public HoldController {
 public:
  HeadingHold(const ControlSpec& spec, double f0_hz)
      : HoldController(spec, f0_hz), left_(legNamed(spec.leg_names, "left")), right_(legNamed(spec.leg_names, "right")) {
    if (spec.leg_names.size() != 2 || left_ < 0 || right_ < 0)
      throw std::invalid_argument("heading_hold steers by the amplitudes of two legs named \"left\" and \"right\"");
  }

 protected:
  double measure(const SensorReadings& r) override { return attitude(r).z(); }
  GaitModulation modulation(double u) const override {
    GaitModulation m = GaitModulation::identity(2);
    m.amplitude_scale[static_cast<std::size_t>(left_)] = 1.0 - u;
    m.amplitude_scale[static_cast<std::size_t>(right_)] = 1.0 + u;
    return m;
  }

 private:
  int left_, right_;
};

// Sweeping both hind hips back (positive bias) pitches the body nose up (negative pitch, REP-103)
// and sends it deeper (measured: +0.3 rad of bias holds -12.5 deg): a pitch below the setpoint
// (u > 0) wants a negative bias.
class PitchHold : public HoldController {
 public:
  using HoldController::HoldController;

 protected:
  double measure(const SensorReadings& r) override { return attitude(r).y(); }
  GaitModulation modulation(double u) const override {
    GaitModulation m = GaitModulation::identity(spec_.leg_names.size());
    m.hip_bias_rad.assign(spec_.leg_names.size(), -u);
    return m;
  }
};

class DepthHold : public HoldController {
 public:
  using HoldController::HoldController;

 protected:
  double measure(const SensorReadings& r) override { return r.depth_m.value_or(0.0); }
  // Too deep (u > 0): sweep the hips forward (negative bias), which sends the robot up.
  GaitModulation modulation(double u) const override {
    GaitModulation m = GaitModulation::identity(spec_.leg_names.size());
    m.hip_bias_rad.assign(spec_.leg_names.size(), -u);
    return m;
  }
  // Deeper than wanted is a positive depth error.
  double errorSign() const override { return -1.0; }
};

}  // namespace

std::unique_ptr<Controller> makeController(const ControlSpec& spec, double f0_hz) {
  switch (spec.type) {
    case ControllerType::none: return nullptr;
    case ControllerType::heading_hold: return std::make_unique<HeadingHold>(spec, f0_hz);
    case ControllerType::pitch_hold: return std::make_unique<PitchHold>(spec, f0_hz);
    case ControllerType::depth_hold: return std::make_unique<DepthHold>(spec, f0_hz);
    case ControllerType::external: return nullptr;  // the program running the scene supplies it
  }
  return nullptr;
}

ControlLoop::ControlLoop(const ControlSpec& spec, std::unique_ptr<Controller> controller, double f0_hz,
                         std::shared_ptr<ModulationSource> source)
    : spec_(spec),
      controller_(std::move(controller)),
      filter_(spec.limits, f0_hz, spec.leg_names.size()),
      source_(std::move(source)) {}

bool ControlLoop::due(double t_s) const {
  // Tick k at k / rate; the half-step tolerance keeps accumulated time's round-off from skipping one.
  return t_s + 1e-9 >= static_cast<double>(ticks_) / spec_.rate_hz;
}

void ControlLoop::advance(double t_s, double dt_s, const SensorReadings& r) {
  filter_.step(dt_s);
  if (controller_ && due(t_s)) {
    filter_.command(controller_->update(t_s, r));
    ++ticks_;
  }
  if (source_) source_->set(filter_.state());
}

std::vector<std::string> ControlLoop::columns(const std::vector<std::string>& leg_names) {
  std::vector<std::string> cols;
  for (const std::string& leg : leg_names) cols.push_back("cmd_amplitude_" + leg);
  for (const std::string& leg : leg_names) cols.push_back("cmd_hip_bias_" + leg + "_rad");
  cols.push_back("cmd_phase_offset_rad");
  cols.push_back("cmd_frequency_hz");
  return cols;
}

void ControlLoop::write(double* out) const {
  const GaitModulation& c = filter_.commanded();
  for (double a : c.amplitude_scale) *out++ = a;
  for (double b : c.hip_bias_rad) *out++ = b;
  out[0] = c.phase_offset_rad;
  out[1] = c.frequency_hz;
}

}  // namespace castor::control
