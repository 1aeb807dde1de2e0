#include "castor/gait/gait.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace castor::gait {

namespace {

constexpr double kTwoPi = 2.0 * M_PI;
constexpr double kMaxBeta = 0.95;

// beta such that phi + beta (1 - cos phi) = pi at phi = 2 pi d (closed form).
double warpBeta(double d) {
  const double phi = kTwoPi * d;
  return (M_PI - phi) / (1.0 - std::cos(phi));
}

// C2 ramp 0 -> 1 on x in [0, 1] (quintic smoothstep) and its first two derivatives in x.
void ramp(double x, double& r, double& dr, double& ddr) {
  if (x >= 1.0) {
    r = 1.0;
    dr = 0.0;
    ddr = 0.0;
    return;
  }
  if (x <= 0.0) {
    r = 0.0;
    dr = 0.0;
    ddr = 0.0;
    return;
  }
  const double x2 = x * x, x3 = x2 * x;
  r = x3 * (10.0 - 15.0 * x + 6.0 * x2);
  dr = 30.0 * x2 * (1.0 - 2.0 * x + x2);
  ddr = 60.0 * x * (1.0 - 3.0 * x + 2.0 * x2);
}

// The start-up ramp of the amplitude over ramp_cycles gait periods, and its time derivatives
// (1/s, 1/s^2); none (r = 1) when ramp_cycles <= 0.
void startRamp(double t_s, double ramp_cycles, double frequency_hz, double& r, double& dr, double& ddr) {
  r = 1.0;
  dr = 0.0;
  ddr = 0.0;
  if (ramp_cycles <= 0.0) return;
  const double T = ramp_cycles / frequency_hz;
  ramp(t_s / T, r, dr, ddr);
  dr /= T;
  ddr /= T * T;
}

// C2 step from 0 to 1 as x goes from -1/2 to 1/2 (the quintic smootherstep). The webs' added-mass
// law applies the web area's rate as a force, so the area must be C2 for that force to be C1.
double smoothStep(double x) {
  if (x <= -0.5) return 0.0;
  if (x >= 0.5) return 1.0;
  const double y = x + 0.5;
  return y * y * y * (10.0 - 15.0 * y + 6.0 * y * y);
}

// Its derivative in x (C1, zero outside the step).
double smoothStepSlope(double x) {
  if (x <= -0.5 || x >= 0.5) return 0.0;
  const double y = x + 0.5, u = y * (1.0 - y);
  return 30.0 * u * u;
}

// phi modulo 2 pi in [0, 2 pi). A floor instead of fmod: fewer instructions and no library call, with an error of about an ulp of
// phi (4e-12 rad after an hour at 1 Hz).
double wrapToCycle(double phi) {
  const double p = phi - kTwoPi * std::floor(phi * (1.0 / kTwoPi));
  return p >= kTwoPi ? p - kTwoPi : (p < 0.0 ? p + kTwoPi : p);
}

}  // namespace

