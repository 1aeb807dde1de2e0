// [simulation], [analysis], [output], [drive], [limits], [render] and [theory]: how long and how
// finely the run goes, what it records, and the simulators' options.

#include <optional>

#include "castor/core/number_text.hpp"
#include "scene_bounds.hpp"
#include "scene_tables.hpp"

namespace castor::scene::detail {

namespace {

constexpr std::size_t kMaxStills = 1000;

}  // namespace

void parseSimulation(Section& top, Scene& sc) {
  Section sim = top.table("simulation");
  sc.duration_s = sim.number("duration", bounds::duration());
  sc.dt_s = sim.number("dt", bounds::timeStep());
  if (sc.dt_s > sc.duration_s)
    sim.fail("dt", "is " + numberText(sc.dt_s) + " s, larger than simulation.duration = " + numberText(sc.duration_s) + " s");
  sc.gravity_W = sim.vec3("gravity", sc.gravity_W, bounds::gravity());
  sim.finish();
}

void parseAnalysis(Section& top, Scene& sc) {
  if (auto an = top.optionalTable("analysis")) {
    sc.settle_time_s = an->number("settle_time", sc.settle_time_s, bounds::instant());
    sc.paper_scene = an->boolean("paper_scene", sc.paper_scene);
    if (sc.settle_time_s >= sc.duration_s)
      an->fail("settle_time", "is " + numberText(sc.settle_time_s) + " s, expected less than simulation.duration = " +
                                  numberText(sc.duration_s) + " s (amplitudes are measured after it)");
    an->finish();
  } else if (sc.settle_time_s >= sc.duration_s) {
    top.fail("analysis", "missing: the default settle time of " + numberText(sc.settle_time_s) +
                             " s is not shorter than simulation.duration = " + numberText(sc.duration_s) +
                             " s; set analysis.settle_time");
  }
}

void parseOutput(Section& top, Scene& sc) {
  std::optional<Section> out = top.optionalTable("output");
  if (out) sc.sample_rate_hz = out->number("sample_rate", sc.sample_rate_hz, bounds::sampleRate());
  // A default rate that does not fit is reported at [output], which the scene may not have.
  auto failRate = [&](const std::string& what) {
    if (out && out->has("sample_rate")) out->fail("sample_rate", what);
    top.fail("output", "the default output.sample_rate " + what);
  };
  if (sc.sample_rate_hz * sc.duration_s < 1.0)
    failRate("is " + numberText(sc.sample_rate_hz) + " Hz, which gives no sample after t = 0 in simulation.duration = " +
             numberText(sc.duration_s) + " s; expected at least 1 / duration = " + numberText(1.0 / sc.duration_s) + " Hz");
  if (sc.sample_rate_hz * sc.dt_s > 1.0 + 1e-9)
    failRate("is " + numberText(sc.sample_rate_hz) +
             " Hz, faster than the time step allows; expected at most 1 / simulation.dt = " + numberText(1.0 / sc.dt_s) + " Hz");
  if (out) out->finish();
}

DriveSpec parseDrive(Section& top, DriveSpec drive) {
  if (auto dr = top.optionalTable("drive")) {
    drive.enabled = dr->boolean("enabled", drive.enabled);
    drive.bandwidth_hz = dr->number("bandwidth_hz", drive.bandwidth_hz, bounds::servoBandwidth());
    drive.damping_ratio = dr->number("damping_ratio", drive.damping_ratio, Range::closed(0.1, 5.0));
    drive.feedforward = dr->boolean("feedforward", drive.feedforward);
    dr->finish();
  }
  return drive;
}

LimitsSpec parseLimits(Section& top, LimitsSpec limits) {
  if (auto lm = top.optionalTable("limits")) {
    limits.max_speed_mps = lm->number("max_speed", limits.max_speed_mps, bounds::speedLimit());
    limits.max_angular_speed_radps = lm->number("max_angular_speed", limits.max_angular_speed_radps, bounds::angularSpeedLimit());
    limits.max_tracking_error_rad = lm->number("max_tracking_error", limits.max_tracking_error_rad,
                                               Range::upTo(0.0, M_PI, "rad", "a joint's error is at most half a turn"));
    lm->finish();
  }
  return limits;
}

RenderSpec parseRender(Section& top, RenderSpec render, double duration_s) {
  if (auto rd = top.optionalTable("render")) {
    render.camera = rd->string("camera", render.camera, {"follow", "side", "top", "fixed"});
    render.width = rd->integer("width", render.width, 16, 7680);
    render.height = rd->integer("height", render.height, 16, 4320);
    if (render.width % 2 || render.height % 2) rd->fail("width", "width and height must be even (H.264 with yuv420p)");
    render.fps = rd->integer("fps", render.fps, 1, 240);
    render.still_times_s = rd->numberList("stills", Range::closed(0.0, duration_s), /*optional=*/true);
    if (render.still_times_s.size() > kMaxStills)
      rd->fail("stills", "lists " + std::to_string(render.still_times_s.size()) + " times; expected at most " +
                             std::to_string(kMaxStills) + " (each is a PNG of the run)");
    render.gl = rd->string("gl", render.gl, {"egl", "osmesa", "auto"});
    rd->finish();
  }
  return render;
}

TheorySpec parseTheory(Section& top, TheorySpec theory, double sample_rate_hz, bool controlled) {
  if (auto th = top.optionalTable("theory")) {
    using TS = TheorySpec;
    const char* mm_default = theory.mass_matrix == TS::MassMatrix::urdf         ? "urdf"
                             : theory.mass_matrix == TS::MassMatrix::paper_full ? "paper_full"
                                                                                : "paper_diagonal";
    const std::string mm = th->string("mass_matrix", mm_default, {"urdf", "paper_full", "paper_diagonal"});
    theory.mass_matrix = mm == "urdf"         ? TS::MassMatrix::urdf
                         : mm == "paper_full" ? TS::MassMatrix::paper_full
                                              : TS::MassMatrix::paper_diagonal;
    const std::string kin =
        th->string("kinematics", theory.kinematics == TS::Kinematics::euler_rates ? "euler_rates" : "small_angle",
                   {"euler_rates", "small_angle"});
    theory.kinematics = kin == "euler_rates" ? TS::Kinematics::euler_rates : TS::Kinematics::small_angle;
    theory.body_motion_feedback = th->boolean("body_motion_feedback", theory.body_motion_feedback);
    theory.hydrostatics = th->boolean("hydrostatics", theory.hydrostatics);
    theory.point_masses = th->boolean("point_masses", theory.point_masses);
    theory.foot_force_at_centre = th->boolean("foot_force_at_centre", theory.foot_force_at_centre);
    theory.limb_drag = th->boolean("limb_drag", theory.limb_drag);
    theory.foot_added_mass = th->boolean("foot_added_mass", theory.foot_added_mass);
    theory.munk_moment = th->boolean("munk_moment", theory.munk_moment);
    // Absent: no longer step; the theory steps with the reference's simulation.dt.
    theory.max_dt_s = th->optionalNumber("max_dt", bounds::timeStep()).value_or(theory.max_dt_s);
    if (theory.max_dt_s > 0.0) {
      // One step or more per output sample keeps the samples' interpolation local to one step.
      if (theory.max_dt_s * sample_rate_hz > 1.0 + 1e-9)
        th->fail("max_dt", "is " + numberText(theory.max_dt_s) +
                               " s, longer than the output's sample interval 1 / output.sample_rate = " +
                               numberText(1.0 / sample_rate_hz) + " s; expected at most that");
      if (controlled)
        th->fail("max_dt",
                 "is set, and the scene runs a controller ([control]), which acts at every simulation.dt; expected "
                 "no theory.max_dt with a controller");
    }
    th->finish();
  }
  return theory;
}

}  // namespace castor::scene::detail
