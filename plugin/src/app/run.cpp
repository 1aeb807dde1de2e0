#include "castor/app/run.hpp"
#include "castor/theory/posture_dynamics.hpp"

#include <array>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <nlohmann/json.hpp>
#include <sstream>

#include "castor/analysis/comparison.hpp"
#include "castor/analysis/joint_power.hpp"
#include "castor/analysis/posture_stats.hpp"
#include "castor/app/paper_figures.hpp"
#include "castor/app/provenance.hpp"
#include "castor/app/run_length.hpp"
#include "castor/app/run_session.hpp"
#include "castor/control/controllers.hpp"
#include "castor/core/errors.hpp"
#include "castor/core/euler.hpp"
#include "castor/io/csv_writer.hpp"
#include "castor/core/number_text.hpp"
#include "castor/core/progress.hpp"
#include "castor/io/record_columns.hpp"
#include "castor/io/run_folder.hpp"
#include "castor/reference/reference_simulation.hpp"
#include "castor/reference/step_stability.hpp"
#include "castor/sensors/sensor_set.hpp"
#include "castor/theory/theory_simulation.hpp"
#include "record_table.hpp"

namespace castor::app {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr double kRad2Deg = 180.0 / M_PI;
constexpr double kMaxCountedSteps = 9007199254740992.0;  // 2^53: t = n h exact in a double

const char* statusName(RunStatus s) {
  switch (s) {
    case RunStatus::completed: return "completed";
    case RunStatus::diverged: return "diverged";
    case RunStatus::interrupted: return "interrupted";
  }
  return "?";
}

json amplitudes(const analysis::PostureStats& s) {
  return {{"roll", s.rollAmplitude() * kRad2Deg}, {"pitch", s.pitchAmplitude() * kRad2Deg}, {"yaw", s.yawAmplitude() * kRad2Deg}};
}

// The reference's posture after the settle time in the paper's terms as well as castor's:
// peak-to-peak, largest |angle| (the paper's "amplitude reaches"), the mean over whole cycles,
// and the speeds.
std::string postureTable(const analysis::PostureStats& s, double settle_s) {
  const std::array<double, 3> pp = {s.rollAmplitude(), s.pitchAmplitude(), s.yawAmplitude()};
  const std::array<double, 3> peak = s.peakAbs(), mean = s.meanAngles();
  const char* names[3] = {"roll", "pitch", "yaw"};
  char line[160];
  std::string out;
  std::snprintf(line, sizeof line, "Posture, reference, degrees, after t = %.1f s (mean over %zu whole gait cycles)\n", settle_s,
                s.wholeCycles());
  out += line;
  out += "angle         p-p  peak |a|      mean\n";
  for (int i = 0; i < 3; ++i) {
    std::snprintf(line, sizeof line, "%-6s %10.3f %10.3f %9.3f\n", names[i], pp[i] * kRad2Deg, peak[i] * kRad2Deg,
                  mean[i] * kRad2Deg);
    out += line;
  }
  std::snprintf(line, sizeof line, "forward speed u %.4f m/s, mean vertical speed %+.4f m/s\n", s.meanForwardSpeed(),
                s.meanVerticalSpeed());
  out += line;
  return out;
}

json perAngle(const analysis::PostureStats& s, double (analysis::PostureStats::*f)(int) const) {
  return {{"roll", (s.*f)(0) * kRad2Deg}, {"pitch", (s.*f)(1) * kRad2Deg}, {"yaw", (s.*f)(2) * kRad2Deg}};
}

// What both simulators report about their posture after the settle time.
void addPostureStats(json& j, const analysis::PostureStats& s) {
  j["amplitude_deg"] = amplitudes(s);
  j["peak_deg"] = perAngle(s, &analysis::PostureStats::peak);
  j["mean_deg"] = perAngle(s, &analysis::PostureStats::mean);
  j["mean_speed_mps"] = s.meanForwardSpeed();
  j["mean_horizontal_speed_mps"] = s.meanHorizontalSpeed();
  j["mean_vertical_speed_mps"] = s.meanVerticalSpeed();
  j["whole_cycles"] = s.wholeCycles();
}

// The drives' mean power after the settle time and the cost of transport (physics.md 4.8).
void addPower(json& j, const scene::Scene& sc, const analysis::JointPowerStats& p, double u_mps) {
  j["mean_power_W"] = {{"net", p.meanNet_W()}, {"positive", p.meanPositive_W()}};
  const double m_kg = sc.robot.totalMass_kg(), g = sc.gravity_W.norm();
  j["robot_mass_kg"] = m_kg;
  if (const std::optional<double> cot = analysis::costOfTransport(p.meanPositive_W(), m_kg, g, u_mps)) {
    j["cost_of_transport"] = *cot;
  } else {
    std::ostringstream m;
    m << "undefined: the mean forward speed after the settle time is " << u_mps << " m/s (and m g = " << m_kg * g
      << " N); the cost of transport needs both positive";
    j["cost_of_transport"] = nullptr;
    j["cost_of_transport_note"] = m.str();
  }
}

// Where a result came from (app/provenance.hpp).
void addProvenance(json& summary) {
  const Provenance p = provenance();
  summary["provenance"] = {
      {"castor_version", p.castor_version},     {"git_commit", p.git_commit}, {"bullet_version", p.bullet_version},
      {"bullet_precision", p.bullet_precision}, {"compiler", p.compiler},     {"build_type", p.build_type}};
}

// ---- theory and comparison -------------------------------------------------------------------

json theoryOptions(const scene::TheorySpec& t) {
  using TS = scene::TheorySpec;
  return {{"mass_matrix", t.mass_matrix == TS::MassMatrix::urdf         ? "urdf"
                          : t.mass_matrix == TS::MassMatrix::paper_full ? "paper_full"
                                                                        : "paper_diagonal"},
          {"kinematics", t.kinematics == TS::Kinematics::euler_rates ? "euler_rates" : "small_angle"},
          {"body_motion_feedback", t.body_motion_feedback},
          {"hydrostatics", t.hydrostatics},
          {"point_masses", t.point_masses},
          {"foot_force_at_centre", t.foot_force_at_centre},
          {"integrator", "rk4"}};
}

json angleJson(const analysis::AngleErrors& e, bool rms) {
  auto v = [&](std::size_t i) { return (rms ? e[i].rms() : e[i].maxAbs()) * kRad2Deg; };
  return {{"roll", v(0)}, {"pitch", v(1)}, {"yaw", v(2)}};
}

json torqueJson(const analysis::ComparisonResult& r, const std::vector<analysis::ErrorAccumulator>& e) {
  json max_abs = json::object(), rms = json::object();
  for (std::size_t j = 0; j < r.joint_names.size(); ++j) {
    max_abs[r.joint_names[j]] = e[j].maxAbs();
    rms[r.joint_names[j]] = e[j].rms();
  }
  return {{"max_abs", max_abs}, {"rms", rms}};
}

json comparisonJson(const analysis::ComparisonResult& r, const std::optional<io::PaperMaxError>& paper) {
  json c = {
      {"settle_s", r.settle_s},
      {"max_abs_error_deg", angleJson(r.after_settle, false)},
      {"rms_error_deg", angleJson(r.after_settle, true)},
      {"whole_run", {{"max_abs_error_deg", angleJson(r.whole_run, false)}, {"rms_error_deg", angleJson(r.whole_run, true)}}},
      {"joint_torque_error_Nm", torqueJson(r, r.torque_after_settle)},
      {"joint_torque_error_whole_run_Nm", torqueJson(r, r.torque_whole_run)},
      {"samples_after_settle", r.after_settle[0].count()},
      {"note",
       "errors are reference - theory at the same sample times; joint torques pair the reference drive's torque "
       "over each step with the theory's inverse dynamics at that step's start"},
  };
  if (paper) {
    const std::array<double, 3>& e = paper->roll_pitch_yaw_deg;
    c["paper_max_error_deg"] = {{"roll", e[0]}, {"pitch", e[1]}, {"yaw", e[2]}};
  }
  return c;
}

// What a controller sees (docs/physics.md §4.9): the sensors' held readings in body axes, or
// with control.ideal_sensors the true attitude, rates and depth of the body frame origin.
control::SensorReadings controlReadings(const scene::Scene& sc, double t_s, const sensors::SensorSet* set, const Mat3& R_WB,
                                        const Vec3& p_WBo, const Vec3& omega_B) {
  control::SensorReadings r;
  r.t_s = t_s;
  if (sc.control.ideal_sensors) {
    const EulerZYX e = eulerFromRotation(R_WB);
    r.rpy_rad = Vec3(e.roll_rad, e.pitch_rad, e.yaw_rad);
    r.gyro_radps_B = omega_B;
    r.depth_m = sensors::depthBelowSurface_m(p_WBo, sc.sensors.depth ? sc.sensors.depth->surface_z_m : 0.0);
    return r;
  }
  if (set && set->imu()) {
    const Mat3& R_BS = set->imu()->spec().mount.R_BS;
    r.gyro_radps_B = R_BS * set->imu()->last().gyro_radps_S;
    r.specific_force_mps2_B = R_BS * set->imu()->last().specific_force_mps2_S;
  }
  if (set && set->depth()) r.depth_m = set->depth()->last();
  return r;
}

// The scene's controller, or the program's for control.type = "external".
std::unique_ptr<control::Controller> makeSceneController(const scene::Scene& sc, const ControllerFactory& external) {
  if (sc.control.type != control::ControllerType::external) return control::makeController(sc.control, sc.gait.frequency_hz);
  std::unique_ptr<control::Controller> c = external(sc);
  if (!c) throw InputError(sc.path, "control.type", "is \"external\", but the program's controller factory returned none");
  return c;
}

std::optional<control::ControlLoop> makeControlLoop(const scene::Scene& sc, const std::shared_ptr<control::ModulationSource>& src,
                                                    const ControllerFactory& external) {
  checkControllerSource(sc, external);
  if (!sc.control.enabled()) return std::nullopt;
  return std::optional<control::ControlLoop>(std::in_place, sc.control, makeSceneController(sc, external), sc.gait.frequency_hz,
                                             src);
}

// The sensors' and the controller's held values, for a row (SampleValues).
void heldValues(const std::optional<sensors::SensorSet>& sensors, const std::optional<control::ControlLoop>& control,
                SampleValues& sample) {
  if (sensors) {
    sample.sensors.resize(sensors->size());
    sensors->write(sample.sensors.data());
  }
  if (control) {
    sample.commands.resize(control->size());
    control->write(sample.commands.data());
  }
}

/// One output file's rows: streamed to a CSV file (stream_dir given) or kept in memory.
struct RowSink {
  RowSink(std::vector<std::string> columns, const std::string& stream_dir, const char* file_name, const char* contents)
      : what(contents) {
    table.columns = std::move(columns);
    if (!stream_dir.empty())
      csv = std::make_unique<io::CsvWriter>((fs::path(stream_dir) / file_name).string(), table.columns, what);
  }
  /// Writes the row unless a value in it is not finite: then nothing more is written, and
  /// `nonfinite` names the first such column and the row's time (the caller's divergence).
  void row(const std::vector<double>& r) {
    if (!nonfinite.empty()) return;
    for (std::size_t i = 0; i < r.size(); ++i)
      if (!std::isfinite(r[i])) {
        nonfinite = table.columns[i] + " is " +
                    (std::isnan(r[i]) ? "nan"
                     : r[i] > 0       ? "inf"
                                      : "-inf") +
                    " at t = " + numberText(r[0]) + " s, which no record may hold";
        return;
      }
    if (csv)
      csv->row(r);
    else
      table.values.insert(table.values.end(), r.begin(), r.end());
  }
  void close() {
    if (csv) csv->close();
  }
  void writeTo(const std::string& dir, const char* file_name) const {
    io::CsvWriter out((fs::path(dir) / file_name).string(), table.columns, what);
    for (std::size_t i = 0; i < table.rows(); ++i) out.row(table.values.data() + i * table.columns.size());
    out.close();
  }
  RowTable table;
  std::unique_ptr<io::CsvWriter> csv;
  const char* what;       // what the file holds, for write errors ("the reference's samples")
  std::string nonfinite;  // the first value that was not finite, if one was (row())
};

/// The theory stepping beside the reference: its own CSV, statistics and the online comparison.
/// Alone it may step longer than simulation.dt (theory.max_dt) and keep no CSV (records false).
struct TheoryTrack {
  TheoryTrack(const scene::Scene& sc, const std::string& out_dir, const ControllerFactory& controller, bool records = true,
              double step_s = 0.0)
      : scene(sc),
        sim_dt_s(sc.dt_s),
        sim(sc, sc.theory, theory::TheorySimulation::Evaluation::tabulated, step_s),
        stats(sc.settle_time_s, 1.0 / sc.gait.frequency_hz),
        comparison(sc.settle_time_s, jointNames(sc)),
        power_stats(sc.settle_time_s),
        columns(theoryRecord(sc)),
        interpolated(sim.stepSize() != sc.dt_s) {
    if (records) csv = std::make_unique<RowSink>(columnNames(columns), out_dir, "theory.csv", "the theory's samples");
    last = sim.posture(nullptr);
    // The sensors feed the CSV and the controller; a run keeping neither does not need them.
    if (sc.sensors.any() && (records || sc.control.enabled())) {
      sensors.emplace(sc.sensors, sc.gravity_W);
      sampleSensors();
    }
    control = makeControlLoop(sc, sim.modulation(), controller);
  }

