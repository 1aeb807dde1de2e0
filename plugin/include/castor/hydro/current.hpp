#pragma once
// Uniform water current (physics.md 4.4), constant or with a sinusoidal gust and/or a pulse:
//   v_c(t) = v0 + a sin(2 pi f t + phase) + p s(t), world frame. Every relative velocity is v - v_c.
// The pulse's window s rises from 0 to 1 over `rise` from `start`, holds, and falls back over
// `rise` ending at start + duration, each edge a C1 smoothstep (so the fluid's acceleration,
// which enters the loads, stays continuous).

#include "castor/core/types.hpp"

namespace castor::hydro {

struct Current {
  Vec3 mean_W = Vec3::Zero();       // m/s
  Vec3 amplitude_W = Vec3::Zero();  // m/s
  double frequency_hz = 0.0;
  double phase_rad = 0.0;
  Vec3 pulse_W = Vec3::Zero();  // m/s
  double pulse_start_s = 0.0, pulse_duration_s = 0.0, pulse_rise_s = 0.0;

  Vec3 velocity_W(double t_s) const;
  Vec3 acceleration_W(double t_s) const;  // m/s^2, enters the fluid-acceleration force
  bool isSteady() const { return (amplitude_W.isZero(0.0) || frequency_hz == 0.0) && !hasPulse(); }
  bool hasPulse() const { return !pulse_W.isZero(0.0) && pulse_duration_s > 0.0; }
};

}  // namespace castor::hydro
