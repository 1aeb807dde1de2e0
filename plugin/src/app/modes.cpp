#include "castor/app/modes.hpp"

#include <cmath>
#include <iomanip>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "castor/core/errors.hpp"
#include "castor/reference/reference_simulation.hpp"
#include "castor/robot/kinematics.hpp"
#include "castor/theory/theory_simulation.hpp"

namespace castor::app {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
const double kNaN = std::numeric_limits<double>::quiet_NaN();

// The gait's mean angle of each joint over one cycle after the start-up ramp (the warp of the
// power stroke makes it differ from the offset), by the midpoint rule on 2000 samples.
std::vector<double> meanJointAngles(const scene::Scene& sc) {
  const gait::Gait g = sc.makeGait();
  const double T = 1.0 / sc.gait.frequency_hz;
  const double t0 = (std::ceil(sc.gait.ramp_cycles) + 1.0) * T;
  const int n = 2000;
  std::vector<double> mean(g.numJoints(), 0.0);
  for (std::size_t j = 0; j < g.numJoints(); ++j)
    for (int k = 0; k < n; ++k) mean[j] += g.joint(j, t0 + (k + 0.5) * T / n).q_rad / n;
  return mean;
}

// One decay's samples: time and the angle (roll, pitch) or the yaw rate.
struct Decay {
  std::vector<double> t, x;
  bool diverged = false;
};

template <class Sample>
Decay recordDecay(std::size_t steps, int axis, Sample&& sample) {
  Decay d;
  d.t.reserve(steps + 1);
  d.x.reserve(steps + 1);
  for (std::size_t i = 0; i <= steps; ++i) {
    double t = 0.0;
    io::PostureSample p;
    if (!sample(i, t, p)) {
      d.diverged = true;
      break;
    }
    d.t.push_back(t);
    d.x.push_back(axis == 0 ? p.euler.roll_rad : axis == 1 ? p.euler.pitch_rad : p.omega_B.z());
  }
  return d;
}

// An oscillation's period, envelope decay and damping ratio from its extrema (header comment).
ModeEstimate readOscillation(const Decay& d, const std::string& axis, double min_amplitude_rad, double f_stroke) {
  ModeEstimate m;
  m.axis = axis;
  m.damped_period_s = m.natural_period_s = m.damping_ratio = m.decay_time_s = m.stroke_ratio = kNaN;
  if (d.diverged || d.x.size() < 5) return m;
  // Extrema, refined by the parabola through the three samples around each.
  std::vector<double> te, xe;
  for (std::size_t i = 1; i + 1 < d.x.size(); ++i) {
    const double a = d.x[i - 1], b = d.x[i], c = d.x[i + 1];
    if (!((b > a && b >= c) || (b < a && b <= c))) continue;
    const double den = a - 2.0 * b + c;
    const double s = den != 0.0 ? 0.5 * (a - c) / den : 0.0;  // offset in samples, |s| <= 1/2
    const double h = d.t[i + 1] - d.t[i];
    te.push_back(d.t[i] + s * h);
    xe.push_back(b - 0.25 * (a - c) * s);
  }
  if (xe.size() < 3) return m;
  // The equilibrium from the last three extrema (the centre of a decaying oscillation).
  const std::size_t n = xe.size();
  const double x_eq = 0.25 * (xe[n - 3] + 2.0 * xe[n - 2] + xe[n - 1]);
  std::vector<double> tk, lk;
  for (std::size_t k = 0; k < n; ++k) {
    const double a = std::abs(xe[k] - x_eq);
    if (a < min_amplitude_rad) break;  // past here the signal is the equilibrium's noise
    tk.push_back(te[k]);
    lk.push_back(std::log(a));
  }
  m.extrema = static_cast<int>(tk.size());
  if (tk.size() < 3) return m;
  // Half a damped period between successive extrema.
  m.damped_period_s = 2.0 * (tk.back() - tk.front()) / static_cast<double>(tk.size() - 1);
  // log |x_k| = c - sigma t_k, least squares.
  double st = 0, sl = 0, stt = 0, stl = 0;
  for (std::size_t k = 0; k < tk.size(); ++k) {
    st += tk[k];
    sl += lk[k];
    stt += tk[k] * tk[k];
    stl += tk[k] * lk[k];
  }
  const double N = static_cast<double>(tk.size());
  const double sigma = -(N * stl - st * sl) / (N * stt - st * st);
  const double omega_d = 2.0 * kPi / m.damped_period_s;
  const double omega_n = std::sqrt(omega_d * omega_d + sigma * sigma);
  m.natural_period_s = 2.0 * kPi / omega_n;
  m.damping_ratio = sigma / omega_n;
  m.decay_time_s = sigma > 0.0 ? 1.0 / sigma : std::numeric_limits<double>::infinity();
  m.stroke_ratio = f_stroke * m.natural_period_s;
  return m;
}

// The yaw rate's e-folding time from its initial value (interpolated).
ModeEstimate readYaw(const Decay& d) {
  ModeEstimate m;
  m.axis = "yaw";
  m.oscillatory = false;
  m.damped_period_s = m.natural_period_s = m.damping_ratio = m.stroke_ratio = 0.0;
  m.decay_time_s = kNaN;
  if (d.diverged || d.x.size() < 2 || d.x.front() == 0.0) return m;
  const double target = d.x.front() / std::exp(1.0);
  for (std::size_t i = 1; i < d.x.size(); ++i)
    if ((d.x[i] - target) * (d.x.front() > 0 ? 1.0 : -1.0) <= 0.0) {
      const double f = (d.x[i - 1] - target) / (d.x[i - 1] - d.x[i]);
      m.decay_time_s = d.t[i - 1] + f * (d.t[i] - d.t[i - 1]);
      m.extrema = static_cast<int>(i);
      return m;
    }
  return m;
}

scene::Scene decayScene(const scene::Scene& stopped, int axis, const ModesOptions& o) {
  scene::Scene s = stopped;
  s.initial_attitude = {};
  s.initial_velocity_W = Vec3::Zero();
  s.initial_angular_velocity_B = Vec3::Zero();
  if (axis == 0) s.initial_attitude.roll_rad = o.angle_deg * kDeg;
  if (axis == 1) s.initial_attitude.pitch_rad = o.angle_deg * kDeg;
  if (axis == 2) s.initial_angular_velocity_B = Vec3(0.0, 0.0, o.yaw_rate_radps);
  s.duration_s = o.duration_s;
  s.settle_time_s = 0.0;
  return s;
}

}  // namespace