  // The theory's controller on the theory's own sensors, after each step.
  void runControl() {
    const theory::BodyState& x = sim.state();
    const Mat3 R = rotationFromEuler({x.rpy_rad.x(), x.rpy_rad.y(), x.rpy_rad.z()});
    control->advance(sim.time(), sim_dt_s,
                     controlReadings(scene, sim.time(), sensors ? &*sensors : nullptr, R, x.p_WBo, x.omega_B));
  }

  // The theory's own sensors: its state and its accelerations, exact at this instant (the
  // reference's come from its last step, physics.md 4.8).
  void sampleSensors() {
    if (!sensors->due(sim.time())) return;
    sampleSensorsAt(sim.time(), sim.state(), sim.ratesNow());
  }
  void sampleSensorsAt(double t_s, const theory::BodyState& x, const theory::Rates& r) {
    if (!sensors->due(t_s)) return;
    sensors::BodyMotion m;
    m.R_WB = rotationFromEuler({x.rpy_rad.x(), x.rpy_rad.y(), x.rpy_rad.z()});
    m.a_Bo_W = r.accel_W.head<3>();
    m.omega_B = x.omega_B;
    m.alpha_B = m.R_WB.transpose() * r.accel_W.tail<3>();
    sensors->sample(t_s, x.p_WBo, m);
  }

