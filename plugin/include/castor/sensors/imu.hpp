#pragma once
// A strapdown IMU fixed to the body: what its gyroscope and accelerometer read, as pure functions
// of the body's motion, and a sampled sensor with seeded noise (docs/physics.md 4.8).
//
// Frames: W world (z up), B body, S sensor. The sensor sits at p_BoS_B (from the body frame origin
// Bo, body axes) with orientation R_BS. With a_Bo_W the acceleration of Bo, omega_B and alpha_B the
// body's angular velocity and acceleration (body axes; alpha_B = d(omega_B)/dt, the same in B and
// W because omega x omega = 0), the sensor point accelerates at
//   a_S_W = a_Bo_W + R_WB (alpha_B x p + omega_B x (omega_B x p))      (tangential, centripetal)
// and the accelerometer measures the specific force, acceleration minus gravity (Groves 2013,
// Principles of GNSS, Inertial, and Multisensor Integrated Navigation Systems, sec. 2.4.7):
//   f_S = R_SB R_BW (a_S_W - g_W)
// so a sensor at rest reads +|g| along the world's up. The gyroscope reads omega_S = R_SB omega_B.

#include <cstdint>
#include <vector>

#include "castor/core/types.hpp"
#include "castor/sensors/noise.hpp"
#include "castor/sensors/sensor_specs.hpp"

namespace castor::sensors {

/// The body's motion at one instant, as the IMU needs it.
struct BodyMotion {
  Mat3 R_WB = Mat3::Identity();
  Vec3 a_Bo_W = Vec3::Zero();   // m/s^2, acceleration of the body frame origin, world axes
  Vec3 omega_B = Vec3::Zero();  // rad/s, body axes
  Vec3 alpha_B = Vec3::Zero();  // rad/s^2, body axes
};

struct ImuReading {
  Vec3 gyro_radps_S = Vec3::Zero();
  Vec3 specific_force_mps2_S = Vec3::Zero();
};

/// What an ideal (noise-free) IMU reads.
ImuReading idealImuReading(const ImuMount& mount, const BodyMotion& motion, const Vec3& g_W);

/// A sampled IMU: sample(t) takes a new noisy reading when t has reached the next sample time and
/// otherwise returns the last one (zero-order hold), so it can be called every simulation step.
/// Six independent noise streams (gyro x y z, accelerometer x y z) are seeded from `seed`.
class Imu {
 public:
  explicit Imu(const ImuSpec& spec);
  const ImuReading& sample(double t_s, const BodyMotion& motion, const Vec3& g_W);
  /// True if sample(t_s, ...) would take a new reading (so a caller can skip computing the motion).
  bool due(double t_s) const;
  const ImuReading& last() const { return last_; }
  const ImuSpec& spec() const { return spec_; }

 private:
  ImuSpec spec_;
  std::vector<AxisNoise> noise_;  // gyro x y z, accel x y z
  long next_index_ = 0;           // index of the next sample, at next_index_ / rate_hz
  ImuReading last_;
};

/// Depth of a point below a reference surface at world height surface_z_m (z up), m; what a
/// pressure sensor reads, (p - p_surface) / (rho g), in water of uniform density.
inline double depthBelowSurface_m(const Vec3& p_WQ, double surface_z_m) { return surface_z_m - p_WQ.z(); }

/// A sampled depth sensor with white noise, held between samples like Imu.
class DepthSensor {
 public:
  explicit DepthSensor(const DepthSpec& spec);
  double sample(double t_s, const Vec3& p_Bo_W, const Mat3& R_WB);
  bool due(double t_s) const;
  double last() const { return last_m_; }

 private:
  DepthSpec spec_;
  GaussianSource noise_;
  long next_index_ = 0;
  double last_m_ = 0.0;
};

}  // namespace castor::sensors
