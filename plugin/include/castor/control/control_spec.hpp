#pragma once
// The scene's [control] table (docs/physics.md §4.9): which controller runs, how often, on what
// readings, its gains and the modulation's bounds and slew rates.

#include <string>
#include <vector>

#include "castor/control/gait_modulation.hpp"

namespace castor::control {

/// external: a controller supplied by the program that runs the scene (app::RunOptions::controller),
/// such as tools/examples/own_controller; castor run alone cannot run it.
enum class ControllerType { none, heading_hold, pitch_hold, depth_hold, external };

/// A PID's gains and limits, in the controller's own units (error in rad or m, output in the
/// channel it drives: amplitude scale difference or hip bias, rad).
struct PidGains {
  double kp = 0.0, ki = 0.0, kd = 0.0;
  double output_limit = 0.0;  // |u| <= this (and the integral term alone too: anti-windup)
};

struct ControlSpec {
  ControllerType type = ControllerType::none;
  double rate_hz = 100.0;
  bool ideal_sensors = false;          // true: the controller reads the true state, not the sensors
  bool cycle_average = true;           // act on the average over the last gait period
  double tilt_time_constant_s = 30.0;  // the attitude estimate's pull towards the accelerometer's tilt
  double setpoint = 0.0;               // heading or pitch (rad) or depth (m)
  bool setpoint_given = false;         // false: hold the value measured at the first control tick
  PidGains pid;
  ModulationLimits limits;
  /// The legs of the gait it modulates (scene::Scene::leg_names): one per-leg channel each.
  std::vector<std::string> leg_names{"left", "right"};
  bool enabled() const { return type != ControllerType::none; }
};

const char* controllerName(ControllerType t);

/// The gains a controller of type t takes where the scene gives none (docs/physics.md §4.9):
/// output per unit error, an amplitude difference per rad of heading, a hip bias in rad per rad
/// of pitch or per m of depth.
PidGains defaultGains(ControllerType t);

}  // namespace castor::control
