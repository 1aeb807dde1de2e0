#pragma once
// The paddling gait: analytic joint angles, rates and accelerations and the web extension of each
// foot as functions of time. Both simulators use it: the reference drives its joints to it, the
// theory feeds it to the Newton-Euler recursion (physics.md 2).
//
// Joint j of leg k follows
//   q_j(t) = offset_j + r(t) A_j w(psi(phi_k(t) - lag_j)),   w(psi) = -cos(psi)
//   phi_k(t) = 2 pi f t + leg_phase_k
// Legs are numbered 0 ... numLegs() - 1. The two-leg types (alternate, synchronous, phase_offset)
// give legs 0 and 1 their phases; per_leg gives each leg the phase of GaitParams::leg_phase_rad.
// with psi(phi) = phi + beta (1 - cos phi) a smooth, monotone warp of the cycle phase that puts
// psi = pi (the end of the power stroke, where w = +1) at phi = 2 pi d, d the power-stroke
// fraction. Positive joint angles swing the limb backward (rotation about body +y), so the power
// stroke (psi in [0, pi)) sweeps the foot backward. r(t) is a C2 ramp from 0 to 1 over the first
// `ramp_cycles` cycles, so the robot starts from rest without a jump in joint velocity.
// Joints with no leg are held at their offset (the forelimbs, physics.md 1).

#include <memory>
#include <vector>

namespace castor::gait {

enum class GaitType {
  alternate,     // leg phases 0 and pi
  synchronous,   // both legs in phase
  phase_offset,  // leg 1 lags leg 0 by a given offset
  per_leg,       // each leg its own phase at t = 0 (GaitParams::leg_phase_rad)
  none           // every joint held at its offset
};

struct JointMotion {
  double offset_rad = 0.0;
  double amplitude_rad = 0.0;
  double phase_lag_rad = 0.0;
  int leg = -1;  // index of the leg this joint belongs to; -1: held still
};

struct GaitParams {
  GaitType type = GaitType::alternate;
  double frequency_hz = 1.0;
  double power_stroke_fraction = 0.5;  // d, fraction of the cycle spent in the power stroke
  double ramp_cycles = 1.0;            // start-up ramp length, cycles (0: none)
  double leg_phase_offset_rad = 0.0;   // used when type == phase_offset
  // Leg k's phase at t = 0, one entry per leg, for a scene that names its legs: per_leg uses it,
  // none holds the joints anyway. Empty: the two legs of the other types.
  std::vector<double> leg_phase_rad;
  double web_switch_fraction = 0.05;  // width of each web extend/contract switch, fraction of cycle
  double web_phase_lag_rad = 0.0;     // web schedule lag behind the leg's phase
};

struct JointTarget {
  double q_rad = 0.0;
  double qd_radps = 0.0;
  double qdd_radps2 = 0.0;
};

/// A time-varying change of one joint's motion (control/gait_modulation.hpp builds it): each
/// quantity with its first two time derivatives, so the changed target stays C2.
struct JointShift {
  double scale = 1.0, scale_d = 0.0, scale_dd = 0.0;      // multiplies the amplitude
  double bias_rad = 0.0, bias_d = 0.0, bias_dd = 0.0;     // added to the offset
  double phase_rad = 0.0, phase_d = 0.0, phase_dd = 0.0;  // added to the joint's cycle phase
};

/// Where a modulated gait gets its shifts from (a controller's smoothed modulation,
/// control/gait_modulation.hpp). Shared by every copy of a Gait, so the drive, the webs and the
/// theory's legs all follow the same modulation. While !active() the gait is the plain one.
class ShiftSource {
 public:
  virtual ~ShiftSource() = default;
  virtual bool active() const = 0;
  virtual JointShift shift(std::size_t joint, int leg, double t_s) const = 0;
  /// Leg k's cycle phase advance (for the web schedule), rad.
  virtual double phase(int leg, double t_s) const = 0;
  /// Its time derivative, rad/s (the web's opening rate follows it).
  virtual double phaseRate(int leg, double t_s) const = 0;
};

/// A web's extension and its time derivative.
struct WebExtension {
  double value = 1.0;    // 1 fully extended, 0 contracted
  double rate_ps = 0.0;  // d(value)/dt, 1/s
};

/// Range of power-stroke fractions the warp can produce while staying monotone (|beta| < 0.95).
double minPowerStrokeFraction();
double maxPowerStrokeFraction();

class Gait {
 public:
  /// joints: one entry per actuated joint, in the robot model's joint order. A joint's leg must
  /// be one of the gait's legs (std::invalid_argument otherwise).
  Gait(const GaitParams& params, std::vector<JointMotion> joints);

  std::size_t numJoints() const { return joints_.size(); }
  const GaitParams& params() const { return params_; }
  const JointMotion& motion(std::size_t j) const { return joints_[j]; }
  /// Legs of the gait: one per entry of leg_phase_rad, or two (left and right) where it is empty.
  std::size_t numLegs() const;

  JointTarget joint(std::size_t j, double t_s) const;
  /// The same under a shift: q = offset + bias + A r(t) scale w(psi(phi + phase)).
  JointTarget joint(std::size_t j, double t_s, const JointShift& shift) const;
  /// Web extension of a leg's foot: 1 fully extended (power stroke), 0 contracted (recovery),
  /// C2-smooth in between (a quintic smootherstep over web_switch_fraction of the cycle).
  double webExtension(int leg, double t_s) const;
  /// The same with the leg's cycle phase advanced by phase_rad.
  double webExtension(int leg, double t_s, double phase_rad) const;
  /// The web extension and its analytic time derivative (the webs' added-mass rate needs it,
  /// docs/physics.md §4.6); the value equals webExtension's.
  WebExtension web(int leg, double t_s) const;
  /// The same with the leg's cycle phase advanced by phase_rad, which changes at phase_rate_radps.
  WebExtension web(int leg, double t_s, double phase_rad, double phase_rate_radps) const;
  /// Phase of leg k at t = 0, rad.
  double legPhase(int leg) const;

  /// Attaches a modulation: joint() and webExtension() follow it while it is active. Copies
  /// made afterwards share it.
  void attach(std::shared_ptr<const ShiftSource> source) { source_ = std::move(source); }
  /// True while an attached modulation changes the gait.
  bool modulated() const { return source_ && source_->active(); }

 private:
  GaitParams params_;
  std::vector<JointMotion> joints_;
  double beta_ = 0.0;  // warp parameter for the power-stroke fraction
  std::shared_ptr<const ShiftSource> source_;
};

/// Web area between contracted and extended by the extension s in [0, 1].
inline double webArea(double area_contracted_m2, double area_extended_m2, double extension) {
  return area_contracted_m2 + (area_extended_m2 - area_contracted_m2) * extension;
}
/// Its time derivative for an extension changing at extension_rate_ps, m^2/s.
inline double webAreaRate(double area_contracted_m2, double area_extended_m2, double extension_rate_ps) {
  return (area_extended_m2 - area_contracted_m2) * extension_rate_ps;
}

}  // namespace castor::gait