scene::Scene stoppedAtMeanAngles(const scene::Scene& sc) {
  scene::Scene s = sc;
  const std::vector<double> mean = meanJointAngles(sc);
  for (std::size_t j = 0; j < s.joint_motions.size(); ++j) {
    s.joint_motions[j].offset_rad = mean[j];
    s.joint_motions[j].amplitude_rad = 0.0;
  }
  s.gait.type = gait::GaitType::none;  // joints at their offsets, webs extended
  s.control = control::ControlSpec{};  // open loop: nothing moves the joints
  return s;
}

ModesReport measureModes(const scene::Scene& sc, const ModesOptions& o) {
  if (sc.fixed_base)
    throw InputError(sc.robot.source_path, "robot.fixed_base",
                     "is true: a held body has no modes; expected a free-floating robot");
  ModesReport r;
  r.options = o;
  r.stroke_frequency_hz = sc.gait.frequency_hz;
  const scene::Scene stopped = stoppedAtMeanAngles(sc);
  r.joint_mean_rad.assign(stopped.joint_motions.size(), 0.0);
  Eigen::VectorXd q(static_cast<Eigen::Index>(stopped.robot.numJoints()));
  for (std::size_t j = 0; j < stopped.joint_motions.size(); ++j) {
    r.joint_mean_rad[j] = stopped.joint_motions[j].offset_rad;
    q[static_cast<Eigen::Index>(j)] = r.joint_mean_rad[j];
  }
  // Hydrostatics at the held angles, body (root link) frame.
  const std::vector<robot::Pose> T = robot::linkPoses(stopped.robot, robot::Pose::Identity(), q);
  Vec3 mc = Vec3::Zero(), vb = Vec3::Zero();
  double V = 0.0;
  for (std::size_t i = 0; i < stopped.robot.links.size(); ++i) {
    const robot::Inertial& in = stopped.robot.links[i].inertial;
    r.mass_kg += in.mass_kg;
    mc += in.mass_kg * (T[i] * in.com_L);
  }
  for (const scene::LinkBuoyancy& b : stopped.link_buoyancy) {
    V += b.volume_m3;
    vb += b.volume_m3 * (T[static_cast<std::size_t>(b.link)] * b.centre_L);
  }
  r.displaced_mass_kg = stopped.density_kgm3 * V;
  if (V > 0.0 && r.mass_kg > 0.0) r.buoyancy_from_mass_B = vb / V - mc / r.mass_kg;
  r.metacentric_height_m = r.buoyancy_from_mass_B.z();

  const double min_amp = o.min_amplitude_deg * kDeg;
  for (const char* which : {"reference", "theory"}) {
    SimulatorModes sm;
    sm.simulator = which;
    for (int axis = 0; axis < 3; ++axis) {
      const scene::Scene s = decayScene(stopped, axis, o);
      const std::size_t steps = s.numSteps();
      Decay d;
      if (sm.simulator == "reference") {
        reference::ReferenceSimulation sim(s);
        io::PostureSample prev = sim.posture(nullptr);
        d = recordDecay(steps, axis, [&](std::size_t i, double& t, io::PostureSample& p) {
          if (i > 0) sim.step();
          if (!sim.divergence().empty()) return false;
          prev = sim.posture(&prev);
          t = sim.time();
          p = prev;
          return true;
        });
      } else {
        theory::TheorySimulation sim(s);
        io::PostureSample prev = sim.posture(nullptr);
        d = recordDecay(steps, axis, [&](std::size_t i, double& t, io::PostureSample& p) {
          if (i > 0) sim.step();
          prev = sim.posture(&prev);
          t = sim.time();
          p = prev;
          return std::isfinite(p.euler.roll_rad) && std::isfinite(p.euler.pitch_rad) && std::isfinite(p.omega_B.z());
        });
      }
      sm.modes.push_back(axis < 2 ? readOscillation(d, axis == 0 ? "roll" : "pitch", min_amp, r.stroke_frequency_hz)
                                  : readYaw(d));
    }
    r.simulators.push_back(sm);
  }
  return r;
}

