// castor._castor: the Python binding of the run pipeline (app/run_session.hpp). The public API
// (castor/__init__.py) wraps it: scenes as dicts, records, castor.run, castor.env.
//
// Arrays: every array this module returns is a fresh copy (numpy owns it); none aliases the
// simulation's memory, so it stays valid after further steps and after the Simulation is gone.
// The GIL is released while the simulators step; it is taken back between chunks of steps to
// run Python's signal handlers (Ctrl-C raises KeyboardInterrupt between two steps, the state
// consistent) and the callbacks.

#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "castor/app/run.hpp"
#include "castor/app/run_session.hpp"
#include "castor/core/data_paths.hpp"
#include "castor/core/errors.hpp"
#include "castor/core/number_text.hpp"
#include "castor/reference/bullet_robot.hpp"
#include "castor/reference/reference_simulation.hpp"
#include "castor/reference/step_stability.hpp"
#include "castor/scene/scene_loader.hpp"
#include "castor/sensors/sensor_set.hpp"
#include "castor/theory/theory_simulation.hpp"
#if CASTOR_HAS_RENDER
#include "castor/app/live_view.hpp"
#include "castor/app/render_run.hpp"
#endif

namespace py = pybind11;
using castor::app::RunSession;

namespace {

// A Python argument of the kind a function takes, or a TypeError naming the function, the
// argument and the type it got (pybind11's own cast error names neither).
template <class T>
T argumentAs(const py::handle& o, const char* function, const char* argument, const char* expected) {
  try {
    return o.cast<T>();
  } catch (const py::cast_error&) {
    throw py::type_error(std::string(function) + ": " + argument + " must be " + expected + ", not " +
                         py::str(py::type::handle_of(o).attr("__name__")).cast<std::string>());
  }
}

// Steps between two looks at Python's signal flag: 0.25 s of simulated time at 1 kHz, about
// 1-2 ms of wall time, so Ctrl-C answers at once and the GIL round trip costs nothing measurable.
constexpr std::size_t kChunkSteps = 256;

py::array_t<double> vec(const double* v, std::size_t n) {
  py::array_t<double> a(static_cast<py::ssize_t>(n));
  std::copy(v, v + n, a.mutable_data());
  return a;
}
py::array_t<double> vec(const Eigen::VectorXd& v) { return vec(v.data(), static_cast<std::size_t>(v.size())); }
py::array_t<double> vec3(const castor::Vec3& v) { return vec(v.data(), 3); }

struct PyScene {
  std::shared_ptr<const castor::scene::Scene> scene;
};

PyScene loadScene(const std::string& path, const std::vector<std::string>& sets) {
  std::vector<castor::scene::Override> overrides;
  for (const auto& s : sets) overrides.push_back(castor::scene::parseOverride(s));
  auto sc = std::make_shared<const castor::scene::Scene>(castor::scene::loadScene(path, overrides));
  castor::reference::checkStepStability(*sc);  // refused at load, before any simulator is built from it
  return PyScene{sc};
}

py::list jointNames(const castor::scene::Scene& sc) {
  py::list l;
  for (const auto& j : sc.robot.joints) l.append(j.name);
  return l;
}
py::list footNames(const castor::scene::Scene& sc) {
  py::list l;
  for (const auto& f : sc.feet) l.append(sc.robot.links[static_cast<std::size_t>(f.link)].name);
  return l;
}

py::list legNames(const castor::scene::Scene& sc) {
  py::list l;
  for (const auto& n : sc.leg_names) l.append(n);
  return l;
}
// Per joint, the name of the leg whose phase moves it, None for a joint held at its offset.
py::list jointLegs(const castor::scene::Scene& sc) {
  py::list l;
  for (const auto& m : sc.joint_motions)
    if (m.leg >= 0 && static_cast<std::size_t>(m.leg) < sc.leg_names.size())
      l.append(sc.leg_names[static_cast<std::size_t>(m.leg)]);
    else
      l.append(py::none());
  return l;
}
// Per foot, the leg whose web schedule it follows.
py::list footLegs(const castor::scene::Scene& sc) {
  py::list l;
  for (const auto& f : sc.feet) l.append(sc.leg_names.at(static_cast<std::size_t>(f.leg)));
  return l;
}

py::dict posture(const castor::io::PostureSample& s, const char* prefix) {
  const std::string p(prefix);
  py::dict d;
  d[(p + "position_W_m").c_str()] = vec3(s.p_WBo);
  const double e[3] = {s.euler.roll_rad, s.euler.pitch_rad, s.euler.yaw_rad};
  d[(p + "posture_rad").c_str()] = vec(e, 3);
  d[(p + "velocity_B_mps").c_str()] = vec3(s.v_B);
  d[(p + "omega_B_radps").c_str()] = vec3(s.omega_B);
  return d;
}

// An input to the reference between two steps: what get_state records and set_state replays.
struct InputEvent {
  enum class Kind { offsets, wrench };
  Kind kind = Kind::offsets;
  std::size_t step = 0;  // given when this many steps were done (before the next one)
  Eigen::VectorXd offsets_rad;
  double filter_hz = 0.0;
  int link = 0;
  castor::Vec3 force_W_N = castor::Vec3::Zero(), point_W_m = castor::Vec3::Zero();
  bool at_com = false;
  bool operator==(const InputEvent& o) const {
    return kind == o.kind && step == o.step && link == o.link && at_com == o.at_com && filter_hz == o.filter_hz &&
           offsets_rad.size() == o.offsets_rad.size() && offsets_rad == o.offsets_rad && force_W_N == o.force_W_N &&
           point_W_m == o.point_W_m;
  }
};

// A Simulation's state at one instant, as the inputs that led there from t = 0 (the simulators
// are deterministic) and, to check the replay, the state itself.
struct SavedState {
  std::string scene_json;
  bool theory = true;
  std::optional<std::uint64_t> seed;
  std::size_t steps = 0;
  std::vector<InputEvent> events;
  std::size_t next_controller = 0, next_observer = 0;
  bool ended = false;
  std::vector<double> fingerprint;
};

class Simulation {
 public:
  Simulation(const PyScene& scene, bool theory, py::object controller, double controller_rate_hz, py::object observer,
             double observer_rate_hz, double offset_filter_hz)
      : base_scene_(scene.scene),
        scene_(scene.scene),
        controller_(std::move(controller)),
        observer_(std::move(observer)),
        filter_hz_(offset_filter_hz) {
    if (!scene_) throw std::invalid_argument("Simulation: no scene");
    if (!controller_.is_none() && theory)
      throw std::invalid_argument(
          "Simulation: a controller's joint target offsets drive the reference only; the theory prescribes the joints "
          "from the gait alone (and reads one tabulated gait period back), so it cannot follow them. Pass theory=False.");
    if (!(offset_filter_hz > 0.0) || !std::isfinite(offset_filter_hz))
      throw std::invalid_argument("Simulation: offset_filter_hz must be a positive number of Hz");
    // The drive steps the offsets' filter explicitly at simulation.dt, as the scene's
    // control.filter_hz (docs/scene_keys.md): 2 pi f dt < 0.3 keeps it stable.
    if (offset_filter_hz * scene_->dt_s > 0.05)
      throw std::invalid_argument("Simulation: offset_filter_hz is " + castor::numberText(offset_filter_hz) +
                                  " Hz: its filter is stepped at simulation.dt = " + castor::numberText(scene_->dt_s) +
                                  " s and needs 2 pi offset_filter_hz dt < 0.3; expected at most " +
                                  castor::numberText(0.05 / scene_->dt_s) + " Hz");
    controller_every_ = stepsPer(controller_, controller_rate_hz, "controller_rate_hz");
    observer_every_ = stepsPer(observer_, observer_rate_hz, "observer_rate_hz");
    theory_wanted_ = theory;
    session_ = std::make_unique<RunSession>(*scene_, theory, "");
  }

