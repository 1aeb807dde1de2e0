// [robot] and [gait]: the URDF robot, where it starts, and how its joints move.

#include <algorithm>
#include <cctype>

#include "castor/core/errors.hpp"
#include "castor/core/file_checks.hpp"
#include "castor/core/number_text.hpp"
#include "castor/robot/urdf_cache.hpp"
#include "scene_bounds.hpp"
#include "scene_tables.hpp"

namespace castor::scene::detail {

namespace {

// "a" or "b", "a", "b" or "c": the leg names as a message offers them.
std::string orList(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i)
    out += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + ("\"" + names[i] + "\"");
  return out;
}

// [gait.legs.<name>]: the legs in file order (leg k is the k-th table), each with its phase at
// t = 0. Without the table the legs are "left" (0) and "right" (1) and gait.type phases them.
std::vector<std::string> parseGaitLegs(Section& ga, gait::GaitParams& g) {
  if (!ga.has("legs")) return {"left", "right"};
  Section legs = ga.table("legs");
  std::vector<std::string> names = legs.keys();
  if (names.empty()) legs.failTable("names no leg; expected one table [gait.legs.NAME] per leg, each with phase_deg");
  for (const std::string& name : names) {
    // Leg names become parts of output column names (cmd_amplitude_NAME).
    const bool word = std::all_of(name.begin(), name.end(), [](unsigned char c) { return std::isalnum(c) || c == '_'; });
    if (!word) legs.fail(name, "is not a usable leg name; expected letters, digits and '_' only");
    Section leg = legs.table(name);
    g.leg_phase_rad.push_back(leg.number("phase_deg", Range::closed(-360.0, 360.0)) * kDeg);
    leg.finish();
  }
  legs.finish();
  return names;
}

gait::GaitParams parseGaitTiming(Section& ga, double dt_s, std::vector<std::string>& leg_names) {
  using gait::GaitType;
  gait::GaitParams g;
  const std::vector<std::string> types{"alternate", "synchronous", "phase_offset", "per_leg", "none"};
  // Named legs carry their own phases, so their gait is per_leg unless the scene says otherwise.
  const bool named_legs = ga.has("legs");
  const std::string type = named_legs ? ga.string("type", "per_leg", types) : ga.string("type", types);
  g.type = type == "alternate"      ? GaitType::alternate
           : type == "synchronous"  ? GaitType::synchronous
           : type == "phase_offset" ? GaitType::phase_offset
           : type == "per_leg"      ? GaitType::per_leg
                                    : GaitType::none;
  if (g.type == GaitType::per_leg && !named_legs)
    ga.fail("type",
            "is \"per_leg\", which gives each leg the phase_deg of its [gait.legs.NAME] table, but the scene has "
            "no [gait.legs]; add one table per leg, or use \"alternate\" or \"synchronous\" for the legs "
            "\"left\" and \"right\"");
  if (named_legs && g.type != GaitType::per_leg && g.type != GaitType::none)
    ga.fail("type", "is \"" + type +
                        "\", which phases the two legs \"left\" and \"right\", but [gait.legs] names the legs and gives "
                        "each its own phase_deg; expected \"per_leg\" (or no gait.type) or \"none\"");
  leg_names = parseGaitLegs(ga, g);
  g.frequency_hz = ga.number("frequency", bounds::gaitFrequency());
  g.power_stroke_fraction =
      ga.number("power_stroke_fraction", Range{gait::minPowerStrokeFraction(), gait::maxPowerStrokeFraction(), true, true, "",
                                               "the warp of the stroke's phase stays one-to-one (physics.md 1)"});
  g.ramp_cycles = ga.number("ramp_cycles", Range::within(0.0, 1e4, "cycles", "a start-up ramp of at most 10^4 strokes"));
  // The ramp is a smooth function of t / T over T = ramp_cycles / frequency; a ramp shorter than a
  // step is a jump, and one near zero makes T^2 underflow.
  if (g.ramp_cycles > 0.0 && g.ramp_cycles / g.frequency_hz < dt_s)
    ga.fail("ramp_cycles", "is " + numberText(g.ramp_cycles) + ": the start-up ramp lasts " +
                               numberText(g.ramp_cycles / g.frequency_hz) + " s, less than simulation.dt = " + numberText(dt_s) +
                               " s, a jump rather than a ramp; expected 0 (no ramp) or at least frequency * dt = " +
                               numberText(g.frequency_hz * dt_s) + " cycles");
  if (g.type == GaitType::phase_offset) {
    g.leg_phase_offset_rad = ga.number("phase_offset_deg", Range::closed(-360.0, 360.0)) * kDeg;
  } else if (ga.has("phase_offset_deg")) {
    ga.fail("phase_offset_deg", "is only used with gait.type = \"phase_offset\" (found gait.type = \"" + type + "\")");
  }
  g.web_switch_fraction = ga.number("web_switch_fraction", g.web_switch_fraction, Range::open(0.0, 0.5));
  const double d = g.power_stroke_fraction;
  if (g.web_switch_fraction > std::min(d, 1.0 - d))
    ga.fail("web_switch_fraction", "must not exceed the shorter stroke (power_stroke_fraction " + numberText(d) + ")");
  g.web_phase_lag_rad = ga.number("web_phase_lag_deg", g.web_phase_lag_rad / kDeg, Range::closed(-360.0, 360.0)) * kDeg;
  // The web area switches smoothly (physics.md 4.1); a switch shorter than a step is a jump.
  if (g.type != GaitType::none && g.web_switch_fraction / g.frequency_hz < dt_s)
    ga.fail("frequency", "is " + numberText(g.frequency_hz) +
                             " Hz: the web switch (web_switch_fraction = " + numberText(g.web_switch_fraction) +
                             " of a cycle) lasts " + numberText(g.web_switch_fraction / g.frequency_hz) +
                             " s, less than simulation.dt = " + numberText(dt_s) +
                             " s; expected frequency <= " + numberText(g.web_switch_fraction / dt_s) + " Hz");
  return g;
}

// [gait.joints.<joint>]: every joint of the robot, in the robot's joint order.
std::vector<gait::JointMotion> parseGaitJoints(Section& ga, const robot::RobotModel& model,
                                               const std::vector<std::string>& leg_names) {
  // A robot without joints (a hull alone) needs no empty [gait.joints].
  Section joints = model.numJoints() == 0 ? ga.tableOrEmpty("joints") : ga.table("joints");
  std::vector<gait::JointMotion> motions(model.numJoints(), gait::JointMotion{});
  std::vector<bool> seen(model.numJoints(), false);
  for (const std::string& name : joints.keys()) {
    const int j = model.jointIndex(name);
    if (j < 0) joints.fail(name, "is not a joint of " + model.source_path + jointSuggestion(model, name));
    Section js = joints.table(name);
    gait::JointMotion& m = motions[static_cast<std::size_t>(j)];
    m.offset_rad = js.number("offset_deg", Range::closed(-360.0, 360.0)) * kDeg;
    if (js.has("leg")) {
      m.leg = legIndex(js, "leg", leg_names);
      m.amplitude_rad = js.number("amplitude_deg", Range::closed(0.0, 180.0)) * kDeg;
      m.phase_lag_rad = js.number("phase_lag_deg", Range::closed(-360.0, 360.0)) * kDeg;
    } else if (js.has("amplitude_deg") || js.has("phase_lag_deg")) {
      js.fail(js.has("amplitude_deg") ? "amplitude_deg" : "phase_lag_deg",
              "is given but the joint has no 'leg', so it is held at its offset; add leg = " + orList(leg_names));
    }
    const robot::Joint& rj = model.joints[static_cast<std::size_t>(j)];
    if (!rj.continuous &&
        (m.offset_rad - m.amplitude_rad < rj.lower_rad - 1e-9 || m.offset_rad + m.amplitude_rad > rj.upper_rad + 1e-9))
      js.fail(m.amplitude_rad > 0.0 ? "amplitude_deg" : "offset_deg",
              "offset_deg +- amplitude_deg = " + numberText(m.offset_rad / kDeg) + " +- " + numberText(m.amplitude_rad / kDeg) +
                  " deg leaves the joint's URDF limits [" + numberText(rj.lower_rad / kDeg) + ", " +
                  numberText(rj.upper_rad / kDeg) + "] deg");
    js.finish();
    seen[static_cast<std::size_t>(j)] = true;
  }
  for (std::size_t j = 0; j < model.numJoints(); ++j)
    if (!seen[j])
      joints.failTable("has no entry for joint '" + model.joints[j].name + "' of " + model.source_path +
                       " (every joint needs an offset_deg; add leg, amplitude_deg and phase_lag_deg to move it)");
  return motions;
}

}  // namespace

