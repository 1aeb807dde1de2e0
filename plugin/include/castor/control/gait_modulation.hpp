#pragma once
// A closed-loop controller's handle on the gait (docs/physics.md §4.9): per-leg amplitude scale
// and hip offset bias (one entry per leg of the gait, any number of legs), leg 1's phase offset
// behind leg 0 and the stroke frequency. A controller's command
// jumps at its own rate; the joints must not. Each channel is
//   1. clamped to its scene bounds,
//   2. slewed towards that value at no more than its scene rate (the slewed value is continuous),
//   3. passed through a critically damped second-order filter, o'' = w^2 (s - o) - 2 w o',
//      whose state (o, o', o'') is continuous because s is (a step of s would jump o'').
// The gait's phase is the nominal 2 pi f0 t plus the integral of 2 pi (f - f0) of the filtered
// frequency, so the joint targets q, qd and qdd evaluated by modulatedJoint stay continuous
// however the commands step. Stepping is semi-implicit Euler at the simulation's dt; between
// steps the state is extrapolated to second order (ModulationState::at), so the theory's RK4
// stages see a smooth modulation too.

#include <cstddef>
#include <vector>

#include "castor/gait/gait.hpp"

namespace castor::control {

/// What a controller asks of the gait. The identity leaves the gait as it is. The per-leg channels
/// have one entry per leg of the gait (default: two, left and right).
struct GaitModulation {
  std::vector<double> amplitude_scale{1.0, 1.0};  // multiplies every joint amplitude of leg k
  std::vector<double> hip_bias_rad{0.0, 0.0};     // added to leg k's hip offset
  double phase_offset_rad = 0.0;                  // leg 1's extra phase lag behind leg 0
  double frequency_hz = 0.0;                      // stroke frequency; <= 0: the gait's own

  /// The identity for a gait of `legs` legs.
  static GaitModulation identity(std::size_t legs);
  std::size_t numLegs() const { return amplitude_scale.size(); }
};

/// Bounds and slew rates of each channel (scene [control] keys), and the smoothing filter.
struct ModulationLimits {
  double amplitude_scale_min = 0.5, amplitude_scale_max = 1.5;
  double amplitude_scale_rate_per_s = 0.5;
  double hip_bias_min_rad = -0.35, hip_bias_max_rad = 0.35;
  double hip_bias_rate_radps = 0.5;
  double phase_offset_min_rad = -1.0, phase_offset_max_rad = 1.0;
  double phase_offset_rate_radps = 1.0;
  double frequency_min_hz = 0.5, frequency_max_hz = 1.5;  // absolute, Hz
  double frequency_rate_hzps = 0.5;
  double filter_hz = 2.0;  // natural frequency of the critically damped filter
};

/// One channel's filtered value and its first two time derivatives.
struct Channel {
  double v = 0.0, d = 0.0, dd = 0.0;
  /// Second-order extrapolation tau seconds ahead (within a step).
  Channel at(double tau_s) const { return {v + tau_s * (d + 0.5 * tau_s * dd), d + tau_s * dd, dd}; }
};

/// The smoothed modulation at one instant: what the modulated gait reads.
struct ModulationState {
  std::vector<Channel> amplitude_scale{Channel{1.0}, Channel{1.0}};  // one per leg
  std::vector<Channel> hip_bias_rad{Channel{}, Channel{}};
  Channel phase_offset_rad{};
  Channel frequency_hz{};     // filtered frequency (v > 0)
  Channel extra_phase_rad{};  // integral of 2 pi (f - f0): v, 2 pi (f - f0), 2 pi f'
  double t0_s = 0.0;          // time the state refers to

  /// The identity state of a gait of `legs` legs at the nominal frequency.
  static ModulationState identity(std::size_t legs, double nominal_frequency_hz);