namespace {

std::string fixed(double x, int digits) {
  if (!std::isfinite(x)) return std::isnan(x) ? "n/a" : "inf";
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << x;
  return s.str();
}

}  // namespace

std::string modesMarkdown(const ModesReport& r) {
  std::ostringstream s;
  s << "Free decays with the gait stopped at its mean joint angles (webs extended): roll and pitch from "
    << fixed(r.options.angle_deg, 1) << " deg, yaw from a yaw rate of " << fixed(r.options.yaw_rate_radps, 2) << " rad/s.\n";
  s << "Metacentric height (centre of buoyancy above centre of mass, whole robot): " << fixed(r.metacentric_height_m * 1000.0, 2)
    << " mm; buoyancy minus weight " << fixed((r.displaced_mass_kg - r.mass_kg) * 9.81, 3) << " N (" << fixed(r.mass_kg, 3)
    << " kg robot, " << fixed(r.displaced_mass_kg, 3) << " kg displaced); stroke " << fixed(r.stroke_frequency_hz, 3)
    << " Hz.\n\n";
  s << "| simulator | mode | natural period | damped period | damping ratio | decay time | stroke / natural frequency |\n";
  s << "|---|---|---:|---:|---:|---:|---:|\n";
  for (const SimulatorModes& sm : r.simulators)
    for (const ModeEstimate& m : sm.modes) {
      if (m.oscillatory)
        s << "| " << sm.simulator << " | " << m.axis << " | " << fixed(m.natural_period_s, 3) << " s | "
          << fixed(m.damped_period_s, 3) << " s | " << fixed(m.damping_ratio, 3) << " | " << fixed(m.decay_time_s, 3) << " s | "
          << fixed(m.stroke_ratio, 3) << " |\n";
      else
        s << "| " << sm.simulator << " | " << m.axis << " | none (no restoring moment) | - | - | " << fixed(m.decay_time_s, 3)
          << " s (yaw rate) | - |\n";
    }
  return s.str();
}

std::string modesJson(const ModesReport& r) {
  using nlohmann::json;
  const auto num = [](double x) -> json { return std::isfinite(x) ? json(x) : json(nullptr); };
  json j;
  j["stroke_frequency_hz"] = r.stroke_frequency_hz;
  j["mass_kg"] = r.mass_kg;
  j["displaced_mass_kg"] = r.displaced_mass_kg;
  j["buoyancy_from_mass_B_m"] = {r.buoyancy_from_mass_B.x(), r.buoyancy_from_mass_B.y(), r.buoyancy_from_mass_B.z()};
  j["metacentric_height_m"] = r.metacentric_height_m;
  j["joint_mean_rad"] = r.joint_mean_rad;
  j["initial_angle_deg"] = r.options.angle_deg;
  j["initial_yaw_rate_radps"] = r.options.yaw_rate_radps;
  j["duration_s"] = r.options.duration_s;
  for (const SimulatorModes& sm : r.simulators)
    for (const ModeEstimate& m : sm.modes) {
      json e;
      e["oscillatory"] = m.oscillatory;
      if (m.oscillatory) {
        e["natural_period_s"] = num(m.natural_period_s);
        e["damped_period_s"] = num(m.damped_period_s);
        e["damping_ratio"] = num(m.damping_ratio);
        e["stroke_to_natural_frequency"] = num(m.stroke_ratio);
        e["extrema"] = m.extrema;
      }
      e["decay_time_s"] = num(m.decay_time_s);
      j["simulators"][sm.simulator][m.axis] = e;
    }
  return j.dump(2) + "\n";
}

}  // namespace castor::app
