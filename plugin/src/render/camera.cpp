#include "castor/render/camera.hpp"

#include <cmath>

#include "castor/core/errors.hpp"

namespace castor::render {

CameraMode parseCameraMode(const std::string& text, const std::string& where) {
  if (text == "follow") return CameraMode::follow;
  if (text == "side") return CameraMode::side;
  if (text == "top") return CameraMode::top;
  if (text == "fixed") return CameraMode::fixed;
  throw InputError("", where, "unknown camera mode '" + text + "'; expected follow, side, top or fixed");
}

const char* cameraModeName(CameraMode mode) {
  switch (mode) {
    case CameraMode::follow: return "follow";
    case CameraMode::side: return "side";
    case CameraMode::top: return "top";
    case CameraMode::fixed: return "fixed";
  }
  return "?";
}

Camera placeCamera(const CameraRig& rig, const Vec3& body_W, double heading_rad) {
  Camera c;
  c.vertical_fov_rad = rig.vertical_fov_rad;
  const Vec3 forward_W(std::cos(heading_rad), std::sin(heading_rad), 0.0);
  const Vec3 left_W(-forward_W.y(), forward_W.x(), 0.0);
  const double d = rig.distance_m;
  switch (rig.mode) {
    case CameraMode::follow: {
      // A three-quarter view from behind-left and above: legs, hull and the path ahead all show.
      const Vec3 offset = -0.62 * forward_W + 0.62 * left_W + 0.48 * Vec3::UnitZ();
      c.target_W = body_W;
      c.eye_W = body_W + d * offset.normalized();
      break;
    }
    case CameraMode::side:
      c.target_W = body_W;
      c.eye_W = body_W + d * left_W;
      break;
    case CameraMode::top:
      c.target_W = body_W;
      c.eye_W = body_W + d * Vec3::UnitZ();
      c.up_W = forward_W;  // looking straight down, "up" in the picture is the heading
      break;
    case CameraMode::fixed:
      c.target_W = rig.track_body ? body_W : rig.fixed_target_W;
      c.eye_W = rig.fixed_eye_W;
      if ((c.target_W - c.eye_W).normalized().cross(Vec3::UnitZ()).norm() < 1e-6) c.up_W = forward_W;
      break;
  }
  return c;
}

Mat4 viewMatrix(const Camera& c) {
  const Vec3 f = (c.target_W - c.eye_W).normalized();
  const Vec3 s = f.cross(c.up_W).normalized();
  const Vec3 u = s.cross(f);
  Mat4 V = Mat4::Identity();
  V.block<1, 3>(0, 0) = s.transpose();
  V.block<1, 3>(1, 0) = u.transpose();
  V.block<1, 3>(2, 0) = -f.transpose();
  V(0, 3) = -s.dot(c.eye_W);
  V(1, 3) = -u.dot(c.eye_W);
  V(2, 3) = f.dot(c.eye_W);
  return V;
}

Mat4 projectionMatrix(const Camera& c, double aspect) {
  const double t = 1.0 / std::tan(0.5 * c.vertical_fov_rad);
  const double n = c.near_m, f = c.far_m;
  Mat4 P = Mat4::Zero();
  P(0, 0) = t / aspect;
  P(1, 1) = t;
  P(2, 2) = -(f + n) / (f - n);
  P(2, 3) = -2.0 * f * n / (f - n);
  P(3, 2) = -1.0;
  return P;
}

bool projectToPixel(const Camera& c, int width, int height, const Vec3& p_WQ, Eigen::Vector2d& pixel) {
  const Eigen::Vector4d clip = projectionMatrix(c, static_cast<double>(width) / height) * viewMatrix(c) *
                               Eigen::Vector4d(p_WQ.x(), p_WQ.y(), p_WQ.z(), 1.0);
  if (clip.w() <= 0.0) return false;
  const double x_ndc = clip.x() / clip.w(), y_ndc = clip.y() / clip.w();
  pixel = Eigen::Vector2d(0.5 * (x_ndc + 1.0) * width, 0.5 * (1.0 - y_ndc) * height);
  return true;
}

}  // namespace castor::render
