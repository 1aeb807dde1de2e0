#pragma once
// How the posture eta follows from the body-frame velocity nu (physics.md 5, last slip).
//   euler_rates  the proper kinematics eta' = J(eta) nu (Fossen 2011 eq. 2.40):
//                p_WBo' = R_WB(eta) v_B,  [roll pitch yaw]' = T(eta) omega_B
//   small_angle  the paper's (3-41), eta = double integral of M^-1 tau: body-frame velocities
//                integrated straight into posture, eta' = nu. Right only while the angles stay
//                small; with a heading change the position goes wrong first.

#include "castor/core/types.hpp"
#include "castor/scene/scene.hpp"

namespace castor::theory {

/// d/dt [x y z roll pitch yaw] for body velocity nu_B = [v_B; omega_B].
Vec6 postureRate(scene::TheorySpec::Kinematics kinematics, const Vec3& rpy_rad, const Vec6& nu_B);

}  // namespace castor::theory