  double t() const { return session_->reference().time(); }
  std::size_t stepsDone() const { return session_->stepsDone(); }
  std::size_t totalSteps() const { return session_->totalSteps(); }
  bool finished() const { return session_->finished(); }
  std::string status() const {
    if (!session_->finished()) return "running";
    switch (session_->status()) {
      case castor::app::RunStatus::completed: return "completed";
      case castor::app::RunStatus::diverged: return "diverged";
      case castor::app::RunStatus::interrupted: return "interrupted";
    }
    return "?";
  }

  /// Advances to `target` steps (or the end), running the callbacks when they fall due.
  void advanceTo(std::size_t target) {
    Busy busy(busy_);
    target = std::min(target, session_->totalSteps());
    while (!session_->finished()) {
      const std::size_t done = session_->stepsDone();
      if (!controller_.is_none() && done == next_controller_) {
        callController();
        next_controller_ += controller_every_;
      }
      if (!observer_.is_none() && done == next_observer_) {
        observer_(t(), state());
        next_observer_ += observer_every_;
      }
      if (done >= target) break;
      std::size_t next = std::min(target, done + kChunkSteps);
      if (!controller_.is_none()) next = std::min(next, next_controller_);
      if (!observer_.is_none()) next = std::min(next, next_observer_);
      {
        py::gil_scoped_release release;
        session_->advance(next - done);
      }
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    }
  }