  static std::vector<std::string> jointNames(const scene::Scene& sc) {
    std::vector<std::string> n;
    for (const auto& j : sc.robot.joints) n.push_back(j.name);
    return n;
  }

  void step() {
    if (!running) return;
    const auto t0 = std::chrono::steady_clock::now();
    sim.step();
    message = sim.divergence();
    // Between steps longer than simulation.dt the sensors read at the samples (recordAt).
    if (sensors && message.empty() && !interpolated) sampleSensors();
    if (control && message.empty()) runControl();
    if (!message.empty()) {
      std::ostringstream m;
      m << "the theory diverged at t = " << sim.time() << " s: " << message << "; the reference run went on";
      message = m.str();
      running = false;
    }
    wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }

  /// One output row, compared with the reference's sample at the same time. `first`: the t = 0
  /// row, where the reference has not applied a torque yet.
  void record(const io::PostureSample& ref, const Eigen::VectorXd& ref_tau, bool first) {
    if (!running && recorded_final) return;
    recorded_final = !running;
    const auto t0 = std::chrono::steady_clock::now();
    const io::PostureSample s = sim.posture(&last);
    if (compare) comparison.add(ref, s);
    if (compare && !first) comparison.addTorques(s.t_s, ref_tau, sim.legsAtStepStart().torque_Nm);
    // Without a CSV the legs' recursion is needed only for the power's means, after the settle time.
    addSample(s, csv || power_stats.counts(s.t_s) ? &sim.legsNow() : nullptr);
    wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }

