#pragma once
// The sensors a scene mounts on the body ([sensors.imu], [sensors.depth]; physics.md 4.8), as one
// set that a simulator samples after each of its steps and that writes its held readings into an
// output row. The models are imu.hpp's pure functions; this only wires them to a body's state.

#include <optional>
#include <string>
#include <vector>

#include "castor/sensors/imu.hpp"

namespace castor::sensors {

/// The body frame's motion over the last step from its state at the step's start (v0, omega0)
/// and end (v1, omega1, R_WB), world axes: a = (v1 - v0) / dt, alpha = (omega1 - omega0) / dt.
/// For a semi-implicit Euler step (v1 = v0 + a dt, Bullet's) this is exactly the acceleration the
/// step applied, not an approximation of it (physics.md 4.8).
BodyMotion motionOverStep(const Mat3& R_WB, const Vec3& v0_Bo_W, const Vec3& v1_Bo_W, const Vec3& omega0_W, const Vec3& omega1_W,
                          double dt_s);

class SensorSet {
 public:
  SensorSet(const SensorSetSpec& spec, const Vec3& g_W);

  /// The output columns, in the order write() fills them: imu_gyro_{x,y,z}_radps,
  /// imu_acc_{x,y,z}_mps2 (sensor axes) if an IMU is mounted, depth_m if a depth sensor is.
  static std::vector<std::string> columns(const SensorSetSpec& spec);
  std::size_t size() const { return n_columns_; }

  /// True if some sensor takes a new reading at t_s (the caller may then compute the motion).
  bool due(double t_s) const;
  /// Offers the body's state at t_s to every sensor; each one due takes a reading, the others
  /// hold theirs (zero-order hold). p_Bo_W: the body frame origin; motion.R_WB its attitude.
  void sample(double t_s, const Vec3& p_Bo_W, const BodyMotion& motion);

  /// Writes the held readings into out[0 .. size()).
  void write(double* out) const;
  const Imu* imu() const { return imu_ ? &*imu_ : nullptr; }
  const DepthSensor* depth() const { return depth_ ? &*depth_ : nullptr; }

 private:
  std::optional<Imu> imu_;
  std::optional<DepthSensor> depth_;
  Vec3 g_W_;
  std::size_t n_columns_ = 0;
};

}  // namespace castor::sensors