  /// A new run of the scene from t = 0, the callbacks' schedule from its start. seed: None keeps
  /// the scene's sensor seeds (the same run again); an integer seeds the IMU's noise with it and
  /// the depth sensor's with seed + 1.
  void reset(py::object seed) {
    Busy busy(busy_);
    std::optional<std::uint64_t> s;
    if (!seed.is_none()) {
      const long long v = argumentAs<long long>(seed, "reset", "seed", "an integer or None");
      if (v < 0) throw std::invalid_argument("reset: seed must be an integer >= 0 or None");
      s = static_cast<std::uint64_t>(v);
    }
    restart(s);
  }

  /// Everything a later set_state needs to come back to this instant exactly (see SavedState).
  std::shared_ptr<const SavedState> getState() const {
    auto st = std::make_shared<SavedState>();
    st->scene_json = base_scene_->as_run_json;
    st->theory = theory_wanted_;
    st->seed = seed_;
    st->steps = session_->stepsDone();
    st->events = events_;
    st->next_controller = next_controller_;
    st->next_observer = next_observer_;
    st->ended = session_->finished() && session_->status() == castor::app::RunStatus::interrupted;
    st->fingerprint = fingerprint();
    return st;
  }

  /// Back to a state get_state returned, bit for bit: the run is replayed from t = 0 with the
  /// same inputs (offsets, wrenches, seed) to the same step, callbacks not called; going forward
  /// along this simulation's own history it only steps on. Then checks the reproduced state.
  void setState(const std::shared_ptr<const SavedState>& st) {
    Busy busy(busy_);
    if (!st) throw std::invalid_argument("set_state: no state");
    if (st->scene_json != base_scene_->as_run_json)
      throw std::invalid_argument("set_state: the state is of another scene (or other overrides) than this Simulation's");
    if (st->theory != theory_wanted_)
      throw std::invalid_argument(std::string("set_state: the state was taken with theory=") + (st->theory ? "True" : "False") +
                                  ", this Simulation has theory=" + (theory_wanted_ ? "True" : "False"));
    if (st->ended)
      throw std::invalid_argument("set_state: the state was taken after summary() or write() ended that run; take it before");
    const bool same_history = st->seed == seed_ && !session_->finished() && st->steps >= session_->stepsDone() &&
                              st->events.size() >= events_.size() &&
                              std::equal(events_.begin(), events_.end(), st->events.begin());
    if (!same_history) restart(st->seed);
    std::size_t next = events_.size();
    for (; next < st->events.size(); ++next) {
      const InputEvent& e = st->events[next];
      replayTo(e.step);
      applyEvent(e);
      events_.push_back(e);
    }
    replayTo(st->steps);
    next_controller_ = st->next_controller;
    next_observer_ = st->next_observer;
    if (fingerprint() != st->fingerprint)
      throw std::runtime_error("set_state: replaying the run did not reproduce the saved state at t = " + std::to_string(t()) +
                               " s (a nondeterministic input?)");
  }

  /// A force on a link for the next internal step only, at a point (world frame; default the
  /// link's centre of mass), as a moment about its centre of mass.
  void applyWrench(py::object link, py::object force_W, py::object point_W) {
    requireRunning("apply_wrench");
    InputEvent e;
    e.kind = InputEvent::Kind::wrench;
    e.step = session_->stepsDone();
    e.link = linkIndex(link);
    e.force_W_N = vec3In(force_W, "apply_wrench: force_W");
    if (point_W.is_none()) {
      e.at_com = true;
    } else {
      e.point_W_m = vec3In(point_W, "apply_wrench: point_W");
    }
    applyEvent(e);
    events_.push_back(e);
  }

  void step(long long n) {
    if (n < 0) throw std::invalid_argument("step: n must be >= 0");
    requireRunning("step");
    advanceTo(session_->stepsDone() + static_cast<std::size_t>(n));
  }

  void run(py::object until) {
    requireRunning("run");
    std::size_t target = session_->totalSteps();
    if (!until.is_none()) {
      const double u = argumentAs<double>(until, "run", "until", "a time in seconds or None");
      if (!std::isfinite(u) || u < 0.0) throw std::invalid_argument("run: until must be a time >= 0 s");
      target = static_cast<std::size_t>(std::llround(u / scene_->dt_s));
    }
    advanceTo(target);
  }

  void setJointOffsets(py::object offsets) {
    if (session_->theory())
      throw std::invalid_argument(
          "set_joint_offsets: the theory cannot follow target offsets; make the Simulation with theory=False");
    requireRunning("set_joint_offsets");
    applyOffsets(offsets, "set_joint_offsets");
  }