  /// The theory alone, its steps longer than the samples' interval: the row at t_s within the
  /// last step, from its interpolated state.
  void recordAt(double t_s) {
    const auto t0 = std::chrono::steady_clock::now();
    const theory::BodyState x = sim.stateAt(t_s);
    const bool need_legs = csv || sensors || power_stats.counts(t_s);
    if (need_legs) {
      const theory::Rates r = sim.evaluateLegs(t_s, x, legs_at);
      if (sensors) sampleSensorsAt(t_s, x, r);
    }
    addSample(sim.posture(t_s, x, &last), need_legs ? &legs_at : nullptr);
    wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }

  void addSample(const io::PostureSample& s, const theory::LegOutputs* legs_or_null) {
    last = s;
    stats.add(s);
    if (!legs_or_null) return;
    const theory::LegOutputs& legs = *legs_or_null;
    // The theory prescribes the joints: their rates are the gait's.
    const Eigen::VectorXd& qd = legs.qd_radps;
    const Eigen::VectorXd power = analysis::jointPower_W(legs.torque_Nm, qd);
    power_stats.add(s.t_s, power);
    if (!csv) return;
    sample.posture = s;
    sample.legs = &legs;
    sample.qd_radps = &qd;
    sample.power_W = &power;
    heldValues(sensors, control, sample);
    fillRow(columns, sample, row);
    csv->row(row);
    if (!csv->nonfinite.empty() && running) {
      message = "the theory's " + csv->nonfinite;
      running = false;
    }
  }

  const scene::Scene& scene;
  double sim_dt_s;
  theory::TheorySimulation sim;
  std::optional<control::ControlLoop> control;
  analysis::PostureStats stats;
  analysis::PostureComparison comparison;
  analysis::JointPowerStats power_stats;
  std::optional<sensors::SensorSet> sensors;
  std::vector<RecordColumn> columns;  // theory.csv's
  std::unique_ptr<RowSink> csv;
  SampleValues sample;
  std::vector<double> row;
  io::PostureSample last;
  bool compare = true;  // false: the theory runs alone (castor run --no-reference)
  bool running = true;
  bool recorded_final = false;  // the row at which the theory stopped has been written
  bool interpolated;            // steps longer than simulation.dt: samples between steps
  theory::LegOutputs legs_at;
  std::string message;
  double wall_s = 0.0;
};

}  // namespace

std::vector<std::string> referenceExtraColumns(const scene::Scene& sc) {
  const std::vector<std::string> all = columnNames(referenceRecord(sc));
  return {all.begin() + static_cast<std::ptrdiff_t>(io::kPostureColumns.size()), all.end()};
}

std::vector<std::string> theoryExtraColumns(const scene::Scene& sc) {
  const std::vector<std::string> all = columnNames(theoryRecord(sc));
  return {all.begin() + static_cast<std::ptrdiff_t>(io::kPostureColumns.size()), all.end()};
}

struct RunSession::Impl {
  Impl(const scene::Scene& scene, const SessionOptions& o, const std::string& stream_dir, const ControllerFactory& controller)
      : sc(scene),
        stats(scene.settle_time_s, 1.0 / scene.gait.frequency_hz),
        power_stats(scene.settle_time_s),
        every(scene.sampleEvery()) {
    if (!o.reference) {
      startTheoryAlone(o, stream_dir, controller);
      return;
    }
    if (o.theory) paper = paperFigures(sc.gait.type, sc.paper_scene);  // read before the run, not after it
    sim = std::make_unique<reference::ReferenceSimulation>(scene);
    steps = scene.numSteps();
    if (steps == 0) {  // never "completed" having simulated nothing
      const scene::KeyOrigin k = sc.origin("simulation.dt");
      throw InputError(k.file, k.where,
                       "is " + numberText(sc.dt_s) + " s, which gives simulation.duration = " + numberText(sc.duration_s) +
                           " s no step; expected simulation.dt <= simulation.duration");
    }
    columns = referenceRecord(sc);
    csv = std::make_unique<RowSink>(columnNames(columns), stream_dir, "reference.csv", "the reference's samples");
    theory_unsupported = o.theory ? theory::theoryUnsupported(sc) : "";
    if (o.theory && theory_unsupported.empty()) theory = std::make_unique<TheoryTrack>(sc, stream_dir, controller);
    last = sim->posture(nullptr);
    if (sc.sensors.any()) {
      // At t = 0 no step has run, so no acceleration is known yet: the first reading takes the
      // body as unaccelerated (the scenes start from rest), as the torques are zero there.
      sensors.emplace(sc.sensors, sc.gravity_W);
      body = sim->bodyFrameState();
      sensors->sample(sim->time(), body.p_WBo,
                      sensors::motionOverStep(body.R_WB, body.v_W, body.v_W, body.omega_W, body.omega_W, sc.dt_s));
    }
    control = makeControlLoop(sc, sim->modulation(), controller);
    const auto t0 = std::chrono::steady_clock::now();
    record();  // t = 0 (joint torques are zero until the first step has run)
    stopIfNonFinite();
    loop_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }

