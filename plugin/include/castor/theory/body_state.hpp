#pragma once
// The theory's state: the body's posture eta and velocity nu (physics.md 3, Table 1 names).
// The legs carry no state of their own: their motion is prescribed analytically by the gait, so
// the posture model (3-37)...(3-41) is a 12-dimensional ODE in (eta, nu).
//
// The body frame is the root link's URDF frame, as in the reference: eta = [x y z] of its origin
// in world plus Z-Y-X Euler angles [roll pitch yaw]; nu = [u v w] the velocity of that origin and
// [p q r] the angular velocity, both in body axes.

#include "castor/core/types.hpp"

namespace castor::theory {

using StateVector = Eigen::Matrix<double, 12, 1>;

struct BodyState {
  Vec3 p_WBo = Vec3::Zero();    // m
  Vec3 rpy_rad = Vec3::Zero();  // roll, pitch, yaw (integrated, so yaw is not wrapped)
  Vec3 v_B = Vec3::Zero();      // m/s
  Vec3 omega_B = Vec3::Zero();  // rad/s

  StateVector pack() const {
    StateVector x;
    x << p_WBo, rpy_rad, v_B, omega_B;
    return x;
  }
  static BodyState unpack(const StateVector& x) { return {x.segment<3>(0), x.segment<3>(3), x.segment<3>(6), x.segment<3>(9)}; }
};

}  // namespace castor::theory