  py::dict state() const {
    const castor::reference::ReferenceSimulation& r = session_->reference();
    py::dict d = posture(session_->referencePosture(), "");
    d["t"] = r.time();
    d["q_rad"] = vec(r.jointPositions());
    d["qd_radps"] = vec(r.jointVelocities());
    d["tau_Nm"] = vec(r.jointTorques());
    d["target_offset_rad"] = vec(r.jointTargetOffsets());
    d["power_W"] = vec(Eigen::VectorXd(r.jointTorques().cwiseProduct(r.jointVelocities())));
    if (const castor::sensors::SensorSet* s = session_->referenceSensors()) {
      // The held readings (zero-order hold at each sensor's own rate), as in reference.csv.
      if (const castor::sensors::Imu* imu = s->imu()) {
        d["imu_gyro_radps"] = vec3(imu->last().gyro_radps_S);
        d["imu_acc_mps2"] = vec3(imu->last().specific_force_mps2_S);
      }
      if (const castor::sensors::DepthSensor* depth = s->depth()) d["depth_m"] = depth->last();
    }
    const auto& feet = r.feet();
    const py::ssize_t nf = static_cast<py::ssize_t>(feet.size());
    py::array_t<double> drag({nf, py::ssize_t(3)}), lift({nf, py::ssize_t(3)}), alpha(nf), area(nf);
    for (py::ssize_t i = 0; i < nf; ++i) {
      const auto& f = feet[static_cast<std::size_t>(i)];
      for (py::ssize_t k = 0; k < 3; ++k) {
        drag.mutable_at(i, k) = f.drag_N[k];
        lift.mutable_at(i, k) = f.lift_N[k];
      }
      alpha.mutable_at(i) = f.alpha_rad();
      area.mutable_at(i) = f.area_m2;
    }
    d["foot_drag_W_N"] = drag;
    d["foot_lift_W_N"] = lift;
    d["foot_alpha_rad"] = alpha;
    d["foot_area_m2"] = area;
    if (const_cast<RunSession&>(*session_).theory()) {
      py::dict th = posture(session_->theoryPosture(), "theory_");
      for (auto item : th) d[item.first] = item.second;
    }
    return d;
  }

  static py::dict table(const castor::app::RowTable& t) {
    py::dict d;
    const std::size_t rows = t.rows(), cols = t.columns.size();
    for (std::size_t c = 0; c < cols; ++c) {
      py::array_t<double> a(static_cast<py::ssize_t>(rows));
      double* out = a.mutable_data();
      for (std::size_t i = 0; i < rows; ++i) out[i] = t.values[i * cols + c];
      d[t.columns[c].c_str()] = a;
    }
    return d;
  }
  py::dict referenceRecord() const { return table(session_->referenceRows()); }
  py::object theoryRecord() const {
    const castor::app::RowTable* t = session_->theoryRows();
    return t ? py::object(table(*t)) : py::object(py::none());
  }

  std::string summaryJson() {
    Busy busy(busy_);
    session_->finish();
    return session_->summaryJson();
  }

  std::string write(const std::string& out_dir) {
    Busy busy(busy_);
    session_->finish();
    py::gil_scoped_release release;
    return session_->write(out_dir);
  }

  RunSession& session() { return *session_; }
  const std::shared_ptr<const castor::scene::Scene>& scenePtr() const { return scene_; }
  std::string message() const { return session_->message(); }
  const std::string& theoryUnsupported() const { return session_->theoryUnsupported(); }
  py::list joints() const { return jointNames(*scene_); }
  py::list feet() const { return footNames(*scene_); }
  double dt() const { return scene_->dt_s; }
  double duration() const { return scene_->duration_s; }
  bool theoryOn() const { return const_cast<RunSession&>(*session_).theory() != nullptr; }

 private:
  // One call at a time: the GIL is released while stepping, so another thread could otherwise
  // read the state mid-step.
  struct Busy {
    explicit Busy(bool& b) : b_(b) {
      if (b_) throw std::runtime_error("Simulation is busy (stepping in another thread or in a callback)");
      b_ = true;
    }
    ~Busy() { b_ = false; }
    bool& b_;
  };

  std::size_t stepsPer(const py::object& f, double rate_hz, const char* name) const {
    if (f.is_none()) return 0;
    if (!PyCallable_Check(f.ptr()))
      throw std::invalid_argument(std::string("Simulation: the callback for ") + name + " is not callable");
    if (!(rate_hz > 0.0) || !std::isfinite(rate_hz))
      throw std::invalid_argument(std::string("Simulation: ") + name + " must be > 0");
    const double steps = 1.0 / (rate_hz * scene_->dt_s);
    const auto every = static_cast<std::size_t>(std::llround(steps));
    if (every < 1 || std::abs(steps - static_cast<double>(every)) > 1e-6 * steps)
      throw std::invalid_argument(std::string("Simulation: ") + name + " must divide the step rate " +
                                  std::to_string(1.0 / scene_->dt_s) + " Hz into whole steps");
    return every;
  }