double minPowerStrokeFraction() {
  // Solve phi + kMaxBeta (1 - cos phi) = pi by bisection; the result is a constant of the warp.
  double lo = 0.0, hi = M_PI;
  for (int i = 0; i < 80; ++i) {
    const double mid = 0.5 * (lo + hi);
    (mid + kMaxBeta * (1.0 - std::cos(mid)) < M_PI ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi) / kTwoPi;
}

double maxPowerStrokeFraction() { return 1.0 - minPowerStrokeFraction(); }

Gait::Gait(const GaitParams& params, std::vector<JointMotion> joints)
    : params_(params), joints_(std::move(joints)), beta_(warpBeta(params.power_stroke_fraction)) {
  for (std::size_t j = 0; j < joints_.size(); ++j)
    if (joints_[j].leg >= static_cast<int>(numLegs()))
      throw std::invalid_argument("gait: joint " + std::to_string(j) + " belongs to leg " + std::to_string(joints_[j].leg) +
                                  " of a gait with " + std::to_string(numLegs()) + " legs");
}

std::size_t Gait::numLegs() const { return params_.leg_phase_rad.empty() ? 2 : params_.leg_phase_rad.size(); }

double Gait::legPhase(int leg) const {
  if (params_.type == GaitType::per_leg)
    return leg >= 0 && static_cast<std::size_t>(leg) < params_.leg_phase_rad.size() ? params_.leg_phase_rad[leg] : 0.0;
  if (leg <= 0) return 0.0;
  switch (params_.type) {
    case GaitType::alternate: return M_PI;
    case GaitType::synchronous: return 0.0;
    case GaitType::phase_offset: return -params_.leg_phase_offset_rad;  // leg 1 lags leg 0
    case GaitType::per_leg:
    case GaitType::none: return 0.0;
  }
  return 0.0;
}

JointTarget Gait::joint(std::size_t j, double t_s) const {
  const JointMotion& m = joints_[j];
  if (source_ && source_->active()) return joint(j, t_s, source_->shift(j, m.leg, t_s));
  JointTarget out{m.offset_rad, 0.0, 0.0};
  if (m.leg < 0 || params_.type == GaitType::none || m.amplitude_rad == 0.0) return out;

  const double w_phi = kTwoPi * params_.frequency_hz;  // dphi/dt, rad/s
  const double phi = w_phi * t_s + legPhase(m.leg) - m.phase_lag_rad;
  const double sphi = std::sin(phi), cphi = std::cos(phi);
  const double psi = phi + beta_ * (1.0 - cphi);
  const double dpsi = 1.0 + beta_ * sphi;  // dpsi/dphi
  const double ddpsi = beta_ * cphi;       // d2psi/dphi2
  const double spsi = std::sin(psi), cpsi = std::cos(psi);
  const double w = -cpsi;
  const double dw = spsi * dpsi * w_phi;
  const double ddw = (cpsi * dpsi * dpsi + spsi * ddpsi) * w_phi * w_phi;

  double r, dr, ddr;
  startRamp(t_s, params_.ramp_cycles, params_.frequency_hz, r, dr, ddr);
  const double A = m.amplitude_rad;
  out.q_rad = m.offset_rad + A * r * w;
  out.qd_radps = A * (dr * w + r * dw);
  out.qdd_radps2 = A * (ddr * w + 2.0 * dr * dw + r * ddw);
  return out;
}

JointTarget Gait::joint(std::size_t j, double t_s, const JointShift& sh) const {
  const JointMotion& m = joints_[j];
  JointTarget out{m.offset_rad + sh.bias_rad, sh.bias_d, sh.bias_dd};
  if (m.leg < 0 || params_.type == GaitType::none || m.amplitude_rad == 0.0) return out;

  // phi(t) = 2 pi f t + phase(t): its rate and acceleration carry the shift's.
  const double phi_d = kTwoPi * params_.frequency_hz + sh.phase_d, phi_dd = sh.phase_dd;
  const double phi = kTwoPi * params_.frequency_hz * t_s + legPhase(m.leg) - m.phase_lag_rad + sh.phase_rad;
  const double sphi = std::sin(phi), cphi = std::cos(phi);
  const double psi = phi + beta_ * (1.0 - cphi);
  const double dpsi = 1.0 + beta_ * sphi, ddpsi = beta_ * cphi;
  const double spsi = std::sin(psi), cpsi = std::cos(psi);
  const double w = -cpsi;
  const double dw = spsi * dpsi * phi_d;
  const double ddw = (cpsi * dpsi * dpsi + spsi * ddpsi) * phi_d * phi_d + spsi * dpsi * phi_dd;

  double r, dr, ddr;
  startRamp(t_s, params_.ramp_cycles, params_.frequency_hz, r, dr, ddr);
  // P = r scale, the time-varying amplitude factor.
  const double P = r * sh.scale, dP = dr * sh.scale + r * sh.scale_d;
  const double ddP = ddr * sh.scale + 2.0 * dr * sh.scale_d + r * sh.scale_dd;
  const double A = m.amplitude_rad;
  out.q_rad += A * P * w;
  out.qd_radps += A * (dP * w + P * dw);
  out.qdd_radps2 += A * (ddP * w + 2.0 * dP * dw + P * ddw);
  return out;
}

double Gait::webExtension(int leg, double t_s) const {
  return webExtension(leg, t_s, source_ && source_->active() ? source_->phase(leg, t_s) : 0.0);
}

double Gait::webExtension(int leg, double t_s, double phase_rad) const { return web(leg, t_s, phase_rad, 0.0).value; }

WebExtension Gait::web(int leg, double t_s) const {
  if (source_ && source_->active()) return web(leg, t_s, source_->phase(leg, t_s), source_->phaseRate(leg, t_s));
  return web(leg, t_s, 0.0, 0.0);
}

WebExtension Gait::web(int leg, double t_s, double phase_rad, double phase_rate_radps) const {
  if (params_.type == GaitType::none) return {1.0, 0.0};
  const double phi = wrapToCycle(kTwoPi * params_.frequency_hz * t_s + legPhase(leg) - params_.web_phase_lag_rad + phase_rad);
  const double per_width = 1.0 / (kTwoPi * params_.web_switch_fraction);  // one division, not three
  const double end_power = kTwoPi * params_.power_stroke_fraction;
  // Extend centred on phi = 0 (start of the power stroke, also phi = 2 pi), contract centred on
  // the end of the power stroke. Distances are measured within one cycle.
  const double x_rise0 = phi * per_width, x_rise1 = (phi - kTwoPi) * per_width, x_fall = (phi - end_power) * per_width;
  const double s = smoothStep(x_rise0) + smoothStep(x_rise1) - smoothStep(x_fall);
  if (s <= 0.0) return {0.0, 0.0};
  if (s >= 1.0) return {1.0, 0.0};
  // d/dt through phi: dphi/dt = 2 pi f + the phase shift's rate.
  const double dphi_dt = kTwoPi * params_.frequency_hz + phase_rate_radps;
  const double ds_dphi = (smoothStepSlope(x_rise0) + smoothStepSlope(x_rise1) - smoothStepSlope(x_fall)) * per_width;
  return {s, ds_dphi * dphi_dt};
}

}  // namespace castor::gait