  // The theory alone (castor run --no-reference): theory.csv (unless records is off) and a
  // summary without the reference and the comparison; its steps may be longer than
  // simulation.dt (theory.max_dt), the samples then falling between them. A diverged theory is
  // the run's divergence.
  void startTheoryAlone(const SessionOptions& o, const std::string& stream_dir, const ControllerFactory& controller) {
    const std::string unsupported = theory::theoryUnsupported(sc);
    if (!unsupported.empty())
      throw InputError(sc.path, "--no-reference", "the theory cannot run this scene alone: " + unsupported);
    theory = std::make_unique<TheoryTrack>(sc, stream_dir, controller, o.records, theory::TheorySimulation::aloneStep(sc));
    theory->compare = false;
    alone_step_s = theory->sim.stepSize();
    const double steps_d =
        theory->interpolated ? std::ceil(sc.duration_s / alone_step_s - 1e-9) : static_cast<double>(sc.numSteps());
    // A run that would take no step, or more than can be counted, is refused: it must never end as
    // "completed" having simulated nothing.
    if (!(steps_d >= 1.0 && steps_d <= kMaxCountedSteps)) {
      const scene::KeyOrigin k = sc.origin(sc.theory.max_dt_s > 0.0 ? "theory.max_dt" : "simulation.dt");
      throw InputError(k.file, k.where,
                       "gives the theory a step of " + numberText(alone_step_s) + " s, which covers simulation.duration = " +
                           numberText(sc.duration_s) + " s in " + numberText(steps_d) + " steps; expected 1 to 2^53 steps");
    }
    steps = static_cast<std::size_t>(steps_d);
    theory->record(io::PostureSample{}, Eigen::VectorXd{}, true);
  }
  bool alone() const { return !sim; }

  // The theory alone: the rows due after steps_done steps (every sample_every-th step, or with
  // longer steps every sample time the last step passed).
  void recordAloneDue(std::size_t steps_done) {
    if (!theory->interpolated) {
      if (steps_done % every == 0) theory->record(io::PostureSample{}, Eigen::VectorXd{}, false);
      return;
    }
    const double sample_s = 1.0 / sc.sample_rate_hz;
    for (;; ++next_sample) {
      const double t_s = static_cast<double>(next_sample) * sample_s;
      if (t_s > sc.duration_s + 1e-9 * sample_s || t_s > theory->sim.time() + 1e-9 * alone_step_s) break;
      theory->recordAt(std::min(t_s, theory->sim.time()));
    }
  }

  // A value that no record may hold is a divergence: the run stops with what it wrote before it.
  bool stopIfNonFinite() {
    if (!csv || csv->nonfinite.empty() || finished) return false;
    result.status = RunStatus::diverged;
    result.message = "diverged: the reference's " + csv->nonfinite;
    finished = true;
    return true;
  }

  void record() {
    const io::PostureSample s = sim->posture(&last);
    last = s;
    stats.add(s);
    const Eigen::VectorXd q = sim->jointPositions();
    const Eigen::VectorXd& tau = sim->jointTorques();
    const Eigen::VectorXd qd = sim->jointVelocities();
    const Eigen::VectorXd power = analysis::jointPower_W(tau, qd);  // the torque held over the last step, the rate now
    sample.posture = s;
    sample.q_rad = &q;
    sample.torque_Nm = &tau;
    sample.feet = &sim->feet();
    sample.qd_radps = &qd;
    sample.power_W = &power;
    heldValues(sensors, control, sample);
    fillRow(columns, sample, row);
    power_stats.add(s.t_s, power);
    csv->row(row);
    if (theory) theory->record(s, tau, first);
    first = false;
  }

  // The accelerometer needs the body's real acceleration: the difference of its velocities across
  // the step just taken. Bullet's semi-implicit Euler step sets v1 = v0 + a dt, so this is exactly
  // the acceleration its articulated-body pass computed for the step (which Bullet does not keep),
  // one step (dt) older than the sample's velocities and attitude (physics.md 4.8). Reading the
  // state does not touch the simulation, so sensors cannot perturb the physics.
  void sampleSensors() {
    const reference::ReferenceSimulation::BodyFrameState now = sim->bodyFrameState();
    if (sensors->due(sim->time()))
      sensors->sample(sim->time(), now.p_WBo,
                      sensors::motionOverStep(now.R_WB, body.v_W, now.v_W, body.omega_W, now.omega_W, sc.dt_s));
    body = now;
  }