  void requireRunning(const char* what) const {
    if (session_->finished())
      throw std::runtime_error(std::string(what) + ": the run has ended (" + status() + " at t = " + std::to_string(t()) + " s)");
  }

  void callController() {
    py::object out = controller_(t(), state());
    if (!out.is_none()) applyOffsets(out, "controller");
  }

  // The session again from t = 0 (with the sensors' seeds when given) and no inputs yet.
  void restart(std::optional<std::uint64_t> seed) {
    if (seed) {
      auto sc = std::make_shared<castor::scene::Scene>(*base_scene_);
      if (sc->sensors.imu) sc->sensors.imu->seed = *seed;
      if (sc->sensors.depth) sc->sensors.depth->seed = *seed + 1;
      scene_ = sc;
    } else {
      scene_ = base_scene_;
    }
    session_.reset();  // the old session references the old scene
    session_ = std::make_unique<RunSession>(*scene_, theory_wanted_, "");
    seed_ = seed;
    events_.clear();
    next_controller_ = next_observer_ = 0;
  }

  void replayTo(std::size_t steps) {
    while (session_->stepsDone() < steps && !session_->finished()) {
      const std::size_t before = session_->stepsDone();
      {
        py::gil_scoped_release release;
        session_->advance(std::min(steps - before, kChunkSteps));
      }
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    }
  }

  void applyEvent(const InputEvent& e) {
    castor::reference::ReferenceSimulation& r = session_->reference();
    if (e.kind == InputEvent::Kind::offsets) {
      r.setJointTargetOffsets(e.offsets_rad, e.filter_hz);
      return;
    }
    const std::vector<castor::reference::LinkState>& links = r.robot().currentLinkStates();
    const castor::Vec3 com_W = links.at(static_cast<std::size_t>(e.link)).p_WPo;
    std::vector<castor::Wrench> w(links.size());
    w[static_cast<std::size_t>(e.link)].force_N = e.force_W_N;
    if (!e.at_com) w[static_cast<std::size_t>(e.link)].moment_Nm = (e.point_W_m - com_W).cross(e.force_W_N);
    r.robot().addLinkWrenches(w);  // Bullet adds them to the next step's forces, then clears them
  }

  int linkIndex(const py::object& link) const {
    const auto& links = scene_->robot.links;
    if (py::isinstance<py::str>(link)) {
      const std::string name = link.cast<std::string>();
      const int i = scene_->robot.linkIndex(name);
      if (i < 0) {
        std::string names;
        for (const auto& l : links) names += (names.empty() ? "" : ", ") + l.name;
        throw std::invalid_argument("apply_wrench: no link '" + name + "'; the robot's links are " + names);
      }
      return i;
    }
    const long long i = argumentAs<long long>(link, "apply_wrench", "link", "a link's name or index");
    if (i < 0 || i >= static_cast<long long>(links.size()))
      throw std::invalid_argument("apply_wrench: link index " + std::to_string(i) + " is not in 0.." +
                                  std::to_string(links.size() - 1));
    return static_cast<int>(i);
  }

  static castor::Vec3 vec3In(const py::object& o, const char* what) {
    auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(o);
    if (!a || a.ndim() != 1 || a.shape(0) != 3) throw std::invalid_argument(std::string(what) + ": expected 3 numbers (x, y, z)");
    const castor::Vec3 v(a.at(0), a.at(1), a.at(2));
    if (!v.allFinite()) throw std::invalid_argument(std::string(what) + ": must be finite");
    return v;
  }

  // The state that decides every later step, as bits: time, the multibody's pose and rates, the
  // joints', the drive's offsets and torques, the feet's loads, the theory's posture.
  std::vector<double> fingerprint() const {
    const castor::reference::ReferenceSimulation& r = session_->reference();
    std::vector<double> f{r.time(), static_cast<double>(session_->stepsDone())};
    const auto body = r.bodyFrameState();
    auto add = [&f](const auto& m) { f.insert(f.end(), m.data(), m.data() + m.size()); };
    add(body.R_WB);
    add(body.p_WBo);
    add(body.v_W);
    add(body.omega_W);
    add(r.jointPositions());
    add(r.jointVelocities());
    add(r.jointTorques());
    add(r.jointTargetOffsets());
    for (const auto& ft : r.feet()) {
      add(ft.drag_N);
      add(ft.lift_N);
    }
    if (const_cast<RunSession&>(*session_).theory()) {
      const castor::io::PostureSample p = session_->theoryPosture();
      add(p.p_WBo);
      add(p.v_B);
      add(p.omega_B);
      f.push_back(p.euler.roll_rad);
      f.push_back(p.euler.pitch_rad);
      f.push_back(p.euler.yaw_rad);
    }
    return f;
  }

