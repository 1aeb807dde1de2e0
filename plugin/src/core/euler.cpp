#include "castor/core/euler.hpp"

#include <algorithm>
#include <cmath>

namespace castor {

Mat3 rotationFromEuler(const EulerZYX& e) {
  return (Eigen::AngleAxisd(e.yaw_rad, Vec3::UnitZ()) * Eigen::AngleAxisd(e.pitch_rad, Vec3::UnitY()) *
          Eigen::AngleAxisd(e.roll_rad, Vec3::UnitX()))
      .toRotationMatrix();
}

EulerZYX eulerFromRotation(const Mat3& R) {
  EulerZYX e;
  const double s = std::clamp(-R(2, 0), -1.0, 1.0);
  e.pitch_rad = std::asin(s);
  e.roll_rad = std::atan2(R(2, 1), R(2, 2));
  e.yaw_rad = std::atan2(R(1, 0), R(0, 0));
  return e;
}

Vec3 eulerRatesFromBodyRates(const EulerZYX& e, const Vec3& omega_B) {
  const double sphi = std::sin(e.roll_rad), cphi = std::cos(e.roll_rad);
  const double cth = std::cos(e.pitch_rad), tth = std::tan(e.pitch_rad);
  Mat3 T;
  T << 1.0, sphi * tth, cphi * tth,  //
      0.0, cphi, -sphi,              //
      0.0, sphi / cth, cphi / cth;
  return T * omega_B;
}

double unwrapNear(double angle, double previous) {
  constexpr double two_pi = 2.0 * M_PI;
  return angle + two_pi * std::round((previous - angle) / two_pi);
}

}  // namespace castor
