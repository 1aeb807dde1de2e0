#pragma once
// What a scene's [sensors.imu] and [sensors.depth] tables mount (docs/physics.md 4.8): the
// sensors' places, rates, noise and seeds. The models that sample them are sensors/imu.hpp's and
// sensors/noise.hpp's; sensors/sensor_set.hpp wires them to a body.

#include <cstdint>
#include <optional>

#include "castor/core/types.hpp"

namespace castor::sensors {

/// One axis of an inertial sensor's error: white noise of density `density` (units/sqrt(Hz))
/// sampled at `rate_hz`, so each sample has standard deviation density * sqrt(rate_hz), plus a
/// bias that wanders as a first-order Gauss-Markov process with stationary standard deviation
/// `bias_instability` (units) and correlation time `bias_time_s` (the usual way to give a
/// simulated sensor the flat part of its Allan deviation).
struct AxisNoiseSpec {
  double density = 0.0;           // units / sqrt(Hz)
  double bias_instability = 0.0;  // units (stationary standard deviation of the bias)
  double bias_time_s = 100.0;     // s, correlation time of the bias
};

/// Where the IMU sits on the body.
struct ImuMount {
  Vec3 p_BoS_B = Vec3::Zero();   // m, sensor position from the body frame origin, body axes
  Mat3 R_BS = Mat3::Identity();  // sensor axes in body axes
};

struct ImuSpec {
  ImuMount mount;
  double rate_hz = 100.0;  // samples per second; readings are held between samples
  AxisNoiseSpec gyro;      // rad/s/sqrt(Hz), rad/s
  AxisNoiseSpec accel;     // m/s^2/sqrt(Hz), m/s^2
  std::uint64_t seed = 1;
};

/// The IMU a scene's [sensors.imu] mounts where it gives no values: of the order of a consumer
/// MEMS IMU (gyro 0.014 deg/s/sqrt(Hz) = 2.4e-4 rad/s/sqrt(Hz), bias instability 4 deg/h; an
/// accelerometer of 175 ug/sqrt(Hz) and 40 ug), both biases correlated over 100 s.
ImuSpec consumerMemsImu();

struct DepthSpec {
  Vec3 p_BoS_B = Vec3::Zero();  // m, sensor position from the body frame origin, body axes
  double surface_z_m = 0.0;     // world height of the reference surface
  double rate_hz = 10.0;
  double noise_m = 0.0;  // standard deviation of each sample's white noise, m
  std::uint64_t seed = 2;
};

/// The depth sensor a scene's [sensors.depth] mounts where it gives no values: a 30-bar pressure
/// sensor, whose 0.2 mbar resolution is 2 mm of water, read at 10 Hz.
DepthSpec pressureDepthSensor();

/// Which sensors are mounted; an absent one is off (no columns, nothing sampled).
struct SensorSetSpec {
  std::optional<ImuSpec> imu;
  std::optional<DepthSpec> depth;
  bool any() const { return imu.has_value() || depth.has_value(); }
};

}  // namespace castor::sensors