  double time() const { return alone() ? theory->sim.time() : sim->time(); }

  void interrupt() {
    if (finished) return;
    if (alone()) {
      // Keep the last state computed, unless it is the last row already.
      if (theory->interpolated ? theory->last.t_s < theory->sim.time() - 1e-9 * alone_step_s : done % every != 0)
        theory->record(io::PostureSample{}, Eigen::VectorXd{}, false);
    } else if (done % every != 0) {
      record();  // keep the last state computed
    }
    result.status = RunStatus::interrupted;
    std::ostringstream m;
    m << "interrupted at t = " << time() << " s";
    result.message = m.str();
    finished = true;
  }

  std::size_t advance(std::size_t n, const std::atomic<bool>* stop) {
    const auto t0 = std::chrono::steady_clock::now();
    std::size_t taken = 0;
    for (; taken < n && !finished; ++taken) {
      if (done >= steps) {
        finished = true;
        break;
      }
      if (stop && stop->load(std::memory_order_relaxed)) {
        interrupt();
        break;
      }
      if (alone() ? !stepAlone() : !stepWithReference()) {
        ++done;
        finished = true;
        ++taken;
        break;
      }
      ++done;
    }
    if (done >= steps) finished = true;
    loop_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return taken;
  }

  // One step of the reference (and the theory beside it) and the row due after it; false if the
  // reference diverged (its last row recorded).
  bool stepWithReference() {
    sim->step();
    if (sensors) sampleSensors();
    if (control) {
      const reference::ReferenceSimulation::BodyFrameState b = sim->bodyFrameState();
      control->advance(
          sim->time(), sc.dt_s,
          controlReadings(sc, sim->time(), sensors ? &*sensors : nullptr, b.R_WB, b.p_WBo, b.R_WB.transpose() * b.omega_W));
    }
    if (theory) theory->step();
    const std::string div = sim->divergence();
    if (!div.empty()) {
      record();
      result.status = RunStatus::diverged;
      std::ostringstream m;
      m << "diverged at t = " << sim->time() << " s: " << div;
      result.message = m.str();
      return false;
    }
    if ((done + 1) % every == 0) {
      record();
      if (stopIfNonFinite()) return false;
    } else if (theory && !theory->running && !theory->recorded_final) {
      // The theory stopped between samples: its last row, compared with the reference at that
      // instant, without adding an off-grid row to reference.csv.
      theory->record(sim->posture(&last), sim->jointTorques(), false);
    }
    return true;
  }

  // One step of the theory alone and the rows due after it; false if it diverged.
  bool stepAlone() {
    theory->step();
    if (!theory->running) {
      theory->record(io::PostureSample{}, Eigen::VectorXd{}, false);
      result.status = RunStatus::diverged;
      std::ostringstream m;
      m << "the theory diverged at t = " << theory->sim.time() << " s: " << theory->sim.divergence();
      // Stopped by a value no record may hold rather than by the simulation's own check.
      result.message = theory->sim.divergence().empty() ? theory->message : m.str();
      return false;
    }
    recordAloneDue(done + 1);
    if (!theory->running) {  // a value no record may hold
      result.status = RunStatus::diverged;
      result.message = theory->message;
      return false;
    }
    return true;
  }

  // What every summary holds, around the simulators' own parts.
  json summaryFrame() const {
    return {
        {"status", statusName(result.status)},
        {"message", result.message},
        {"scene_file", fs::absolute(sc.path).lexically_normal().string()},
        {"simulated_time_s", time()},
        {"settle_time_s", sc.settle_time_s},
    };
  }

  void buildSummary() {
    if (alone()) {
      buildTheoryAloneSummary();
      return;
    }
    csv->close();
    result.simulated_s = sim->time();
    const double wall_s = loop_s - (theory ? theory->wall_s : 0.0);  // the reference's share

    result.posture_table = postureTable(stats, sc.settle_time_s);
    json ref = {
        {"max_tracking_error_rad", sim->maxTrackingError()},
        {"wall_time_s", wall_s},
        {"steps", done},
        {"steps_per_second", wall_s > 0.0 ? static_cast<double>(done) / wall_s : 0.0},
        {"real_time_factor", wall_s > 0.0 ? sim->time() / wall_s : 0.0},
        {"cfd_fit_extrapolated", sim->water().cfdExtrapolated()},
        {"samples_after_settle", stats.count()},
    };
    addPostureStats(ref, stats);
    addPower(ref, sc, power_stats, stats.meanForwardSpeed());
    json summary = summaryFrame();
    summary["reference"] = ref;
    if (theory) {
      theory->csv->close();
      const theory::TheorySimulation& th = theory->sim;
      summary["theory"] = {
          {"status", !theory->running                          ? "diverged"
                     : result.status == RunStatus::interrupted ? "interrupted"
                                                               : "completed"},
          {"message", theory->message},
          {"simulated_time_s", th.time()},
          {"options", theoryOptions(th.spec())},
          {"wall_time_s", theory->wall_s},
          {"cfd_fit_extrapolated", th.cfdExtrapolated()},
          {"samples_after_settle", theory->stats.count()},
      };
      addPostureStats(summary["theory"], theory->stats);
      addPower(summary["theory"], sc, theory->power_stats, theory->stats.meanForwardSpeed());
      const analysis::ComparisonResult& cr = theory->comparison.result();
      summary["comparison"] = comparisonJson(cr, paper);
      result.comparison_table = analysis::comparisonTable(
          cr, {stats.rollAmplitude(), stats.pitchAmplitude(), stats.yawAmplitude()},
          {theory->stats.rollAmplitude(), theory->stats.pitchAmplitude(), theory->stats.yawAmplitude()}, paper);
      result.theory_message = theory->message;
    }
    if (!theory_unsupported.empty()) {
      summary["theory"] = {{"status", "skipped"}, {"message", theory_unsupported}};
      result.theory_message = "theory skipped: " + theory_unsupported;
    }
    summary["scene"] = json::parse(sc.as_run_json);
    addProvenance(summary);
    summary_text = summary.dump(2) + "\n";
  }

