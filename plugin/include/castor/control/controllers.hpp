#pragma once
// The shipped controllers (docs/physics.md §4.9) and the loop that runs one beside a simulator.
//   heading_hold  cycle-averaged yaw error -> left/right amplitude difference (legs "left" and
//                 "right" only: the scene loader rejects it for other legs)
//   pitch_hold    cycle-averaged pitch error -> every leg's hip offset bias
//   depth_hold    cycle-averaged depth error -> every leg's hip offset bias
// Each is a PID on the estimate from the sensors: attitude by integrating the gyro's Euler rates,
// roll and pitch pulled towards the accelerometer's tilt (a complementary filter), depth from the
// pressure sensor. The alternate gait swings yaw +-12 deg at the stroke frequency, far more than
// the drift to be corrected: the error is averaged over the last gait period first, so the
// controller answers the drift and not the stroke.

#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "castor/control/control_spec.hpp"
#include "castor/control/controller.hpp"

namespace castor::control {

/// PID with output limits and anti-windup: the integral term is clamped to the output limit and
/// does not grow while the output is saturated in the error's direction. Derivative on the
/// measurement, so a setpoint change does not kick.
class Pid {
 public:
  explicit Pid(const PidGains& g) : g_(g) {}
  /// error = setpoint - measurement; dt > 0.
  double update(double error, double measurement, double dt_s);
  double integral() const { return integral_; }

 private:
  PidGains g_;
  double integral_ = 0.0;  // ki * integral of the error (already in output units)
  double last_measurement_ = 0.0;
  bool first_ = true;
};

/// Roll, pitch and yaw from the IMU: the gyro's rotation integrated, roll and pitch pulled
/// towards the accelerometer's tilt with time constant tau (yaw has no absolute reference).
class AttitudeEstimator {
 public:
  explicit AttitudeEstimator(double tau_s) : tau_s_(tau_s) {}
  void update(const Vec3& gyro_B, const Vec3& specific_force_B, double dt_s);
  /// Yaw is unwrapped (continuous), rad.
  const Vec3& rpy() const { return rpy_; }

 private:
  double tau_s_;
  Mat3 R_WB_ = Mat3::Identity();
  Vec3 rpy_ = Vec3::Zero();
  bool first_ = true;
};

/// Mean of the last n samples (fewer at the start).
class MovingAverage {
 public:
  explicit MovingAverage(std::size_t n) : n_(n > 0 ? n : 1) {}
  double add(double x);

 private:
  std::size_t n_;
  std::deque<double> window_;
  double sum_ = 0.0;
};

/// The controller the spec names; null for type none and external. Its commands have one entry
/// per leg of spec.leg_names; heading_hold needs legs named "left" and "right" (std::invalid_argument).
std::unique_ptr<Controller> makeController(const ControlSpec& spec, double gait_frequency_hz);

/// Runs a controller beside one simulator: after each step, steps the modulation's filter, calls
/// the controller when a control tick is due and hands the smoothed state to the gait.
class ControlLoop {
 public:
  ControlLoop(const ControlSpec& spec, std::unique_ptr<Controller> controller, double gait_frequency_hz,
              std::shared_ptr<ModulationSource> source);
  bool due(double t_s) const;
  /// t_s: the time after the step just taken; readings: what the controller sees then.
  void advance(double t_s, double dt_s, const SensorReadings& readings);
  const GaitModulation& commanded() const { return filter_.commanded(); }
  const ModulationState& state() const { return filter_.state(); }

  /// Output columns: the bounded command of each channel, the per-leg ones for each leg by name
  /// (cmd_amplitude_NAME ..., cmd_hip_bias_NAME_rad ..., cmd_phase_offset_rad, cmd_frequency_hz).
  static std::vector<std::string> columns(const std::vector<std::string>& leg_names);
  static std::size_t numColumns(std::size_t legs) { return 2 * legs + 2; }
  /// This loop's number of columns.
  std::size_t size() const { return numColumns(spec_.leg_names.size()); }
  void write(double* out) const;

 private:
  ControlSpec spec_;
  std::unique_ptr<Controller> controller_;
  ModulationFilter filter_;
  std::shared_ptr<ModulationSource> source_;
  long ticks_ = 0;
};

}  // namespace castor::control
