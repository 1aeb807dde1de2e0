// [sensors.*] and [control]: what the robot measures, and the controller that closes the loop
// around the gait with it.

#include <algorithm>

#include "castor/core/number_text.hpp"
#include "scene_bounds.hpp"
#include "scene_tables.hpp"

namespace castor::scene::detail {

namespace {

constexpr long kMaxSeed = 2147483647;

// A sensor samples at most once a step.
double sensorRate_hz(Section& s, double fallback_hz, double dt_s) {
  const double hz = s.number("rate_hz", fallback_hz, bounds::sampleRate());
  if (hz * dt_s > 1.0 + 1e-9)
    s.fail("rate_hz", "is " + numberText(hz) + " Hz, faster than the time step allows; expected at most 1 / simulation.dt = " +
                          numberText(1.0 / dt_s) + " Hz (a sensor samples at most once a step)");
  return hz;
}

// A sensor is fixed in or on the hull.
Vec3 sensorPosition_B(Section& s, const Vec3& fallback_B, const robot::RobotModel& model, mesh::MeshCache& meshes) {
  const Vec3 p = s.vec3("position_B_m", fallback_B, bounds::linkPoint());
  if (const std::string why = outsideHullProblem(model, p, meshes); !why.empty()) s.fail("position_B_m", why);
  return p;
}

sensors::ImuSpec parseImu(Section& im, const Scene& sc, mesh::MeshCache& meshes) {
  sensors::ImuSpec imu = sensors::consumerMemsImu();  // the defaults
  imu.mount.p_BoS_B = sensorPosition_B(im, imu.mount.p_BoS_B, sc.robot, meshes);
  const Vec3 rpy = im.vec3("rpy_B_rad", Vec3::Zero(), Range::closed(-2.0 * M_PI, 2.0 * M_PI));  // R_BS = I
  imu.mount.R_BS = rotationFromEuler({rpy.x(), rpy.y(), rpy.z()});
  imu.rate_hz = sensorRate_hz(im, imu.rate_hz, sc.dt_s);
  imu.gyro.density = im.number("gyro_noise_density", imu.gyro.density, bounds::gyroNoise());
  imu.gyro.bias_instability = im.number("gyro_bias_instability", imu.gyro.bias_instability, bounds::gyroBias());
  imu.accel.density = im.number("acc_noise_density", imu.accel.density, bounds::accelNoise());
  imu.accel.bias_instability = im.number("acc_bias_instability", imu.accel.bias_instability, bounds::accelBias());
  imu.gyro.bias_time_s = imu.accel.bias_time_s =
      im.number("bias_correlation_time_s", imu.gyro.bias_time_s, bounds::timeConstant());
  imu.seed = static_cast<std::uint64_t>(im.integer("seed", static_cast<int>(imu.seed), 0, kMaxSeed));
  im.finish();
  return imu;
}

sensors::DepthSpec parseDepth(Section& de, const Scene& sc, mesh::MeshCache& meshes) {
  sensors::DepthSpec depth = sensors::pressureDepthSensor();  // the defaults
  depth.p_BoS_B = sensorPosition_B(de, depth.p_BoS_B, sc.robot, meshes);
  depth.rate_hz = sensorRate_hz(de, depth.rate_hz, sc.dt_s);
  depth.noise_m = de.number("noise_std_m", depth.noise_m, bounds::depthNoise());
  depth.surface_z_m = de.number("surface_z_m", depth.surface_z_m, bounds::depth());
  depth.seed = static_cast<std::uint64_t>(de.integer("seed", static_cast<int>(depth.seed), 0, kMaxSeed));
  de.finish();
  return depth;
}

// How far and how fast the controller may change the gait.
control::ModulationLimits parseModulationLimits(Section& co, control::ModulationLimits l, double dt_s, double gait_frequency_hz) {
  l.amplitude_scale_min = co.number("amplitude_scale_min", l.amplitude_scale_min, Range::open(0.0, 1.0));
  l.amplitude_scale_max = co.number("amplitude_scale_max", l.amplitude_scale_max, Range::closed(1.0, 3.0));
  l.amplitude_scale_rate_per_s = co.number("amplitude_scale_rate_per_s", l.amplitude_scale_rate_per_s, bounds::slewRate());
  l.hip_bias_max_rad = co.number("hip_bias_max_deg", l.hip_bias_max_rad / kDeg, Range::closed(0.0, 45.0)) * kDeg;
  l.hip_bias_min_rad = -l.hip_bias_max_rad;
  l.hip_bias_rate_radps = co.number("hip_bias_rate_degps", l.hip_bias_rate_radps / kDeg, bounds::slewRate()) * kDeg;
  l.phase_offset_max_rad = co.number("phase_offset_max_deg", l.phase_offset_max_rad / kDeg, Range::closed(0.0, 180.0)) * kDeg;
  l.phase_offset_min_rad = -l.phase_offset_max_rad;
  l.phase_offset_rate_radps = co.number("phase_offset_rate_degps", l.phase_offset_rate_radps / kDeg, bounds::slewRate()) * kDeg;
  const double f0 = gait_frequency_hz;
  l.frequency_min_hz = co.number("frequency_min_hz", std::min(l.frequency_min_hz, f0), bounds::gaitFrequency());
  l.frequency_max_hz = co.number("frequency_max_hz", std::max(l.frequency_max_hz, f0), bounds::gaitFrequency());
  if (!(l.frequency_min_hz <= f0 && f0 <= l.frequency_max_hz))
    co.fail("frequency_min_hz", "and frequency_max_hz (" + numberText(l.frequency_min_hz) + " ... " +
                                    numberText(l.frequency_max_hz) + " Hz) must contain gait.frequency = " + numberText(f0) +
                                    " Hz");
  l.frequency_rate_hzps = co.number("frequency_rate_hzps", l.frequency_rate_hzps, bounds::slewRate());
  l.filter_hz = co.number("filter_hz", l.filter_hz, bounds::filterFrequency());
  if (l.filter_hz * dt_s > 0.05)
    co.fail("filter_hz", "is " + numberText(l.filter_hz) + " Hz: its filter is stepped at simulation.dt = " + numberText(dt_s) +
                             " s and needs 2 pi filter_hz dt < 0.3; expected at most " + numberText(0.05 / dt_s) + " Hz");
  return l;
}

}  // namespace

// Each sub-table mounts one sensor; without it the sensor is off (physics.md 4.8). Defaults are
// of the order of a consumer MEMS IMU (gyro 0.014 deg/s/sqrt(Hz), accelerometer 175
// ug/sqrt(Hz), bias instability a few deg/h and tens of ug) and a 30-bar pressure sensor whose
// 0.2 mbar resolution is 2 mm of water.
sensors::SensorSetSpec parseSensors(Section& top, const Scene& sc, const ScenePaths& paths) {
  sensors::SensorSetSpec set = sc.sensors;
  if (auto se = top.optionalTable("sensors")) {
    if (auto im = se->optionalTable("imu")) set.imu = parseImu(*im, sc, paths.cache->meshes());
    if (auto de = se->optionalTable("depth")) set.depth = parseDepth(*de, sc, paths.cache->meshes());
    se->finish();
  }
  return set;
}

// A closed-loop controller modulating the gait (docs/physics.md §4.9).
control::ControlSpec parseControl(Section& top, const Scene& sc) {
  using control::ControllerType;
  control::ControlSpec c = sc.control;
  c.leg_names = sc.leg_names;
  auto co = top.optionalTable("control");
  if (!co) return c;
  const std::string type =
      co->string("type", control::controllerName(c.type), {"none", "heading_hold", "pitch_hold", "depth_hold", "external"});
  c.type = type == "heading_hold" ? ControllerType::heading_hold
           : type == "pitch_hold" ? ControllerType::pitch_hold
           : type == "depth_hold" ? ControllerType::depth_hold
           : type == "external"   ? ControllerType::external
                                  : ControllerType::none;
  c.rate_hz = co->number("rate_hz", c.rate_hz, bounds::sampleRate());
  if (c.rate_hz * sc.dt_s > 1.0 + 1e-9)
    co->fail("rate_hz", "is " + numberText(c.rate_hz) +
                            " Hz, faster than the time step allows; expected at most 1 / simulation.dt = " +
                            numberText(1.0 / sc.dt_s) + " Hz");
  c.ideal_sensors = co->boolean("ideal_sensors", c.ideal_sensors);
  c.cycle_average = co->boolean("cycle_average", c.cycle_average);
  c.tilt_time_constant_s = co->number("tilt_time_constant_s", c.tilt_time_constant_s, bounds::timeConstant());
  const bool heading = c.type == ControllerType::heading_hold, depth = c.type == ControllerType::depth_hold;
  const control::PidGains gains = control::defaultGains(c.type);
  c.pid.kp = co->number("kp", gains.kp, bounds::gain());
  c.pid.ki = co->number("ki", gains.ki, bounds::gain());
  c.pid.kd = co->number("kd", gains.kd, bounds::gain());
  c.pid.output_limit = co->number("output_limit", gains.output_limit, bounds::controlOutputLimit());
  // Without a setpoint the controller holds what it measures at its first tick.
  if (depth) {
    const std::optional<double> s = co->optionalNumber("setpoint_m", bounds::depth());
    c.setpoint_given = s.has_value();
    c.setpoint = s.value_or(0.0);
  } else if (c.enabled()) {
    const std::optional<double> s = co->optionalNumber("setpoint_deg", Range::closed(-180.0, 180.0));
    c.setpoint_given = s.has_value();
    c.setpoint = s.value_or(0.0) * kDeg;
  }
  c.limits = parseModulationLimits(*co, c.limits, sc.dt_s, sc.gait.frequency_hz);
  // Heading hold steers by a left/right amplitude difference; other legs have no such pair.
  const auto named = [&](const char* n) { return std::find(sc.leg_names.begin(), sc.leg_names.end(), n) != sc.leg_names.end(); };
  if (heading && (sc.leg_names.size() != 2 || !named("left") || !named("right"))) {
    std::string legs;
    for (const std::string& n : sc.leg_names) legs += (legs.empty() ? "\"" : ", \"") + n + "\"";
    co->fail("type",
             "is \"heading_hold\", which steers by the difference between the amplitudes of a leg \"left\" and a leg "
             "\"right\", but the scene's legs are " +
                 legs + "; expected exactly two legs named \"left\" and \"right\", or another control.type");
  }
  // An external controller reads whichever sensors the scene mounts (absent ones are empty).
  if (c.enabled() && c.type != ControllerType::external && !c.ideal_sensors) {
    if (depth && !sc.sensors.depth)
      co->fail("type",
               "is \"depth_hold\", which reads the depth sensor, but the scene mounts none; add [sensors.depth] or "
               "set control.ideal_sensors = true");
    if (!depth && !sc.sensors.imu)
      co->fail("type", "is \"" + type +
                           "\", which reads the IMU, but the scene mounts none; add [sensors.imu] or set "
                           "control.ideal_sensors = true");
  }
  co->finish();
  return c;
}

}  // namespace castor::scene::detail
