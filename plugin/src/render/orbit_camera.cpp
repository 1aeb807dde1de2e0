#include "castor/render/orbit_camera.hpp"

#include <algorithm>
#include <cmath>

namespace castor::render {

OrbitCamera OrbitCamera::around(const Camera& c, const Vec3& body_W) {
  OrbitCamera o;
  const Vec3 r = c.eye_W - c.target_W;
  o.distance_m = std::clamp(r.norm(), kMinDistance_m, kMaxDistance_m);
  o.azimuth_rad = std::atan2(r.y(), r.x());
  o.elevation_rad =
      std::clamp(std::asin(std::clamp(r.z() / std::max(r.norm(), 1e-12), -1.0, 1.0)), -kMaxElevation_rad, kMaxElevation_rad);
  o.target_offset_W = c.target_W - body_W;
  return o;
}

void OrbitCamera::orbit(double d_azimuth_rad, double d_elevation_rad) {
  azimuth_rad = std::remainder(azimuth_rad + d_azimuth_rad, 2.0 * M_PI);
  elevation_rad = std::clamp(elevation_rad + d_elevation_rad, -kMaxElevation_rad, kMaxElevation_rad);
}

void OrbitCamera::pan(double right_m, double up_m) {
  // The view's axes: forward from the eye to the target, right = forward x z, up = right x forward.
  const Vec3 forward = -Vec3(std::cos(elevation_rad) * std::cos(azimuth_rad), std::cos(elevation_rad) * std::sin(azimuth_rad),
                             std::sin(elevation_rad));
  const Vec3 right = forward.cross(Vec3::UnitZ()).normalized();
  const Vec3 up = right.cross(forward);
  target_offset_W += right_m * right + up_m * up;
}

void OrbitCamera::zoom(double factor) {
  if (factor > 0.0 && std::isfinite(factor)) distance_m = std::clamp(distance_m * factor, kMinDistance_m, kMaxDistance_m);
}

Vec3 OrbitCamera::eye_W(const Vec3& body_W) const {
  const double c = std::cos(elevation_rad);
  return target_W(body_W) + distance_m * Vec3(c * std::cos(azimuth_rad), c * std::sin(azimuth_rad), std::sin(elevation_rad));
}

CameraRig OrbitCamera::rig(const Vec3& body_W, double vertical_fov_rad) const {
  CameraRig r;
  r.mode = CameraMode::fixed;
  r.vertical_fov_rad = vertical_fov_rad;
  r.distance_m = distance_m;
  r.track_body = false;
  r.fixed_eye_W = eye_W(body_W);
  r.fixed_target_W = target_W(body_W);
  return r;
}

}  // namespace castor::render
