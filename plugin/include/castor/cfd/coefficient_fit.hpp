#pragma once
// The fits castor makes of the CFD's forces, in the forms its scene takes (docs/physics.md §4.2):
// per body axis a polynomial P(|u|) = c0 + c1 |u| + c2 u^2 of the forward speed, by least squares
// weighted by 1/F^2 (each point's relative error counts alike, so the slow speeds the robot swims
// at weigh as much as the fast ones); and the slope at zero of a force or moment odd in an angle
// (incidence, sideslip) from points at positive angles, F(a) = k1 a + k3 a^3.

#include <array>
#include <vector>

namespace castor::cfd {

struct PolynomialFit {
  std::array<double, 3> c{0.0, 0.0, 0.0};  // c0, c1, c2
  double max_relative_residual = 0.0;      // over the points, |P - F| / |F| (relative fits)
  double rms_residual = 0.0;               // over the points, N
};

/// With `through_zero`, c0 = 0 (a body at rest feels no drag); with `relative`, weights 1/F^2,
/// else 1 (a force that is zero by symmetry has no relative error to weigh). std::invalid_argument
/// with fewer points than free coefficients, or, relative, a point with F = 0.
PolynomialFit fitSpeedPolynomial(const std::vector<double>& speed_mps, const std::vector<double>& value, bool through_zero,
                                 bool relative);

struct OddSlope {
  double k1 = 0.0, k3 = 0.0;  // per rad, per rad^3
};

/// From angles (rad, > 0) and values: one point gives k1 alone, two or more k1 and k3 by least
/// squares. std::invalid_argument with none.
OddSlope fitOddSlope(const std::vector<double>& angle_rad, const std::vector<double>& value);

}  // namespace castor::cfd