  void buildTheoryAloneSummary() {
    if (theory->csv) theory->csv->close();
    result.simulated_s = theory->sim.time();
    json th = {
        {"status", statusName(result.status)},
        {"message", result.message},
        {"simulated_time_s", theory->sim.time()},
        {"options", theoryOptions(theory->sim.spec())},
        {"step_s", alone_step_s},
        {"wall_time_s", theory->wall_s},
        {"steps", done},
        {"cfd_fit_extrapolated", theory->sim.cfdExtrapolated()},
        {"samples_after_settle", theory->stats.count()},
    };
    addPostureStats(th, theory->stats);
    addPower(th, sc, theory->power_stats, theory->stats.meanForwardSpeed());
    json summary = summaryFrame();
    summary["theory"] = th;
    summary["scene"] = json::parse(sc.as_run_json);
    addProvenance(summary);
    summary_text = summary.dump(2) + "\n";
  }

  const scene::Scene& sc;
  std::unique_ptr<reference::ReferenceSimulation> sim;  // null: the theory alone
  std::vector<RecordColumn> columns;                    // reference.csv's
  std::unique_ptr<RowSink> csv;
  SampleValues sample;
  std::vector<double> row;
  std::unique_ptr<TheoryTrack> theory;
  std::optional<io::PaperMaxError> paper;  // the paper's figures beside the comparison, for its own scenes
  std::string theory_unsupported;
  analysis::PostureStats stats;
  analysis::JointPowerStats power_stats;
  std::optional<sensors::SensorSet> sensors;
  std::optional<control::ControlLoop> control;
  reference::ReferenceSimulation::BodyFrameState body;  // at the end of the last step (sampleSensors)
  io::PostureSample last;
  bool first = true;
  std::size_t steps = 0;
  const std::size_t every;
  double alone_step_s = 0.0;    // the theory alone: its step
  std::size_t next_sample = 1;  // the theory alone with longer steps: the next sample's index
  std::size_t done = 0;
  bool finished = false, summarised = false;
  double loop_s = 0.0;
  RunResult result;
  std::string summary_text;
};

void checkRun(const scene::Scene& sc, const RunOptions& opt) {
  checkControllerSource(sc, opt.controller);
  checkTheoryStep(sc, opt.reference && opt.theory);
  if (opt.reference) reference::checkStepStability(sc);
}

namespace {

RunOptions optionsOf(const SessionOptions& o, const ControllerFactory& controller) {
  RunOptions r;
  r.reference = o.reference;
  r.theory = o.theory;
  r.records = o.records;
  r.controller = controller;
  return r;
}

}  // namespace

RunSession::RunSession(const scene::Scene& scene, bool theory, const std::string& stream_dir, const ControllerFactory& controller)
    : RunSession(scene, SessionOptions{true, theory, true}, stream_dir, controller) {}

RunSession::RunSession(const scene::Scene& scene, const SessionOptions& options, const std::string& stream_dir,
                       const ControllerFactory& controller)
    : impl_((checkRun(scene, optionsOf(options, controller)), std::make_unique<Impl>(scene, options, stream_dir, controller))) {}

RunSession::RunSession(const scene::Scene& scene, const SessionOptions& options, const std::string& stream_dir,
                       const ControllerFactory& controller, Checked)
    : impl_(std::make_unique<Impl>(scene, options, stream_dir, controller)) {}

RunSession::~RunSession() = default;

std::size_t RunSession::totalSteps() const { return impl_->steps; }
std::size_t RunSession::stepsDone() const { return impl_->done; }
bool RunSession::finished() const { return impl_->finished; }
RunStatus RunSession::status() const { return impl_->result.status; }
const std::string& RunSession::message() const { return impl_->result.message; }
std::size_t RunSession::advance(std::size_t n, const std::atomic<bool>* stop) { return impl_->advance(n, stop); }
void RunSession::interrupt() { impl_->interrupt(); }
double RunSession::time() const { return impl_->time(); }

const RunResult& RunSession::finish() {
  if (!impl_->summarised) {
    impl_->interrupt();  // a no-op once finished
    impl_->buildSummary();
    impl_->summarised = true;
  }
  return impl_->result;
}

