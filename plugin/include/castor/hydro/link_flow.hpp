#pragma once
// A link's motion through the water in the link's own frame L: what every element's force law
// needs (castor/hydro/link_loads.hpp). One rotation into L per link, then each element's
// velocity is v + omega x r with r the element's fixed position in L.

#include "castor/core/types.hpp"

// Forced in line, like plateForce (foot_force.hpp): every step calls them for every link.

namespace castor::hydro {

/// A link's motion relative to the water, in its own frame L.
struct LinkFlow {
  Vec3 v_rel_L = Vec3::Zero();  // velocity of L's origin relative to the water, m/s
  Vec3 omega_L = Vec3::Zero();  // angular velocity, rad/s
};

/// The flow of the link whose frame L is at `state` (origin at its reference point), in a uniform
/// current of velocity v_current_W: the one rotation into L.
[[gnu::always_inline]] inline LinkFlow linkFlow(const RigidState& state, const Vec3& v_current_W) {
  return {state.R_WL.transpose() * (state.v_W - v_current_W), state.R_WL.transpose() * state.omega_W};
}

/// Velocity relative to the water of the link's point r_L: v + omega x r, frame L.
[[gnu::always_inline]] inline Vec3 pointFlow_L(const LinkFlow& flow, const Vec3& r_L) {
  return flow.v_rel_L + flow.omega_L.cross(r_L);
}

/// Rotates a wrench from frame L into W (the moment stays about the same point).
[[gnu::always_inline]] inline Wrench rotateWrench(const Mat3& R_WL, const Wrench& w_L) {
  return {R_WL * w_L.force_N, R_WL * w_L.moment_Nm};
}

}  // namespace castor::hydro
