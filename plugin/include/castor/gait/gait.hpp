#pragma once
// The paddling gait: analytic joint angles, rates and accelerations and the web extension of each
// foot as functions of time. Both simulators use it: the reference drives its joints to it, the
// theory feeds it to the Newton-Euler recursion (physics.md 2).
//
// Joint j of leg k follows
//   q_j(t) = offset_j + r(t) A_j w(psi(phi_k(t) - lag_j)),   w(psi) = -cos(psi)
//   phi_k(t) = 2 pi f t + leg_phase_k
// with psi(phi) = phi + beta (1 - cos phi) a smooth, monotone warp of the cycle phase that puts
// psi = pi (the end of the power stroke, where w = +1) at phi = 2 pi d, d the power-stroke
// fraction. Positive joint angles swing the limb backward (rotation about body +y), so the power
// stroke (psi in [0, pi)) sweeps the foot backward. r(t) is a C2 ramp from 0 to 1 over the first
// `ramp_cycles` cycles, so the robot starts from rest without a jump in joint velocity.
// Joints with no leg are held at their offset (the forelimbs, physics.md 1).

#include <vector>

namespace castor::gait {

enum class GaitType {
  alternate,     // leg phases 0 and pi
  synchronous,   // both legs in phase
  phase_offset,  // leg 1 lags leg 0 by a given offset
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
  double power_stroke_fraction = 0.5;   // d, fraction of the cycle spent in the power stroke
  double ramp_cycles = 1.0;             // start-up ramp length, cycles (0: none)
  double leg_phase_offset_rad = 0.0;    // used when type == phase_offset
  double web_switch_fraction = 0.05;    // width of each web extend/contract switch, fraction of cycle
  double web_phase_lag_rad = 0.0;       // web schedule lag behind the leg's phase
};

struct JointTarget {
  double q_rad = 0.0;
  double qd_radps = 0.0;
  double qdd_radps2 = 0.0;
};

/// Range of power-stroke fractions the warp can produce while staying monotone (|beta| < 0.95).
double minPowerStrokeFraction();
double maxPowerStrokeFraction();

class Gait {
 public:
  /// joints: one entry per actuated joint, in the robot model's joint order.
  Gait(const GaitParams& params, std::vector<JointMotion> joints);

  std::size_t numJoints() const { return joints_.size(); }
  const GaitParams& params() const { return params_; }
  const JointMotion& motion(std::size_t j) const { return joints_[j]; }

  JointTarget joint(std::size_t j, double t_s) const;
  /// Web extension of a leg's foot: 1 fully extended (power stroke), 0 contracted (recovery),
  /// C1-smooth in between.
  double webExtension(int leg, double t_s) const;
  /// Phase of leg k at t = 0, rad.
  double legPhase(int leg) const;

 private:
  GaitParams params_;
  std::vector<JointMotion> joints_;
  double beta_ = 0.0;  // warp parameter for the power-stroke fraction
};

/// Web area between contracted and extended by the extension s in [0, 1].
inline double webArea(double area_contracted_m2, double area_extended_m2, double extension) {
  return area_contracted_m2 + (area_extended_m2 - area_contracted_m2) * extension;
}

}  // namespace castor::gait
