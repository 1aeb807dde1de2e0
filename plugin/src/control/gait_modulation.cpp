#include "castor/control/gait_modulation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace castor::control {

namespace {

constexpr double kTwoPi = 2.0 * M_PI;

double slew(double value, double target, double max_step) { return value + std::clamp(target - value, -max_step, max_step); }

// Semi-implicit Euler on o'' = w^2 (s - o) - 2 w o': the rate first, then the value with the new
// rate (stable and well damped while w dt << 1; 2 Hz at 1 kHz: 0.013).
void filterStep(Channel& c, double s, double w, double dt) {
  c.dd = w * w * (s - c.v) - 2.0 * w * c.d;
  c.d += c.dd * dt;
  c.v += c.d * dt;
}

}  // namespace

GaitModulation GaitModulation::identity(std::size_t legs) {
  GaitModulation m;
  m.amplitude_scale.assign(legs, 1.0);
  m.hip_bias_rad.assign(legs, 0.0);
  return m;
}

ModulationState ModulationState::identity(std::size_t legs, double f0_hz) {
  ModulationState s;
  s.amplitude_scale.assign(legs, Channel{1.0});
  s.hip_bias_rad.assign(legs, Channel{});
  s.frequency_hz.v = f0_hz;
  return s;
}

ModulationState ModulationState::at(double tau_s) const {
  ModulationState s = *this;
  for (std::size_t k = 0; k < amplitude_scale.size(); ++k) {
    s.amplitude_scale[k] = amplitude_scale[k].at(tau_s);
    s.hip_bias_rad[k] = hip_bias_rad[k].at(tau_s);
  }
  s.phase_offset_rad = phase_offset_rad.at(tau_s);
  s.frequency_hz = frequency_hz.at(tau_s);
  s.extra_phase_rad = extra_phase_rad.at(tau_s);
  s.t0_s = t0_s + tau_s;
  return s;
}

bool ModulationState::isIdentity(double f0_hz) const {
  auto rest = [](const Channel& c, double v) { return c.v == v && c.d == 0.0 && c.dd == 0.0; };
  for (std::size_t k = 0; k < amplitude_scale.size(); ++k)
    if (!rest(amplitude_scale[k], 1.0) || !rest(hip_bias_rad[k], 0.0)) return false;
  return rest(phase_offset_rad, 0.0) && rest(frequency_hz, f0_hz) && rest(extra_phase_rad, 0.0);
}

GaitModulation clampToBounds(const GaitModulation& c, const ModulationLimits& l, double f0_hz) {
  if (c.hip_bias_rad.size() != c.amplitude_scale.size())
    throw std::invalid_argument("gait modulation: " + std::to_string(c.amplitude_scale.size()) + " amplitude scales but " +
                                std::to_string(c.hip_bias_rad.size()) + " hip biases; expected one of each per leg");
  GaitModulation out = GaitModulation::identity(c.numLegs());
  auto finite = [](double x, double fallback) { return std::isfinite(x) ? x : fallback; };
  for (std::size_t k = 0; k < c.numLegs(); ++k) {
    out.amplitude_scale[k] = std::clamp(finite(c.amplitude_scale[k], 1.0), l.amplitude_scale_min, l.amplitude_scale_max);
    out.hip_bias_rad[k] = std::clamp(finite(c.hip_bias_rad[k], 0.0), l.hip_bias_min_rad, l.hip_bias_max_rad);
  }
  out.phase_offset_rad = std::clamp(finite(c.phase_offset_rad, 0.0), l.phase_offset_min_rad, l.phase_offset_max_rad);
  const double f = finite(c.frequency_hz, 0.0) > 0.0 ? c.frequency_hz : f0_hz;
  out.frequency_hz = std::clamp(f, l.frequency_min_hz, l.frequency_max_hz);
  return out;
}

ModulationFilter::ModulationFilter(const ModulationLimits& limits, double f0_hz, std::size_t legs)
    : limits_(limits), f0_hz_(f0_hz), cmd_(GaitModulation::identity(legs)), state_(ModulationState::identity(legs, f0_hz)) {
  cmd_.frequency_hz = f0_hz;
  slewed_ = cmd_;
}

void ModulationFilter::command(const GaitModulation& c) {
  // A command for another number of legs would leave legs unmodulated or index past the gait's.
  if (c.numLegs() != cmd_.numLegs())
    throw std::invalid_argument("gait modulation: a command for " + std::to_string(c.numLegs()) + " legs, but the gait has " +
                                std::to_string(cmd_.numLegs()) + " (GaitModulation::identity(legs) makes one of the right size)");
  cmd_ = clampToBounds(c, limits_, f0_hz_);
}

