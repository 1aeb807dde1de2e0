#pragma once
// Linear plus quadratic hull damping in every axis, diagonal (Fossen 2011, eqs. 6.61 and 6.63,
// D(nu) = D_L + D_NL |nu|). The paper has none; physics.md 4.2 explains why the posture is
// unbounded without it. tau_i = -(d_lin_i + d_quad_i |nu_i|) nu_i for nu = [u v w p q r] relative
// to the water, body frame, moments about the body's reference point.

#include "castor/core/types.hpp"

namespace castor::hydro {

struct HullDamping {
  Vec6 linear = Vec6::Zero();     // [N/(m/s) x3, N m/(rad/s) x3]
  Vec6 quadratic = Vec6::Zero();  // [N/(m/s)^2 x3, N m/(rad/s)^2 x3]
};

/// Returns [X Y Z K M N] in the body frame.
Vec6 hullDampingWrench(const HullDamping& d, const Vec6& nu_rel_B);

}  // namespace castor::hydro