  void applyOffsets(const py::object& offsets, const char* who) {
    const auto n = static_cast<py::ssize_t>(scene_->robot.numJoints());
    py::array_t<double, py::array::c_style | py::array::forcecast> a =
        py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(offsets);
    if (!a || a.ndim() != 1 || a.shape(0) != n)
      throw std::invalid_argument(std::string(who) + ": expected one target offset per joint (" + std::to_string(n) +
                                  " values, rad, in the order of Simulation.joint_names)");
    Eigen::VectorXd o(n);
    for (py::ssize_t j = 0; j < n; ++j) o[j] = a.at(j);
    if (!o.allFinite()) throw std::invalid_argument(std::string(who) + ": target offsets must be finite");
    InputEvent e;
    e.kind = InputEvent::Kind::offsets;
    e.step = session_->stepsDone();
    e.offsets_rad = o;
    e.filter_hz = filter_hz_;
    applyEvent(e);
    events_.push_back(e);
  }

  std::shared_ptr<const castor::scene::Scene> base_scene_;  // as loaded
  std::shared_ptr<const castor::scene::Scene> scene_;       // what the session runs: base_scene_ or a reseeded copy
  std::optional<std::uint64_t> seed_;
  std::vector<InputEvent> events_;  // every input since the last reset, in order
  py::object controller_, observer_;
  double filter_hz_;
  std::size_t controller_every_ = 0, observer_every_ = 0, next_controller_ = 0, next_observer_ = 0;
  bool theory_wanted_ = true;
  bool busy_ = false;
  std::unique_ptr<RunSession> session_;
};

#if CASTOR_HAS_RENDER
castor::app::LivePictureOptions pictureOptions(const castor::scene::Scene& sc, int width, int height, const std::string& camera,
                                               double distance_m, bool hud, bool forces, const std::string& gl) {
  castor::app::LivePictureOptions o;
  o.width = width;
  o.height = height;
  o.camera = castor::app::liveCameraRig(sc, castor::render::parseCameraMode(camera.empty() ? sc.render.camera : camera, "camera"),
                                        distance_m);
  o.hud = hud;
  o.foot_forces = forces;
  o.gl = castor::render::parseGlBackend(gl, "gl");
  return o;
}

// castor.Renderer: off-screen pictures of a Simulation as it is now, by the renderer castor
// render uses (the live module).
class PyRenderer {
 public:
  PyRenderer(py::object sim, int width, int height, const std::string& camera, double distance_m, bool hud, bool forces,
             const std::string& gl)
      : owner_(std::move(sim)),
        sim_(argumentAs<Simulation*>(owner_, "Renderer", "sim", "a castor.Simulation")),
        scene_(sim_->scenePtr()) {
    renderer_ = std::make_unique<castor::app::LiveRenderer>(
        *scene_, pictureOptions(*scene_, width, height, camera, distance_m, hud, forces, gl));
  }
  py::array_t<std::uint8_t> render() {
    const castor::render::Frame f = castor::app::liveFrame(sim_->session());
    py::array_t<std::uint8_t> a(
        {static_cast<py::ssize_t>(renderer_->height()), static_cast<py::ssize_t>(renderer_->width()), py::ssize_t(3)});
    std::uint8_t* out = a.mutable_data();
    {
      py::gil_scoped_release release;
      renderer_->render(f, out);
    }
    return a;
  }
  int width() const { return renderer_->width(); }
  int height() const { return renderer_->height(); }

