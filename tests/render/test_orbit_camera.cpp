// Tests plugin/src/render/orbit_camera.cpp: the viewer's orbit starts where a mode's camera is,
// orbits at its distance about the target, pans across the view, zooms within its bounds, and
// hands the renderer a rig that places the camera there.
#include "castor/render/orbit_camera.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace castor;
using namespace castor::render;

namespace {
const Vec3 kBody_W(1.7, -0.6, 2.3);  // general values: no axis-aligned coincidence
constexpr double kHeading = 0.63;
constexpr double kTol = 1e-12;
}  // namespace

TEST(OrbitCamera, StartsWhereEachModesCameraIs) {
  for (CameraMode mode : {CameraMode::follow, CameraMode::side}) {
    CameraRig rig;
    rig.mode = mode;
    rig.distance_m = 1.9;
    const Camera c = placeCamera(rig, kBody_W, kHeading);
    const OrbitCamera o = OrbitCamera::around(c, kBody_W);
    EXPECT_NEAR(o.distance_m, 1.9, kTol);
    EXPECT_LT((o.eye_W(kBody_W) - c.eye_W).norm(), kTol);
    EXPECT_LT((o.target_W(kBody_W) - c.target_W).norm(), kTol);
    const Camera placed = placeCamera(o.rig(kBody_W, rig.vertical_fov_rad), kBody_W, kHeading);
    EXPECT_LT((placed.eye_W - c.eye_W).norm(), kTol);
    EXPECT_LT((placed.target_W - c.target_W).norm(), kTol);
    EXPECT_EQ(placed.vertical_fov_rad, rig.vertical_fov_rad);
  }
}

TEST(OrbitCamera, OrbitKeepsTheDistanceAndFollowsTheBody) {
  OrbitCamera o;
  o.azimuth_rad = 0.4;
  o.elevation_rad = 0.2;
  o.distance_m = 2.2;
  o.target_offset_W = Vec3(0.05, -0.02, 0.03);
  o.orbit(1.1, 0.5);
  EXPECT_NEAR((o.eye_W(kBody_W) - o.target_W(kBody_W)).norm(), 2.2, kTol);
  EXPECT_NEAR(o.elevation_rad, 0.7, kTol);
  const Vec3 r = o.eye_W(kBody_W) - o.target_W(kBody_W);
  EXPECT_NEAR(std::atan2(r.y(), r.x()), 1.5, kTol);
  EXPECT_NEAR(std::asin(r.z() / r.norm()), 0.7, kTol);
  const Vec3 moved = kBody_W + Vec3(0.3, 0.1, -0.2);  // the body swims on: the camera comes along
  EXPECT_LT(((o.eye_W(moved) - o.eye_W(kBody_W)) - Vec3(0.3, 0.1, -0.2)).norm(), kTol);
  o.orbit(0.0, 10.0);  // never over the top, where up is lost
  EXPECT_EQ(o.elevation_rad, OrbitCamera::kMaxElevation_rad);
  o.orbit(0.0, -20.0);
  EXPECT_EQ(o.elevation_rad, -OrbitCamera::kMaxElevation_rad);
}

TEST(OrbitCamera, PanMovesAcrossTheViewAndZoomStaysInBounds) {
  OrbitCamera o;
  o.azimuth_rad = -2.1;
  o.elevation_rad = 0.35;
  o.distance_m = 1.4;
  const Vec3 eye0 = o.eye_W(kBody_W), target0 = o.target_W(kBody_W);
  const Vec3 forward = (target0 - eye0).normalized();
  o.pan(0.12, -0.07);
  const Vec3 shift = o.target_W(kBody_W) - target0;
  EXPECT_NEAR(shift.norm(), std::hypot(0.12, 0.07), kTol);
  EXPECT_NEAR(shift.dot(forward), 0.0, kTol);                                     // across the view, not into it
  EXPECT_LT(((o.eye_W(kBody_W) - eye0) - shift).norm(), kTol);                    // the eye moves with the target
  EXPECT_NEAR(shift.dot(forward.cross(Vec3::UnitZ()).normalized()), 0.12, kTol);  // right in the picture
  o.zoom(0.5);
  EXPECT_NEAR(o.distance_m, 0.7, kTol);
  o.zoom(1e-6);
  EXPECT_EQ(o.distance_m, OrbitCamera::kMinDistance_m);
  o.zoom(1e9);
  EXPECT_EQ(o.distance_m, OrbitCamera::kMaxDistance_m);
  o.zoom(-1.0);  // ignored
  EXPECT_EQ(o.distance_m, OrbitCamera::kMaxDistance_m);
}
