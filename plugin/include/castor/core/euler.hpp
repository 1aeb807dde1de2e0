#pragma once
// Intrinsic Z-Y-X Euler angles (yaw psi, then pitch theta, then roll phi), REP-103 axes:
// R = Rz(psi) Ry(theta) Rx(phi). Fossen (2011) eq. 2.18.

#include "castor/core/types.hpp"

namespace castor {

struct EulerZYX {
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  double yaw_rad = 0.0;
};

Mat3 rotationFromEuler(const EulerZYX& e);

/// Inverse of rotationFromEuler; pitch in [-pi/2, pi/2], roll and yaw in (-pi, pi].
EulerZYX eulerFromRotation(const Mat3& R);

/// Euler-angle rates from the body-frame angular velocity: d/dt[phi, theta, psi] = T(eta) omega_B
/// (Fossen 2011 eq. 2.28). Singular at pitch = +-90 degrees.
Vec3 eulerRatesFromBodyRates(const EulerZYX& e, const Vec3& omega_B);

/// Unwraps `angle` (in (-pi, pi]) to the branch nearest `previous`, so sampled angles are continuous.
double unwrapNear(double angle, double previous);

}  // namespace castor