 private:
  py::object owner_;  // keeps the Simulation alive
  Simulation* sim_;
  std::shared_ptr<const castor::scene::Scene> scene_;  // the robot the renderer drew its meshes from
  std::unique_ptr<castor::app::LiveRenderer> renderer_;
};

void view(py::object sim_object, int width, int height, const std::string& camera, double distance_m, double speed, bool paused,
          py::object pause_at, const std::string& screenshot, bool close, const std::string& gl) {
  Simulation& sim = *argumentAs<Simulation*>(sim_object, "view", "sim", "a castor.Simulation");
  castor::app::ViewRequest r;
  const castor::scene::Scene& sc = *sim.scenePtr();
  r.picture = pictureOptions(sc, width, height, camera, distance_m, true, true, gl);
  r.speed = speed;
  r.start_paused = paused;
  r.pause_at_s = pause_at.is_none() ? -1.0 : argumentAs<double>(pause_at, "view", "pause_at", "a time in seconds or None");
  r.screenshot_path = screenshot;
  r.close_after_screenshot = close;
  std::exception_ptr failure;
  castor::app::viewSession(
      sim.session(), r,
      [&](std::size_t n) {
        if (sim.finished()) return true;  // the window stays open on a finished run
        try {
          sim.step(static_cast<long long>(n));  // the callbacks run as in step(); Ctrl-C raises between steps
          return true;
        } catch (...) {
          failure = std::current_exception();
          return false;
        }
      },
      [&] {  // paused, nothing steps: Ctrl-C still closes the window
        if (PyErr_CheckSignals() == 0) return true;
        try {
          throw py::error_already_set();
        } catch (...) {
          failure = std::current_exception();
        }
        return false;
      });
  if (failure) std::rethrow_exception(failure);
}

std::string render(const std::string& out_dir, const PyScene& scene, const std::string& camera) {
  castor::app::RenderRunOptions o;
  const castor::scene::Scene& sc = *scene.scene;
  o.camera = castor::render::parseCameraMode(camera.empty() ? sc.render.camera : camera, "camera");
  o.width = sc.render.width;
  o.height = sc.render.height;
  o.fps = sc.render.fps;
  o.still_times_s = sc.render.still_times_s;  // as castor run --video: else one at the settle time
  if (o.still_times_s.empty()) o.still_times_s.push_back(sc.settle_time_s);
  o.gl = castor::render::parseGlBackend(sc.render.gl, "render.gl");
  o.progress = false;
  castor::app::RenderRunResult r;
  {
    py::gil_scoped_release release;
    r = castor::app::renderRun(out_dir, o);
  }
  return r.video_path;
}
#endif

}  // namespace