void parseRobot(Section& top, Scene& sc, const ScenePaths& paths) {
  Section rob = top.table("robot");
  const std::string urdf_path = resolveKeyPath(rob, "urdf", rob.string("urdf"), paths);
  try {
    sc.robot = paths.cache->robots().load(urdf_path, paths.cache->meshes());
    paths.read(urdf_path);
    for (const robot::Link& l : sc.robot.links)
      for (const robot::Visual& v : l.visuals)
        if (v.shape == robot::Visual::Shape::mesh) paths.read(v.mesh_path);
  } catch (const InputError& e) {
    if (const std::string why = whyNotRegularFile(urdf_path); !why.empty())
      rob.fail("urdf", "the URDF file '" + urdf_path + "' " + why);
    throw;
  }
  sc.fixed_base = rob.boolean("fixed_base");
  sc.initial_position_W = rob.vec3("initial_position", sc.initial_position_W, bounds::position());
  const EulerZYX& a0 = sc.initial_attitude;
  const Vec3 rpy = rob.vec3("initial_rpy_deg", Vec3(a0.roll_rad, a0.pitch_rad, a0.yaw_rad) / kDeg, Range::closed(-180.0, 180.0));
  sc.initial_attitude = {rpy.x() * kDeg, rpy.y() * kDeg, rpy.z() * kDeg};
  if (std::abs(rpy.y()) >= 89.0) rob.fail("initial_rpy_deg", "pitch must be within (-89, 89) degrees (Z-Y-X Euler singularity)");
  sc.initial_velocity_W = rob.vec3("initial_velocity", sc.initial_velocity_W, bounds::bodySpeed());
  sc.initial_angular_velocity_B =
      rob.vec3("initial_angular_velocity", sc.initial_angular_velocity_B, Range::closed(-100.0, 100.0));
  rob.finish();
}

void parseGait(Section& top, Scene& sc) {
  Section ga = top.table("gait");
  sc.gait = parseGaitTiming(ga, sc.dt_s, sc.leg_names);
  sc.joint_motions = parseGaitJoints(ga, sc.robot, sc.leg_names);
  ga.finish();
}

}  // namespace castor::scene::detail