void ModulationFilter::step(double dt) {
  const ModulationLimits& l = limits_;
  const double w = kTwoPi * l.filter_hz;
  const std::size_t legs = cmd_.numLegs();
  for (std::size_t k = 0; k < legs; ++k) {
    slewed_.amplitude_scale[k] = slew(slewed_.amplitude_scale[k], cmd_.amplitude_scale[k], l.amplitude_scale_rate_per_s * dt);
    slewed_.hip_bias_rad[k] = slew(slewed_.hip_bias_rad[k], cmd_.hip_bias_rad[k], l.hip_bias_rate_radps * dt);
  }
  slewed_.phase_offset_rad = slew(slewed_.phase_offset_rad, cmd_.phase_offset_rad, l.phase_offset_rate_radps * dt);
  slewed_.frequency_hz = slew(slewed_.frequency_hz, cmd_.frequency_hz, l.frequency_rate_hzps * dt);
  // At rest on the identity nothing moves: the state stays exactly the identity (bitwise).
  const bool was_identity = state_.isIdentity(f0_hz_);
  const auto all = [](const std::vector<double>& v, double x) {
    return std::all_of(v.begin(), v.end(), [x](double e) { return e == x; });
  };
  const bool at_identity = all(slewed_.amplitude_scale, 1.0) && all(slewed_.hip_bias_rad, 0.0) &&
                           slewed_.phase_offset_rad == 0.0 && slewed_.frequency_hz == f0_hz_;
  state_.t0_s += dt;
  if (was_identity && at_identity) return;
  for (std::size_t k = 0; k < legs; ++k) {
    filterStep(state_.amplitude_scale[k], slewed_.amplitude_scale[k], w, dt);
    filterStep(state_.hip_bias_rad[k], slewed_.hip_bias_rad[k], w, dt);
  }
  filterStep(state_.phase_offset_rad, slewed_.phase_offset_rad, w, dt);
  filterStep(state_.frequency_hz, slewed_.frequency_hz, w, dt);
  // The phase integral, trapezoidal over the step with its new rate 2 pi (f - f0).
  Channel& p = state_.extra_phase_rad;
  const double rate = kTwoPi * (state_.frequency_hz.v - f0_hz_);
  p.v += 0.5 * (p.d + rate) * dt;
  p.d = rate;
  p.dd = kTwoPi * state_.frequency_hz.d;
}

std::vector<char> hipJoints(const gait::Gait& gait, const std::vector<int>& parent_link) {
  std::vector<char> hip(gait.numJoints(), 0);
  for (std::size_t j = 0; j < hip.size() && j < parent_link.size(); ++j) hip[j] = parent_link[j] == 0 && gait.motion(j).leg >= 0;
  return hip;
}

gait::JointShift jointShift(const ModulationState& m, int leg, bool is_hip) {
  gait::JointShift s;
  if (leg < 0 || leg >= static_cast<int>(m.amplitude_scale.size())) return s;
  const auto k = static_cast<std::size_t>(leg);
  s.scale = m.amplitude_scale[k].v;
  s.scale_d = m.amplitude_scale[k].d;
  s.scale_dd = m.amplitude_scale[k].dd;
  if (is_hip) {
    s.bias_rad = m.hip_bias_rad[k].v;
    s.bias_d = m.hip_bias_rad[k].d;
    s.bias_dd = m.hip_bias_rad[k].dd;
  }
  // Leg 1 lags by the offset: its phase is reduced by it.
  const double sign = k == 1 ? -1.0 : 0.0;
  s.phase_rad = m.extra_phase_rad.v + sign * m.phase_offset_rad.v;
  s.phase_d = m.extra_phase_rad.d + sign * m.phase_offset_rad.d;
  s.phase_dd = m.extra_phase_rad.dd + sign * m.phase_offset_rad.dd;
  return s;
}

double legPhaseShift(const ModulationState& m, int leg) { return m.extra_phase_rad.v - (leg == 1 ? m.phase_offset_rad.v : 0.0); }

double legPhaseShiftRate(const ModulationState& m, int leg) {
  return m.extra_phase_rad.d - (leg == 1 ? m.phase_offset_rad.d : 0.0);
}

gait::JointTarget modulatedJoint(const gait::Gait& gait, std::size_t j, double t_s, const ModulationState& m, bool is_hip) {
  const int leg = gait.motion(j).leg;
  if (leg < 0 || leg >= static_cast<int>(m.amplitude_scale.size())) return gait.joint(j, t_s, gait::JointShift{});
  return gait.joint(j, t_s, jointShift(m, leg, is_hip));
}

double modulatedWebExtension(const gait::Gait& gait, int leg, double t_s, const ModulationState& m) {
  return gait.webExtension(leg, t_s, legPhaseShift(m, leg));
}

}  // namespace castor::control