PYBIND11_MODULE(_castor, m) {
  m.doc() = "castor's native core: scenes, the steppable run pipeline (reference and theory), rendering.";
  static py::exception<castor::InputError> input_error(m, "InputError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const castor::InputError& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    } catch (const castor::WriteError& e) {
      PyErr_SetString(PyExc_OSError, e.what());  // the path, what it held and the system's reason
    }
  });
  input_error.doc() =
      "Bad input (scene file, override, URDF, table, output folder): the message names the file, the key or line, "
      "what was found and what was expected, as `castor` prints it before exiting with status 2.";

  py::class_<PyScene>(m, "_Scene", "A loaded, validated scene (use castor.load_scene).")
      .def_property_readonly("path", [](const PyScene& s) { return s.scene->path; })
      .def_property_readonly("as_run_json", [](const PyScene& s) { return s.scene->as_run_json; })
      .def_property_readonly("dt", [](const PyScene& s) { return s.scene->dt_s; })
      .def_property_readonly("duration", [](const PyScene& s) { return s.scene->duration_s; })
      .def_property_readonly("sample_rate_hz", [](const PyScene& s) { return s.scene->sample_rate_hz; })
      .def_property_readonly("settle_time", [](const PyScene& s) { return s.scene->settle_time_s; })
      .def_property_readonly("joint_names", [](const PyScene& s) { return jointNames(*s.scene); })
      .def_property_readonly("foot_names", [](const PyScene& s) { return footNames(*s.scene); })
      .def_property_readonly("leg_names", [](const PyScene& s) { return legNames(*s.scene); })
      .def_property_readonly("joint_legs", [](const PyScene& s) { return jointLegs(*s.scene); })
      .def_property_readonly("foot_legs", [](const PyScene& s) { return footLegs(*s.scene); });

  m.def("data_dir", &castor::dataDir,
        "castor's data folder (scenes/, meshes/, data/): share/castor of this installation, or the source tree of a build "
        "tree; $CASTOR_DATA_DIR overrides it.");
  m.def("scene_path", &castor::shippedScenePath, py::arg("name"),
        "The path of a shipped scene by name, e.g. scene_path('alternate'); InputError naming the shipped ones otherwise.");
  m.def(
      "_shipped_scenes",
      [] {
        py::list l;
        for (const castor::ShippedScene& s : castor::shippedScenes()) l.append(py::make_tuple(s.name, s.path, s.description));
        return l;
      },
      "(name, path, first comment line) of each shipped scene.");
  m.def("_resolve_scene", &castor::resolveSceneArgument, py::arg("argument"));
  m.def("_load_scene", &loadScene, py::arg("path"), py::arg("sets"),
        "Loads a scene with overrides 'key=value' (TOML values), as `castor run --set`.");

  py::class_<SavedState, std::shared_ptr<SavedState>>(m, "_SavedState")
      .def_property_readonly("steps_done", [](const SavedState& st) { return st.steps; })
      .def_property_readonly("seed", [](const SavedState& st) { return st.seed; })
      .def_property_readonly("inputs", [](const SavedState& st) { return st.events.size(); });

  py::class_<Simulation>(m, "_Simulation", py::dynamic_attr())
      .def(py::init<const PyScene&, bool, py::object, double, py::object, double, double>(), py::arg("scene"),
           py::arg("theory") = true, py::arg("controller") = py::none(), py::arg("controller_rate_hz") = 100.0,
           py::arg("observer") = py::none(), py::arg("observer_rate_hz") = 100.0, py::arg("offset_filter_hz") = 5.0)
      .def("reset", &Simulation::reset, py::arg("seed") = py::none(),
           "A new run of the scene from t = 0 (the record starts again, the callbacks' schedule too). seed=None keeps the "
           "scene's sensor seeds, so the run is the same again; an integer seeds the IMU's noise with it and the depth "
           "sensor's with seed + 1 (the simulators have no other randomness).")
      .def("_get_state", &Simulation::getState)
      .def("_set_state", &Simulation::setState, py::arg("state"))
      .def("apply_wrench", &Simulation::applyWrench, py::arg("link"), py::arg("force_W"), py::arg("point_W") = py::none(),
           "Pushes a link (URDF name or index) with force_W (N, world frame) at point_W (m, world frame; default the "
           "link's centre of mass) during the next internal step only; call it before each step it should act in. The "
           "joint drive does not know of it (a disturbance).")
      .def("step", &Simulation::step, py::arg("n") = 1,
           "Advances n internal steps of scene.dt (fewer at the scene's end or a divergence), running the callbacks "
           "that fall due. The GIL is released while stepping; Ctrl-C raises KeyboardInterrupt between two steps.")
      .def("_run", &Simulation::run, py::arg("until") = py::none())
      .def("state", &Simulation::state, "The state now as a dict of new numpy arrays (see help(castor.Simulation)).")
      .def("set_joint_offsets", &Simulation::setJointOffsets, py::arg("offsets"),
           "Commands one joint-target offset per joint (rad, joint_names order), followed through the drive's "
           "offset filter; needs theory=False.")
      .def("_reference_record", &Simulation::referenceRecord)
      .def("_theory_record", &Simulation::theoryRecord)
      .def("_summary_json", &Simulation::summaryJson)
      .def("_write", &Simulation::write, py::arg("out_dir"))
      .def_property_readonly("t", &Simulation::t, "Simulated time, s.")
      .def_property_readonly("steps_done", &Simulation::stepsDone, "Internal steps taken.")
      .def_property_readonly("total_steps", &Simulation::totalSteps, "Internal steps of the whole scene.")
      .def_property_readonly("finished", &Simulation::finished)
      .def_property_readonly("status", &Simulation::status, "running, completed, diverged or interrupted.")
      .def_property_readonly("message", &Simulation::message, "Why the run stopped early ('' otherwise).")
      .def_property_readonly("theory", &Simulation::theoryOn, "Whether the theory steps alongside.")
      .def_property_readonly("theory_skipped_reason", &Simulation::theoryUnsupported,
                             "Why the theory was skipped for this scene ('' if it runs or was not asked for).")
      .def_property_readonly("joint_names", &Simulation::joints)
      .def_property_readonly("foot_names", &Simulation::feet)
      .def_property_readonly("dt", &Simulation::dt)
      .def_property_readonly("duration", &Simulation::duration);

#if CASTOR_HAS_RENDER
  m.def("_render", &render, py::arg("out_dir"), py::arg("scene"), py::arg("camera") = "");
  py::class_<PyRenderer>(m, "_Renderer")
      .def(py::init<py::object, int, int, const std::string&, double, bool, bool, const std::string&>(), py::arg("sim"),
           py::arg("width"), py::arg("height"), py::arg("camera"), py::arg("distance"), py::arg("hud"), py::arg("forces"),
           py::arg("gl"))
      .def("render", &PyRenderer::render)
      .def_property_readonly("width", &PyRenderer::width)
      .def_property_readonly("height", &PyRenderer::height);
  m.def("_view", &view, py::arg("sim"), py::arg("width"), py::arg("height"), py::arg("camera"), py::arg("distance"),
        py::arg("speed"), py::arg("paused"), py::arg("pause_at"), py::arg("screenshot"), py::arg("close"), py::arg("gl"));
  m.attr("has_render") = true;
#else
  m.attr("has_render") = false;
#endif
}
