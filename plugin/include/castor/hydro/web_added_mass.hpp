#pragma once
// The whole added-mass law of a web (docs/physics.md §4.6). A plate of unit normal n with added
// mass m_a(t) normal to itself carries the fluid momentum P = M_A v_r, M_A = m_a n n^T, v_r the
// web centre's velocity relative to the water. The fluid's force and moment on the web are
// (Kirchhoff's equations of a body in potential flow, Lamb 1932, Hydrodynamics, ch. VI; Fossen 2011,
// sec. 6.3, with a time-varying M_A):
//   F = -dP/dt = -M_A a_r - m_a' (n . v_r) n - m_a ((n . v_r) n' + (n' . v_r) n),   n' = omega x n
//   M = -v_r x P = -m_a (n . v_r) (v_r x n)                                          about the centre
// a_r = a_p - a_c the web centre's acceleration relative to the water's, omega the web's angular
// velocity, m_a' from the analytic rate of the web area (hydro/foot_added_mass.hpp). Every term
// is kept: over a periodic motion F has zero mean (the derivative of a periodic P), and keeping
// only -M_A a_r leaves a mean force equal to minus the mean of the rest.
// The simulators split it: -M_A a_r is inertia (implicit in the theory, lagged with a
// counter-inertia in the reference), the velocity part below is a load of the present state.
// Left out: the plate's rotational added inertia about its own centre (a disk's (16/45) rho a^5,
// 3e-5 kg m^2 for the extended web; docs/physics.md §9 gives its size).
//
// Energy: with m_a constant, F . v_r + M . omega = -dT/dt, T = m_a (n . v_r)^2 / 2 the fluid's
// kinetic energy; an opening web (m_a' > 0) also loses m_a' (n . v_r)^2 / 2 to the wake.

#include "castor/core/types.hpp"

namespace castor::hydro {

/// The kinematic state of a web relative to the water: inertial (world) velocities, rates and
/// accelerations, all expressed in one set of axes (the world's, or a moving body's).
struct WebMotion {
  double added_mass_kg = 0.0;         // m_a
  double added_mass_rate_kgps = 0.0;  // m_a'
  Vec3 n = Vec3::UnitZ();             // unit normal
  Vec3 omega_radps = Vec3::Zero();    // the web's angular velocity
  Vec3 v_rel_mps = Vec3::Zero();      // centre velocity relative to the water
  Vec3 a_rel_mps2 = Vec3::Zero();     // centre acceleration relative to the water's
};

/// The added-mass load in its parts; moments about the web centre.
struct WebAddedMassLoad {
  Vec3 inertial_N = Vec3::Zero();  // -M_A a_r
  Vec3 rate_N = Vec3::Zero();      // -m_a' (n . v_r) n
  Vec3 turning_N = Vec3::Zero();   // -m_a ((n . v_r) n' + (n' . v_r) n)
  Vec3 moment_Nm = Vec3::Zero();   // -v_r x (M_A v_r)
  Vec3 force_N() const { return inertial_N + rate_N + turning_N; }
  /// The part that depends on the state, not on the acceleration.
  Vec3 velocityForce_N() const { return rate_N + turning_N; }
};

/// The parts that follow the web's velocity: rate, turning and moment (inertial_N left zero).
inline WebAddedMassLoad webAddedMassVelocityLoad(const WebMotion& m) {
  WebAddedMassLoad out;
  const double vn = m.n.dot(m.v_rel_mps);
  const Vec3 n_dot = m.omega_radps.cross(m.n);
  out.rate_N = (-m.added_mass_rate_kgps * vn) * m.n;
  out.turning_N = -m.added_mass_kg * (vn * n_dot + n_dot.dot(m.v_rel_mps) * m.n);
  out.moment_Nm = (-m.added_mass_kg * vn) * m.v_rel_mps.cross(m.n);
  return out;
}

/// The whole law: the velocity parts and -M_A a_r.
inline WebAddedMassLoad webAddedMassLoad(const WebMotion& m) {
  WebAddedMassLoad out = webAddedMassVelocityLoad(m);
  out.inertial_N = (-m.added_mass_kg * m.n.dot(m.a_rel_mps2)) * m.n;
  return out;
}

}  // namespace castor::hydro
