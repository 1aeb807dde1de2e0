#pragma once
// The closed-loop controller interface (docs/physics.md §4.9). A simulator calls update() at the
// scene's [control] rate_hz with what its sensors read (or, with [control] ideal_sensors = true,
// the true state in the same fields) and smooths the returned modulation (gait_modulation.hpp)
// into the gait. A user's controller is a class implementing update().

#include <optional>

#include "castor/control/gait_modulation.hpp"
#include "castor/core/types.hpp"

namespace castor::control {

/// What a controller sees at one control instant. An absent sensor is an empty optional.
struct SensorReadings {
  double t_s = 0.0;
  std::optional<Vec3> gyro_radps_B;           // IMU body rates, turned into body axes
  std::optional<Vec3> specific_force_mps2_B;  // IMU specific force, body axes
  std::optional<double> depth_m;              // depth sensor, positive down from the surface
  /// Only with ideal_sensors: the true attitude (roll, pitch, yaw), rad.
  std::optional<Vec3> rpy_rad;
};

class Controller {
 public:
  virtual ~Controller() = default;
  /// The modulation wanted from now until the next call (bounded and smoothed by the caller).
  virtual GaitModulation update(double t_s, const SensorReadings& readings) = 0;
};

}  // namespace castor::control
