#pragma once
// The body's CFD-fit force, paper (3-29), (3-30), (3-36): F_x = 11.2 u^2 + 0.2 u (drag) and
// F_z = 12.6 u^2 - 0.5 u, u the forward speed through the water, fitted for 0 <= u <= 1 m/s.
// Each axis is a polynomial P(|u|) = c0 + c1 |u| + c2 |u|^2 so another fit is a scene edit.
// Conventions (physics.md 4.2): F_x = -sign(u) P_x(|u|) opposes the forward motion; F_y = P_y(|u|)
// and F_z = P_z(|u|) act along body +y and +z, mirrored for u < 0 (they depend on |u| only).
// Past the fitted speed the polynomial is extrapolated and the result says so.

#include <array>

#include "castor/core/types.hpp"

namespace castor::hydro {

struct CfdFit {
  std::array<double, 3> x{0.0, 0.2, 11.2};  // [c0 N, c1 N/(m/s), c2 N/(m/s)^2]
  std::array<double, 3> y{0.0, 0.0, 0.0};
  std::array<double, 3> z{0.0, -0.5, 12.6};
  double max_speed_mps = 1.0;  // upper end of the fitted range
};

struct CfdForce {
  Vec3 force_B = Vec3::Zero();  // body frame, N
  bool extrapolated = false;    // |u| beyond max_speed_mps
};

/// u_rel_mps: forward (body x) component of the body's velocity relative to the water.
CfdForce bodyCfdForce(const CfdFit& fit, double u_rel_mps);

}  // namespace castor::hydro
