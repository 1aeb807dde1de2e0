#pragma once
// The live viewer's free camera (castor view): it orbits, pans and zooms about the swimming body.
// Pure geometry, no GL, like camera.hpp; it hands the renderer a `fixed` CameraRig every frame.
//
// The eye is at distance d from the point looked at, the target p_T = p_body + offset_W, in the
// direction of azimuth az (world yaw, from +x towards +y) and elevation el (above the horizontal):
//   p_eye = p_T + d (cos el cos az, cos el sin az, sin el).

#include "castor/render/camera.hpp"

namespace castor::render {

struct OrbitCamera {
  double azimuth_rad = 0.0;
  double elevation_rad = 0.3;
  double distance_m = 1.3;
  Vec3 target_offset_W = Vec3::Zero();  // the point looked at, from the body, m

  static constexpr double kMaxElevation_rad = 1.55;  // short of straight up or down, where "up" is lost
  static constexpr double kMinDistance_m = 0.15;
  static constexpr double kMaxDistance_m = 30.0;

  /// The orbit that sees what `camera` sees of a body at body_W (its eye and target).
  static OrbitCamera around(const Camera& camera, const Vec3& body_W);

  /// Turns about the target: azimuth and elevation change by these angles (elevation clamped).
  void orbit(double d_azimuth_rad, double d_elevation_rad);
  /// Moves the target (and the eye with it) across the view: right and up in the picture, m.
  void pan(double right_m, double up_m);
  /// Multiplies the distance (clamped).
  void zoom(double factor);

  Vec3 eye_W(const Vec3& body_W) const;
  Vec3 target_W(const Vec3& body_W) const { return body_W + target_offset_W; }
  /// A fixed rig with this eye and target for a body at body_W (the renderer's CameraMode::fixed).
  CameraRig rig(const Vec3& body_W, double vertical_fov_rad) const;
};

}  // namespace castor::render
