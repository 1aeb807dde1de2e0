#pragma once
// Where the renderer's camera stands. Pure geometry, no GL: the same functions place the camera
// for drawing and let tests predict where a world point lands in the picture.
//
// World frame REP-103 (x forward, y left, z up). Camera modes:
//   follow  behind, to the left of and above the body, tracking its position (not its attitude,
//           so roll, pitch and yaw stay visible); rotates with the travel heading
//   side    level with the body, on its left (+y of the heading), looking across it
//   top     above the body looking down, the heading pointing up in the picture
//   fixed   a camera on a tripod: the eye stays where it is (CameraRig::fixed_eye_W) and turns
//           to follow the body (or looks at fixed_target_W if track_body is false), so the
//           robot's travel through the water shows against a still background

#include <string>

#include "castor/core/types.hpp"

namespace castor::render {

enum class CameraMode { follow, side, top, fixed };

/// "follow", "side", "top" or "fixed"; InputError naming `where` (e.g. "--camera") otherwise.
CameraMode parseCameraMode(const std::string& text, const std::string& where);
const char* cameraModeName(CameraMode mode);

struct CameraRig {
  CameraMode mode = CameraMode::follow;
  double distance_m = 1.3;                 // eye to body, tracking modes
  double vertical_fov_rad = 0.70;          // about 40 degrees
  Vec3 fixed_eye_W = Vec3(0.0, 3.0, 0.5);  // fixed mode
  bool track_body = true;                  // fixed mode: turn to the body, or look at fixed_target_W
  Vec3 fixed_target_W = Vec3::Zero();
};

struct Camera {
  Vec3 eye_W = Vec3(-1, 0, 0);
  Vec3 target_W = Vec3::Zero();
  Vec3 up_W = Vec3::UnitZ();
  double vertical_fov_rad = 0.7;
  double near_m = 0.05;
  double far_m = 80.0;
};

/// The camera for a body at `body_W` travelling along `heading_rad` (world yaw of the direction
/// of travel, smoothed by the caller so the camera does not wobble with each stroke).
Camera placeCamera(const CameraRig& rig, const Vec3& body_W, double heading_rad);

using Mat4 = Eigen::Matrix4d;

/// World to camera (OpenGL convention: the camera looks along its -z, y up).
Mat4 viewMatrix(const Camera& camera);
/// Camera to clip space, symmetric perspective, depth to [-1, 1].
Mat4 projectionMatrix(const Camera& camera, double aspect);

/// Pixel coordinates of a world point in a width x height picture: x to the right, y down, origin
/// at the top-left corner, pixel centres at half-integers. Returns false behind the camera.
bool projectToPixel(const Camera& camera, int width, int height, const Vec3& p_WQ, Eigen::Vector2d& pixel);

}  // namespace castor::render
