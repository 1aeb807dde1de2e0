#include "castor/theory/posture_kinematics.hpp"

#include "castor/core/euler.hpp"

namespace castor::theory {

Vec6 postureRate(scene::TheorySpec::Kinematics kinematics, const Vec3& rpy_rad, const Vec6& nu_B) {
  Vec6 eta_dot;
  if (kinematics == scene::TheorySpec::Kinematics::small_angle) {
    eta_dot = nu_B;  // (3-41)
    return eta_dot;
  }
  const EulerZYX e{rpy_rad.x(), rpy_rad.y(), rpy_rad.z()};
  eta_dot.head<3>() = rotationFromEuler(e) * nu_B.head<3>();
  eta_dot.tail<3>() = eulerRatesFromBodyRates(e, nu_B.tail<3>());
  return eta_dot;
}

}  // namespace castor::theory
