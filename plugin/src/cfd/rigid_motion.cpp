#include "castor/cfd/rigid_motion.hpp"

#include <cmath>
#include <sstream>

#include "castor/cfd/foam_text.hpp"

namespace castor::cfd {

namespace {

constexpr double kDeg = M_PI / 180.0;

// The angle equal to a modulo 360 degrees nearest to `near`.
double unwrap(double a_deg, double near_deg) { return a_deg + 360.0 * std::round((near_deg - a_deg) / 360.0); }

}  // namespace

Mat3 rotationXyz(const Vec3& a) {
  return (Eigen::AngleAxisd(a.x() * kDeg, Vec3::UnitX()) * Eigen::AngleAxisd(a.y() * kDeg, Vec3::UnitY()) *
          Eigen::AngleAxisd(a.z() * kDeg, Vec3::UnitZ()))
      .toRotationMatrix();
}

Vec3 anglesXyz_deg(const Mat3& R) {
  // Rx(a) Ry(b) Rz(c): R(0,2) = sin b, R(1,2) = -sin a cos b, R(2,2) = cos a cos b,
  // R(0,1) = -cos b sin c, R(0,0) = cos b cos c.
  const double sb = std::clamp(R(0, 2), -1.0, 1.0);
  const double b = std::asin(sb);
  double a = 0.0, c = 0.0;
  if (std::abs(sb) < 1.0 - 1e-12) {
    a = std::atan2(-R(1, 2), R(2, 2));
    c = std::atan2(-R(0, 1), R(0, 0));
  } else {
    // cos b = 0: only a + c sin b is defined; with c = 0, R(1,0) = sin a sin b, R(1,1) = cos a.
    a = std::atan2(sb * R(1, 0), R(1, 1));
  }
  return Vec3(a, b, c) / kDeg;
}

MotionSample motionBetween(double t_s, const Vec3& p0, const Mat3& R0, const Vec3& p, const Mat3& R,
                           const Vec3& previous_angles_xyz_deg) {
  MotionSample s;
  s.t_s = t_s;
  s.translation_m = p - p0;
  Vec3 a = anglesXyz_deg(R * R0.transpose());
  for (int i = 0; i < 3; ++i) a[i] = unwrap(a[i], previous_angles_xyz_deg[i]);
  s.angles_xyz_deg = a;
  return s;
}

std::string tabulated6DoFText(const std::vector<MotionSample>& rows) {
  std::ostringstream s;
  s << rows.size() << "\n(\n";
  for (const MotionSample& r : rows)
    s << "(" << foamNumber(r.t_s) << " (" << foamVector(r.translation_m) << " " << foamVector(r.angles_xyz_deg) << "))\n";
  s << ")\n";
  return s.str();
}

}  // namespace castor::cfd
