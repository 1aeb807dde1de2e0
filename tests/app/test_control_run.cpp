// Tests the closed loop of plugin/src/app/run.cpp and plugin/src/control/ (docs/physics.md §4.9):
// type "none" and a controller that commands nothing leave every output as it was; closed-loop
// runs are deterministic; on a shortened cross-current scene heading_hold beats the open loop.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <deque>

#include "castor/app/run_session.hpp"
#include "castor/control/controllers.hpp"
#include "castor/core/errors.hpp"
#include "reference/world_fixture.hpp"

using namespace castor;

namespace {

struct Rows {
  app::RowTable ref, th;
};

Rows run(const std::vector<std::string>& sets, const std::string& file) {
  const scene::Scene sc = test::sceneWith(sets, file);
  app::RunSession s(sc, true, "");
  while (!s.finished()) s.advance(100000);
  EXPECT_EQ(s.finish().status, app::RunStatus::completed) << s.message();
  Rows r{s.referenceRows(), *s.theoryRows()};
  return r;
}

std::vector<double> column(const app::RowTable& t, const std::string& name) {
  const auto it = std::find(t.columns.begin(), t.columns.end(), name);
  EXPECT_NE(it, t.columns.end()) << name;
  const auto c = static_cast<std::size_t>(it - t.columns.begin());
  std::vector<double> v;
  for (std::size_t i = 0; i < t.rows(); ++i) v.push_back(t.values[i * t.columns.size() + c]);
  return v;
}

// The first n columns of every row (the columns a run without a controller has).
std::vector<double> leading(const app::RowTable& t, std::size_t n) {
  std::vector<double> v;
  for (std::size_t i = 0; i < t.rows(); ++i)
    v.insert(v.end(), t.values.begin() + static_cast<long>(i * t.columns.size()),
             t.values.begin() + static_cast<long>(i * t.columns.size() + n));
  return v;
}

// RMS of the yaw averaged over the last gait period, after t_from (the stroke's own yaw swing
// averages out; what is left is the heading the current pushes the robot to).
double cycleMeanYawRms(const app::RowTable& t, double t_from, double period_s) {
  const std::vector<double> time = column(t, "t"), yaw = column(t, "yaw");
  std::deque<double> window;
  double sum = 0.0, sq = 0.0;
  std::size_t n = 0;
  const auto per = static_cast<std::size_t>(std::lround(period_s / (time[1] - time[0])));
  for (std::size_t i = 0; i < time.size(); ++i) {
    window.push_back(yaw[i]);
    sum += yaw[i];
    if (window.size() > per) {
      sum -= window.front();
      window.pop_front();
    }
    if (time[i] >= t_from) {
      const double m = sum / static_cast<double>(window.size());
      sq += m * m;
      ++n;
    }
  }
  return std::sqrt(sq / static_cast<double>(n));
}

const std::vector<std::string> kShort = {"simulation.duration=6", "analysis.settle_time=2"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

TEST(ControlRun, TypeNoneAndAnIdleControllerChangeNothing) {
  const Rows open = run(kShort, "cross_current.toml");
  // No [control] table at all: the same bytes as type = "none".
  const Rows bare = run(with(kShort, {"control={}"}), "cross_current.toml");
  EXPECT_EQ(open.ref.columns, bare.ref.columns);
  EXPECT_EQ(open.ref.values, bare.ref.values);
  EXPECT_EQ(open.th.values, bare.th.values);
  // A controller with zero gains commands the identity: the physics is bit for bit the open
  // loop's, only the command columns are added.
  const Rows idle =
      run(with(kShort, {"control.type=heading_hold", "control.kp=0", "control.ki=0", "control.kd=0"}), "cross_current.toml");
  ASSERT_EQ(idle.ref.columns.size(), open.ref.columns.size() + control::ControlLoop::numColumns(2));
  EXPECT_EQ(leading(idle.ref, open.ref.columns.size()), open.ref.values);
  EXPECT_EQ(leading(idle.th, open.th.columns.size()), open.th.values);
  EXPECT_EQ(idle.ref.columns.back(), "cmd_frequency_hz");
}

TEST(ControlRun, ClosedLoopIsDeterministicAndBothSimulatorsRecordTheirCommands) {
  const std::vector<std::string> sets = with(kShort, {"control.type=heading_hold"});
  const Rows a = run(sets, "cross_current.toml"), b = run(sets, "cross_current.toml");
  EXPECT_EQ(a.ref.values, b.ref.values);
  EXPECT_EQ(a.th.values, b.th.values);
  const std::vector<double> left = column(a.ref, "cmd_amplitude_left"), left_th = column(a.th, "cmd_amplitude_left");
  EXPECT_NE(*std::max_element(left.begin(), left.end()), *std::min_element(left.begin(), left.end()));
  EXPECT_NE(*std::max_element(left_th.begin(), left_th.end()), *std::min_element(left_th.begin(), left_th.end()));
}

// The property of README's table on a 12 s cross-current run, after 6 s: the closed loop's RMS
// heading deviation is well under the open loop's, in both simulators (the default gains bring
// the heading back in about 4 s).
TEST(ControlRun, HeadingHoldBeatsTheOpenLoopInACrossCurrent) {
  const std::vector<std::string> sets = {"simulation.duration=12", "analysis.settle_time=2"};
  const Rows open = run(sets, "cross_current.toml");
  const Rows closed = run(with(sets, {"control.type=heading_hold"}), "cross_current.toml");
  for (bool theory : {false, true}) {
    const double o = cycleMeanYawRms(theory ? open.th : open.ref, 6.0, 1.0);
    const double c = cycleMeanYawRms(theory ? closed.th : closed.ref, 6.0, 1.0);
    EXPECT_LT(c, 0.7 * o) << (theory ? "theory" : "reference") << ": open " << o << " rad, closed " << c << " rad";
  }
}

namespace {

// A program's own controller (control.type = "external") that plays a fixed script on every
// channel: the stroke frequency steps to 1.2 f0 at t = 1 s, the legs' phase offset to 0.5 rad at
// 2 s, the left amplitude to 0.8 and both hip biases to 0.1 rad at 3 s. A script depends on time
// alone, so both simulators get the same commands and must still agree.
class Script : public control::Controller {
 public:
  explicit Script(double f0_hz) : f0_hz_(f0_hz) {}
  control::GaitModulation update(double t_s, const control::SensorReadings&) override {
    control::GaitModulation m;
    if (t_s >= 1.0) m.frequency_hz = 1.2 * f0_hz_;
    if (t_s >= 2.0) m.phase_offset_rad = 0.5;
    if (t_s >= 3.0) {
      m.amplitude_scale = {0.8, 1.0};
      m.hip_bias_rad = {0.1, 0.1};
    }
    return m;
  }

 private:
  double f0_hz_;
};

Rows runScripted(const std::vector<std::string>& sets) {
  const scene::Scene sc = test::sceneWith(sets);
  app::RunSession s(sc, true, "", [](const scene::Scene& scene) { return std::make_unique<Script>(scene.gait.frequency_hz); });
  while (!s.finished()) s.advance(100000);
  EXPECT_EQ(s.finish().status, app::RunStatus::completed) << s.message();
  return {s.referenceRows(), *s.theoryRows()};
}

double maxAbsDifference(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

// Times at which x crosses zero upwards (linear interpolation between samples).
std::vector<double> upCrossings(const std::vector<double>& t, const std::vector<double>& x) {
  std::vector<double> c;
  for (std::size_t i = 1; i < x.size(); ++i)
    if (x[i - 1] < 0.0 && x[i] >= 0.0) c.push_back(t[i - 1] + (t[i] - t[i - 1]) * (-x[i - 1]) / (x[i] - x[i - 1]));
  return c;
}

}  // namespace

// Every channel of the modulation, driven by a program's own controller through both simulators:
// the stroke's period follows the commanded frequency, the joint rates stay continuous across
// each command step, and the reference and the theory (whose leg-terms table the modulation
// bypasses) still agree as closely as in the open loop.
TEST(ControlRun, ScriptedFrequencyAndPhaseStepsAgreeInBothSimulators) {
  const std::vector<std::string> sets = {"simulation.duration=6", "analysis.settle_time=1", "control.type=external",
                                         "control.ideal_sensors=true"};
  const Rows r = runScripted(sets);
  const std::vector<double> t = column(r.ref, "t");
  const std::vector<double> freq = column(r.ref, "cmd_frequency_hz");
  EXPECT_DOUBLE_EQ(freq.back(), 1.2);
  EXPECT_DOUBLE_EQ(column(r.ref, "cmd_phase_offset_rad").back(), 0.5);
  EXPECT_EQ(column(r.th, "cmd_frequency_hz"), freq);

  // The left hip's stroke period after the frequency has settled (the filter's 2 Hz, the slew
  // rate's 0.4 s): 1 / 1.2 s, against 1 s before the step.
  const std::vector<double> qd = column(r.ref, "qd_left_hip_radps");
  std::vector<double> crossings = upCrossings(t, qd), late;
  for (double c : crossings)
    if (c > 2.5) late.push_back(c);
  ASSERT_GE(late.size(), 3u);
  const double period_s = (late.back() - late.front()) / static_cast<double>(late.size() - 1);
  EXPECT_NEAR(period_s, 1.0 / 1.2, 0.01);

  // Continuity: the largest change of a joint rate between samples is no larger than the open
  // loop's own (a jump of q-dot at a command step would show as an outlier).
  const Rows open = run({"simulation.duration=6", "analysis.settle_time=1"}, "alternate.toml");
  const std::vector<double> qd_open = column(open.ref, "qd_left_hip_radps");
  double jump = 0.0, jump_open = 0.0;
  for (std::size_t i = 1; i < qd.size(); ++i) jump = std::max(jump, std::abs(qd[i] - qd[i - 1]));
  for (std::size_t i = 1; i < qd_open.size(); ++i) jump_open = std::max(jump_open, std::abs(qd_open[i] - qd_open[i - 1]));
  EXPECT_LT(jump, 1.5 * 1.2 * jump_open);  // the faster stroke's rates are 1.2 x larger

  // The two simulators, same commands: within 0.25 deg (the open loop's errors are about 0.09 on
  // the robot with its hull's CFD damping, whose posture swings 2.4 times the earlier estimate's;
  // measured 0.17 here).
  for (const char* angle : {"roll", "pitch", "yaw"}) {
    const double e = maxAbsDifference(column(r.ref, angle), column(r.th, angle));
    const double deg = M_PI / 180.0;
    EXPECT_LT(e, 0.25 * deg) << angle << ": max |reference - theory| " << e / deg << " deg";
  }
}

TEST(ControlRun, AnExternalControllerNeedsTheProgramsFactoryAndTheSceneType) {
  const scene::Scene external = test::sceneWith(
      {"simulation.duration=1", "analysis.settle_time=0.5", "control.type=external", "control.ideal_sensors=true"});
  EXPECT_THROW({ app::RunSession s(external, true, ""); }, InputError);
  const scene::Scene hold =
      test::sceneWith({"simulation.duration=1", "analysis.settle_time=0.5", "control.type=heading_hold"}, "cross_current.toml");
  const app::ControllerFactory f = [](const scene::Scene& sc) { return std::make_unique<Script>(sc.gait.frequency_hz); };
  EXPECT_THROW({ app::RunSession s(hold, true, "", f); }, InputError);
  const scene::Scene none = test::sceneWith({"simulation.duration=1", "analysis.settle_time=0.5"});
  EXPECT_THROW({ app::RunSession s(none, true, "", f); }, InputError);
  try {
    app::RunSession s(external, true, "");
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("control.type"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("RunOptions::controller"), std::string::npos) << e.what();
  }
}

namespace {

// A program's controller for a robot of any legs: from t = 2 s it scales one leg's amplitude and
// biases another leg's hip, leaving the rest at the identity.
class OneLegScript : public control::Controller {
 public:
  OneLegScript(std::size_t legs, std::size_t scaled, std::size_t biased) : legs_(legs), scaled_(scaled), biased_(biased) {}
  control::GaitModulation update(double t_s, const control::SensorReadings&) override {
    control::GaitModulation m = control::GaitModulation::identity(legs_);
    if (t_s >= 2.0) {
      m.amplitude_scale[scaled_] = 1.3;
      m.hip_bias_rad[biased_] = 0.1;
    }
    return m;
  }

 private:
  std::size_t legs_, scaled_, biased_;
};

}  // namespace

// The four-flipper robot (tests/corpus/scenes/turtle.toml) under a controller that modulates one
// leg at a time: the record has each leg's command columns, the modulated legs' hips follow their
// own channel (over the last two cycles, long after the channels settle: the scaled hip's swing
// 1.3 times the others', the biased hip's mean at the bias) and the others are untouched.
TEST(ControlRun, EachLegOfAFourLegRobotFollowsItsOwnChannel) {
  const scene::Scene sc =
      test::sceneWith({"simulation.duration=6", "analysis.settle_time=1", "control.type=external", "control.ideal_sensors=true"},
                      "../tests/corpus/scenes/turtle.toml");
  ASSERT_EQ(sc.leg_names.size(), 4u);
  const std::size_t scaled = 2, biased = 1;  // rear_left, front_right
  app::RunSession s(sc, true, "", [&](const scene::Scene& scene) {
    return std::make_unique<OneLegScript>(scene.leg_names.size(), scaled, biased);
  });
  while (!s.finished()) s.advance(100000);
  ASSERT_EQ(s.finish().status, app::RunStatus::completed) << s.message();
  const app::RowTable ref = s.referenceRows(), th = *s.theoryRows();
  EXPECT_EQ(column(ref, "cmd_amplitude_rear_left").back(), 1.3);
  EXPECT_EQ(column(th, "cmd_hip_bias_front_right_rad").back(), 0.1);
  EXPECT_EQ(column(ref, "cmd_amplitude_front_left").back(), 1.0);
  EXPECT_EQ(column(ref, "cmd_hip_bias_rear_right_rad").back(), 0.0);

  const std::vector<double> t = column(ref, "t");
  const double amplitude = sc.joint_motions[0].amplitude_rad;
  for (std::size_t k = 0; k < 4; ++k) {
    const std::vector<double> q = column(ref, "q_" + sc.leg_names[k] + "_hip_rad");
    double lo = 1e9, hi = -1e9, sum = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < t.size(); ++i)
      if (t[i] > 4.0 + 1e-9) {
        lo = std::min(lo, q[i]);
        hi = std::max(hi, q[i]);
        sum += q[i];
        ++n;
      }
    // The reference tracks its targets to about 1 mrad here; the mean of whole cycles is the offset.
    const double swing = (k == scaled ? 1.3 : 1.0) * 2.0 * amplitude, mean = k == biased ? 0.1 : 0.0;
    EXPECT_NEAR(hi - lo, swing, 0.01 * swing) << sc.leg_names[k];
    EXPECT_NEAR(sum / n, mean, 0.005) << sc.leg_names[k];
  }
  // Both simulators, same commands: the same posture to 2 % of its swing.
  for (const char* angle : {"roll", "pitch", "yaw"}) {
    const std::vector<double> a = column(ref, angle);
    const double pp = *std::max_element(a.begin(), a.end()) - *std::min_element(a.begin(), a.end());
    EXPECT_LT(maxAbsDifference(a, column(th, angle)), 0.02 * pp) << angle;
  }
}