  /// The state tau seconds after t0 (second-order extrapolation of every channel).
  ModulationState at(double tau_s) const;
  /// True if the gait under this state is the unmodulated gait (every channel at rest at its
  /// identity value): callers then evaluate gait::Gait itself, bit for bit.
  bool isIdentity(double nominal_frequency_hz) const;
};

/// Clamps a command to the limits (the frequency's <= 0 means the nominal one). The command's
/// per-leg channels must have equally many entries (std::invalid_argument otherwise).
GaitModulation clampToBounds(const GaitModulation& command, const ModulationLimits& limits, double nominal_frequency_hz);

/// The slew-rate limiter and filter of every channel, stepped at the simulation's dt.
class ModulationFilter {
 public:
  ModulationFilter(const ModulationLimits& limits, double nominal_frequency_hz, std::size_t legs = 2);

  /// A new command from the controller (held until the next one); clamped to the bounds here. It
  /// must have one entry per leg in each per-leg channel (std::invalid_argument otherwise).
  void command(const GaitModulation& cmd);
  /// Advances the slew limiter, the filter and the phase integral by dt.
  void step(double dt_s);
  const ModulationState& state() const { return state_; }
  /// The bounded command and the slewed value the filter follows.
  const GaitModulation& commanded() const { return cmd_; }
  const GaitModulation& slewed() const { return slewed_; }
  const ModulationLimits& limits() const { return limits_; }

 private:
  ModulationLimits limits_;
  double f0_hz_;
  GaitModulation cmd_, slewed_;
  ModulationState state_;
};

/// Which joints are hips (their parent is the body): the hip bias goes to these only.
std::vector<char> hipJoints(const gait::Gait& gait, const std::vector<int>& parent_link);

/// The shift of one joint of leg `leg` under a state (evaluated at the state's own time); a leg
/// the state has no channel for is not shifted.
gait::JointShift jointShift(const ModulationState& m, int leg, bool is_hip);
/// Leg k's cycle phase advance under a state, rad, and its rate, rad/s.
double legPhaseShift(const ModulationState& m, int leg);
double legPhaseShiftRate(const ModulationState& m, int leg);

/// The smoothed modulation as a gait's shift source (gait::Gait::attach): set() after each
/// simulation step; between sets the state is extrapolated to the time asked.
class ModulationSource : public gait::ShiftSource {
 public:
  ModulationSource(std::vector<char> hip, double nominal_frequency_hz, std::size_t legs = 2)
      : hip_(std::move(hip)), f0_hz_(nominal_frequency_hz), state_(ModulationState::identity(legs, nominal_frequency_hz)) {}
  void set(const ModulationState& s) {
    state_ = s;
    active_ = active_ || !s.isIdentity(f0_hz_);  // once modulated, it stays so (the theory's table)
  }
  bool active() const override { return active_; }
  gait::JointShift shift(std::size_t joint, int leg, double t_s) const override {
    return jointShift(state_.at(t_s - state_.t0_s), leg, joint < hip_.size() && hip_[joint]);
  }
  double phase(int leg, double t_s) const override { return legPhaseShift(state_.at(t_s - state_.t0_s), leg); }
  double phaseRate(int leg, double t_s) const override { return legPhaseShiftRate(state_.at(t_s - state_.t0_s), leg); }

 private:
  std::vector<char> hip_;
  double f0_hz_;
  ModulationState state_;
  bool active_ = false;
};

/// Joint j's target under the modulation (pure function of time and state). With the identity
/// state it equals gait.joint(j, t) to round-off; callers wanting bits use Gait itself then.
///   phi = 2 pi f0 t + leg phase - lag + extra phase (+ phase offset for leg 1)
///   q   = offset + [hip] bias_k + A r(t) a_k(t) w(psi(phi))
gait::JointTarget modulatedJoint(const gait::Gait& gait, std::size_t j, double t_s, const ModulationState& m, bool is_hip);
/// Leg k's web extension under the modulation's phase.
double modulatedWebExtension(const gait::Gait& gait, int leg, double t_s, const ModulationState& m);

}  // namespace castor::control