const std::string& RunSession::summaryJson() const { return impl_->summary_text; }

std::string RunSession::write(const std::string& out_dir) const {
  if (!impl_->summarised) throw std::logic_error("RunSession::write before finish()");
  io::StagedRun stage(out_dir, "castor (Python) Simulation.write");
  if (impl_->csv) impl_->csv->writeTo(stage.stagingDir(), "reference.csv");
  if (impl_->theory && impl_->theory->csv) impl_->theory->csv->writeTo(stage.stagingDir(), "theory.csv");
  stage.writeSummary(impl_->summary_text);
  stage.publish();
  return (fs::path(stage.dir()) / "summary.json").string();
}

namespace {
[[noreturn]] void noReference(const char* what) {
  throw std::logic_error(std::string("RunSession::") + what + " of a session of the theory alone");
}
}  // namespace

const scene::Scene& RunSession::scene() const { return impl_->sc; }
bool RunSession::hasReference() const { return !impl_->alone(); }
reference::ReferenceSimulation& RunSession::reference() {
  if (impl_->alone()) noReference("reference()");
  return *impl_->sim;
}
const reference::ReferenceSimulation& RunSession::reference() const {
  if (impl_->alone()) noReference("reference()");
  return *impl_->sim;
}
theory::TheorySimulation* RunSession::theory() { return impl_->theory ? &impl_->theory->sim : nullptr; }
const std::string& RunSession::theoryUnsupported() const { return impl_->theory_unsupported; }
bool RunSession::theoryRunning() const { return impl_->theory && impl_->theory->running; }
io::PostureSample RunSession::referencePosture() const {
  if (impl_->alone()) noReference("referencePosture()");
  return impl_->sim->posture(&impl_->last);
}
io::PostureSample RunSession::theoryPosture() const {
  if (!impl_->theory) throw std::logic_error("RunSession::theoryPosture without the theory");
  return impl_->theory->sim.posture(&impl_->theory->last);
}
const sensors::SensorSet* RunSession::referenceSensors() const { return impl_->sensors ? &*impl_->sensors : nullptr; }
const RowTable& RunSession::referenceRows() const {
  if (impl_->alone()) noReference("referenceRows()");
  return impl_->csv->table;
}
const RowTable* RunSession::theoryRows() const {
  return impl_->theory && impl_->theory->csv ? &impl_->theory->csv->table : nullptr;
}

void checkControllerSource(const scene::Scene& sc, const ControllerFactory& controller) {
  const bool external = sc.control.type == control::ControllerType::external;
  if (external && !controller)
    throw InputError(sc.path, "control.type",
                     "is \"external\": the controller comes from the program running the scene (app::RunOptions::controller, "
                     "see tools/examples/own_controller), and this one has none; expected none, heading_hold, pitch_hold or "
                     "depth_hold");
  if (!external && controller)
    throw InputError(sc.path, "control.type",
                     std::string("is \"") + control::controllerName(sc.control.type) +
                         "\", but the program supplies a controller of its own (RunOptions::controller); expected \"external\"");
}

void checkTheoryStep(const scene::Scene& sc, bool with_reference) {
  if (!with_reference || !(sc.theory.max_dt_s > 0.0)) return;
  const scene::KeyOrigin o = sc.origin("theory.max_dt");  // the file and line, or the --set
  throw InputError(
      o.file, o.where,
      "is " + numberText(sc.theory.max_dt_s) +
          " s, but the theory runs beside the reference, in step with it at simulation.dt = " + numberText(sc.dt_s) +
          " s; expected theory.max_dt only for the theory alone (castor run --no-reference, a sweep with simulators = "
          "\"theory\")");
}

RunResult runScene(const scene::Scene& sc, const RunOptions& opt) {
  checkRun(sc, opt);  // before the folder is touched
  checkRunLength(sc, !opt.reference, opt.allow_long);
  // The files go to a staging folder inside the output folder and are published together at the
  // end, so the folder never shows half of this run beside half of the previous one.
  std::unique_ptr<io::StagedRun> own_stage;
  io::StagedRun* stage = opt.staged;
  if (!stage) {
    own_stage = std::make_unique<io::StagedRun>(opt.out_dir, "castor run " + sc.path);
    stage = own_stage.get();
  }
  RunSession session(sc, SessionOptions{opt.reference, opt.theory, opt.records}, stage->stagingDir(), opt.controller,
                     RunSession::Checked{});
  Progress progress("castor run", opt.progress);
  while (!session.finished()) {
    session.advance(1024, opt.stop);
    std::ostringstream d;
    if (opt.reference) {
      d.precision(1);
      d << std::fixed << "t = " << session.time() << " / " << sc.duration_s << " s";
    } else {
      d << "theory only";
    }
    progress.update(static_cast<double>(session.stepsDone()) / static_cast<double>(session.totalSteps()), d.str());
  }
  progress.finish();
  RunResult result = session.finish();
  result.summary_path = (fs::path(stage->dir()) / "summary.json").string();
  stage->writeSummary(session.summaryJson());
  if (own_stage) own_stage->publish();
  return result;
}

}  // namespace castor::app
