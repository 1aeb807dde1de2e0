// Tests plugin/src/render/camera.cpp: camera placement per mode and the projection to pixels.
#include "castor/render/camera.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "castor/core/errors.hpp"

using namespace castor;
using namespace castor::render;

namespace {

constexpr int kW = 640, kH = 480;
// A general body position and heading, so no axis-aligned coincidence hides a sign error.
const Vec3 kBody_W(1.7, -0.6, 2.3);
constexpr double kHeading = 0.63;

Eigen::Vector2d pixelOf(const Camera& c, const Vec3& p) {
  Eigen::Vector2d px;
  EXPECT_TRUE(projectToPixel(c, kW, kH, p, px));
  return px;
}

}  // namespace

TEST(Camera, EveryModeLooksAtTheBodyFromItsDistance) {
  for (CameraMode mode : {CameraMode::follow, CameraMode::side, CameraMode::top, CameraMode::fixed}) {
    CameraRig rig;
    rig.mode = mode;
    rig.distance_m = 1.7;
    rig.fixed_eye_W = Vec3(-2.0, 4.0, 1.0);
    const Camera c = placeCamera(rig, kBody_W, kHeading);
    const Eigen::Vector2d px = pixelOf(c, kBody_W);
    EXPECT_NEAR(px.x(), kW / 2.0, 1e-6) << cameraModeName(mode);
    EXPECT_NEAR(px.y(), kH / 2.0, 1e-6) << cameraModeName(mode);
    if (mode != CameraMode::fixed) EXPECT_NEAR((c.eye_W - kBody_W).norm(), 1.7, 1e-12);
  }
}

TEST(Camera, SideViewShowsTheHeadingToTheLeftAndUpAsUp) {
  CameraRig rig;
  rig.mode = CameraMode::side;
  const Camera c = placeCamera(rig, kBody_W, kHeading);
  const Vec3 forward(std::cos(kHeading), std::sin(kHeading), 0.0);
  // Seen from the body's left side, its nose points to the viewer's left.
  EXPECT_LT(pixelOf(c, kBody_W + 0.1 * forward).x(), kW / 2.0 - 10.0);
  EXPECT_LT(pixelOf(c, kBody_W + 0.1 * Vec3::UnitZ()).y(), kH / 2.0 - 10.0);
  // The eye is level with the body, on its left.
  EXPECT_NEAR(c.eye_W.z(), kBody_W.z(), 1e-12);
  EXPECT_GT((c.eye_W - kBody_W).dot(Vec3(-std::sin(kHeading), std::cos(kHeading), 0.0)), 0.0);
}

TEST(Camera, TopViewPutsTheHeadingUpInThePicture) {
  CameraRig rig;
  rig.mode = CameraMode::top;
  const Camera c = placeCamera(rig, kBody_W, kHeading);
  const Vec3 forward(std::cos(kHeading), std::sin(kHeading), 0.0);
  const Eigen::Vector2d ahead = pixelOf(c, kBody_W + 0.1 * forward);
  EXPECT_NEAR(ahead.x(), kW / 2.0, 1e-6);
  EXPECT_LT(ahead.y(), kH / 2.0 - 10.0);
}

TEST(Camera, FixedCameraStaysWhereItIs) {
  CameraRig rig;
  rig.mode = CameraMode::fixed;
  rig.fixed_eye_W = Vec3(0.4, 3.1, -0.2);
  EXPECT_EQ(placeCamera(rig, kBody_W, kHeading).eye_W, rig.fixed_eye_W);
  EXPECT_EQ(placeCamera(rig, -kBody_W, -kHeading).eye_W, rig.fixed_eye_W);
  rig.track_body = false;
  rig.fixed_target_W = Vec3(0.1, 0.2, 0.3);
  EXPECT_EQ(placeCamera(rig, kBody_W, kHeading).target_W, rig.fixed_target_W);
}

TEST(Camera, ProjectionMatchesTheFieldOfView) {
  // A point at the top edge of the vertical field of view lands on the picture's top edge.
  CameraRig rig;
  rig.mode = CameraMode::side;
  rig.vertical_fov_rad = 0.9;
  const Camera c = placeCamera(rig, kBody_W, kHeading);
  const Vec3 up_edge = kBody_W + rig.distance_m * std::tan(0.45) * Vec3::UnitZ();
  EXPECT_NEAR(pixelOf(c, up_edge).y(), 0.0, 1e-6);
  Eigen::Vector2d px;
  EXPECT_FALSE(projectToPixel(c, kW, kH, c.eye_W - (c.target_W - c.eye_W), px));  // behind the eye
}

TEST(Camera, ParsesModesAndRejectsOthers) {
  for (CameraMode m : {CameraMode::follow, CameraMode::side, CameraMode::top, CameraMode::fixed})
    EXPECT_EQ(parseCameraMode(cameraModeName(m), "--camera"), m);
  try {
    parseCameraMode("orbit", "--camera");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--camera"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("orbit"), std::string::npos);
  }
}
