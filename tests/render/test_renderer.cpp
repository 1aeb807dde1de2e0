// Tests plugin/src/render/renderer.cpp: a known pose rendered and checked as a picture —
// background in the corners, the robot where the camera puts it with the area its meshes
// project to, the ghost only where the theory's posture differs — and determinism.
#include "castor/render/renderer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "castor/core/errors.hpp"
#include "castor/io/sha256.hpp"
#include "castor/mesh/triangle_mesh.hpp"
#include "castor/robot/kinematics.hpp"
#include "castor/robot/urdf_loader.hpp"
#include "media_probe.hpp"

using namespace castor;
using namespace castor::render;

namespace {

constexpr int kW = 320, kH = 240;

robot::RobotModel beaver() { return robot::loadUrdf(std::string(CASTOR_SOURCE_DIR) + "/meshes/beaver.urdf"); }

RenderOptions plainSide() {
  RenderOptions o;
  o.width = kW;
  o.height = kH;
  o.camera.mode = CameraMode::side;
  o.hud = false;
  o.floor = false;
  o.particles = false;
  return o;
}

// A general pose: off the origin, rolled, pitched and yawed a little, joints bent.
Frame knownFrame(const robot::RobotModel& m) {
  Frame f;
  f.t_s = 3.25;
  f.reference.T_W_root.translation() = Vec3(0.8, -0.3, -0.4);
  f.reference.T_W_root.linear() = rotationFromEuler({0.05, -0.12, 0.08});
  f.reference.q_rad = Eigen::VectorXd::LinSpaced(static_cast<Eigen::Index>(m.numJoints()), -0.3, 0.5);
  f.camera_heading_rad = 0.08;
  f.hud.gait = "alternate gait, 1.00 Hz";
  f.hud.reference = {0.05, -0.12, 0.08};
  return f;
}

int diff(const ImageView& a, const ImageView& b, int x, int y) {
  const auto p = a.pixel(x, y), q = b.pixel(x, y);
  return std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) + std::abs(p[2] - q[2]);
}

struct Mask {
  long area = 0;
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  int x0 = kW, y0 = kH, x1 = -1, y1 = -1;
};

// Pixels where two pictures differ visibly.
Mask differing(const ImageView& a, const ImageView& b, int threshold = 24) {
  Mask m;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      if (diff(a, b, x, y) > threshold) {
        ++m.area;
        m.centroid += Eigen::Vector2d(x + 0.5, y + 0.5);
        m.x0 = std::min(m.x0, x);
        m.y0 = std::min(m.y0, y);
        m.x1 = std::max(m.x1, x);
        m.y1 = std::max(m.y1, y);
      }
  if (m.area) m.centroid /= static_cast<double>(m.area);
  return m;
}

struct Box {
  double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
  void add(const Eigen::Vector2d& p) {
    x0 = std::min(x0, p.x());
    y0 = std::min(y0, p.y());
    x1 = std::max(x1, p.x());
    y1 = std::max(y1, p.y());
  }
  double area() const { return (x1 - x0) * (y1 - y0); }
};

// Where the camera puts a link's mesh: the box around its vertices' projections.
Box projectedBox(const robot::RobotModel& m, const Frame& f, const RenderOptions& o, bool body_only) {
  const Camera cam = placeCamera(o.camera, f.reference.T_W_root.translation(), f.camera_heading_rad);
  const std::vector<robot::Pose> T = robot::linkPoses(m, f.reference.T_W_root, f.reference.q_rad);
  Box box;
  for (std::size_t i = 0; i < (body_only ? 1 : m.links.size()); ++i)
    for (const robot::Visual& v : m.links[i].visuals)
      for (const Vec3& p : mesh::loadMesh(v.mesh_path, v.mesh_scale).vertices) {
        Eigen::Vector2d px;
        if (projectToPixel(cam, o.width, o.height, T[i] * (v.origin_L * p), px)) box.add(px);
      }
  return box;
}

}  // namespace

TEST(Renderer, BackgroundInTheCornersAndTheRobotWhereTheCameraPutsIt) {
  const robot::RobotModel model = beaver();
  robot::RobotModel empty = model;
  for (auto& l : empty.links) l.visuals.clear();
  const RenderOptions o = plainSide();
  const Frame f = knownFrame(model);
  Renderer with_robot(model, {}, o), without(empty, {}, o);
  const Image img(with_robot.render(f));
  const Image bg(without.render(f));

  // Corners: the open water, the same with and without the robot, blue-green as water is.
  for (const auto& [x, y] : {std::pair{0, 0}, {kW - 1, 0}, {0, kH - 1}, {kW - 1, kH - 1}}) {
    EXPECT_EQ(diff(img.view(), bg.view(), x, y), 0) << x << "," << y;
    const auto p = bg.view().pixel(x, y);
    EXPECT_GT(p[2], p[0]) << "corner " << x << "," << y << " is not water-coloured";
    EXPECT_GT(p[1], p[0]);
    EXPECT_EQ(p[3], 255);
  }

  // The silhouette: centred on where the hull projects, covering the hull's projected outline
  // (an ellipse inscribed in its box) and no more than the whole robot's box.
  const Mask s = differing(img.view(), bg.view());
  const Box hull = projectedBox(model, f, o, true);
  const Box robot = projectedBox(model, f, o, false);
  ASSERT_GT(s.area, 0);
  EXPECT_GE(s.area, 0.9 * M_PI / 4.0 * hull.area());
  EXPECT_LE(s.area, robot.area());
  EXPECT_GE(s.x0, robot.x0 - 2);
  EXPECT_LE(s.x1, robot.x1 + 2);
  EXPECT_GE(s.y0, robot.y0 - 2);
  EXPECT_LE(s.y1, robot.y1 + 2);
  // The hull's projected centre is covered, and the silhouette's centroid is near it (the legs
  // pull it down, not out of the robot's box).
  const Eigen::Vector2d hull_centre(0.5 * (hull.x0 + hull.x1), 0.5 * (hull.y0 + hull.y1));
  EXPECT_GT(diff(img.view(), bg.view(), int(hull_centre.x()), int(hull_centre.y())), 24);
  EXPECT_LT((s.centroid - hull_centre).norm(), 0.5 * (robot.y1 - robot.y0));
}

TEST(Renderer, FullSceneKeepsTheCornersOfTheEmptyWater) {
  const robot::RobotModel model = beaver();
  robot::RobotModel empty = model;
  for (auto& l : empty.links) l.visuals.clear();
  RenderOptions o = plainSide();
  o.particles = true;
  o.floor = true;
  o.floor_z_m = -3.0;
  Frame f = knownFrame(model);
  Renderer a(model, {}, o), b(empty, {}, o);
  const Image img(a.render(f)), bg(b.render(f));
  for (const auto& [x, y] : {std::pair{0, 0}, {kW - 1, 0}, {0, kH - 1}, {kW - 1, kH - 1}})
    EXPECT_EQ(diff(img.view(), bg.view(), x, y), 0) << x << "," << y;
}

TEST(Renderer, GhostAppearsWhereTheTheoryDiffersAndNowhereWhenItAgrees) {
  const robot::RobotModel model = beaver();
  const RenderOptions o = plainSide();
  Renderer r(model, {}, o);
  Frame f = knownFrame(model);
  const Image alone(r.render(f));

  f.theory = f.reference;
  const Image same(r.render(f));
  EXPECT_EQ(same.rgba, alone.rgba) << "a ghost that coincides with the robot must not show";

  f.theory->T_W_root.linear() = f.reference.T_W_root.linear() * rotationFromEuler({0.0, 0.35, 0.0});
  const Image pitched(r.render(f));
  const Mask ghost = differing(pitched.view(), alone.view());
  robot::RobotModel empty = model;
  for (auto& l : empty.links) l.visuals.clear();
  const Mask robot = differing(alone.view(), Image(Renderer(empty, {}, o).render(f)).view());
  EXPECT_GT(ghost.area, robot.area / 20) << "the ghost of a posture 20 degrees off is barely visible";

  // Only the joint angles differ: a ghost too, where the legs are.
  f.theory = f.reference;
  f.theory->q_rad.array() += 0.4;
  EXPECT_GT(differing(Image(r.render(f)).view(), alone.view()).area, 0);
}

// Frames alternate between a renderer's two screens where llvmpipe has two (renderer.cpp): the
// same frame comes out the same on either, and from another renderer.
TEST(Renderer, SameFrameSamePixels) {
  const robot::RobotModel model = beaver();
  RenderOptions o = plainSide();
  o.hud = true;
  o.floor = true;
  o.particles = true;
  Frame f = knownFrame(model);
  f.theory = f.reference;
  f.theory->T_W_root.linear() = rotationFromEuler({0.2, 0.1, -0.1});
  f.arrows.push_back({ForceArrow::Kind::drag, Vec3(0.8, -0.3, -0.6), Vec3(-2.0, 0.5, 1.0)});
  Renderer a(model, {}, o), b(model, {}, o);
  const Image first(a.render(f));
  const Image next(a.render(f));
  a.render(knownFrame(model));  // something else in between
  const Image again(a.render(f));
  const Image other(b.render(f));
  EXPECT_EQ(first.rgba, next.rgba);
  EXPECT_EQ(first.rgba, again.rgba);
  EXPECT_EQ(first.rgba, other.rgba);
}

// A camera set between frames is the camera of the next frame, on either screen.
TEST(Renderer, SetCameraMovesTheNextFramesViewOnEveryScreen) {
  const robot::RobotModel model = beaver();
  const Frame f = knownFrame(model);
  RenderOptions o = plainSide();
  Renderer moved(model, {}, o);
  const Image side(moved.render(f));
  RenderOptions top = o;
  top.camera.mode = CameraMode::top;
  Renderer from_top(model, {}, top);
  const Image expected(from_top.render(f));
  ASSERT_NE(side.rgba, expected.rgba);
  moved.setCamera(top.camera);
  for (int k = 0; k < 2; ++k) EXPECT_EQ(Image(moved.render(f)).rgba, expected.rgba) << "frame " << k;
}

TEST(Renderer, OverlayTextFollowsTheFrame) {
  const robot::RobotModel model = beaver();
  RenderOptions o = plainSide();
  o.hud = true;
  Renderer r(model, {}, o);
  Frame f = knownFrame(model);
  const Image t1(r.render(f));
  f.hud.reference.roll_rad += 0.5;  // a number only the overlay shows
  const Image t2(r.render(f));
  // Pixels differ in the overlay's top-left panel, nowhere else.
  const Mask m = differing(t1.view(), t2.view(), 0);
  ASSERT_GT(m.area, 0);
  EXPECT_LT(m.y1, kH / 4);
  EXPECT_LT(m.x1, kW / 2);
}

TEST(Renderer, ForceArrowsAndNarrowedWebsChangeThePicture) {
  const robot::RobotModel model = beaver();
  const int foot = model.linkIndex("left_foot");
  ASSERT_GE(foot, 0);
  const std::vector<WebFoot> webs = {{foot, Vec3(0, 0, -0.04), Vec3::UnitY(), 0.0048}};
  RenderOptions o = plainSide();
  o.camera.mode = CameraMode::top;  // the web's width shows from above
  Renderer r(model, webs, o);
  Frame f = knownFrame(model);
  f.reference.q_rad.setZero();
  f.reference.web_area_m2 = {0.0048};
  const Image extended(r.render(f));
  f.reference.web_area_m2 = {0.0016};
  const Image contracted(r.render(f));
  EXPECT_GT(differing(extended.view(), contracted.view()).area, 0);

  f.reference.web_area_m2 = {0.0048};
  f.arrows.push_back({ForceArrow::Kind::lift, f.reference.T_W_root.translation(), Vec3(0.0, 3.0, 0.0)});
  const Mask arrow = differing(Image(r.render(f)).view(), extended.view());
  EXPECT_GT(arrow.area, 0);
  o.arrows = false;
  Renderer no_arrows(model, webs, o);
  EXPECT_EQ(Image(no_arrows.render(f)).rgba, extended.rgba);
}

TEST(Renderer, BadInputIsAnInputErrorNamingIt) {
  robot::RobotModel model = beaver();
  RenderOptions o = plainSide();
  o.font_path = "/nonexistent/font.ttf";
  try {
    Renderer r(model, {}, o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/font.ttf"), std::string::npos);
  }
  o = plainSide();
  o.width = 8;
  EXPECT_THROW(Renderer(model, {}, o), InputError);
  o = plainSide();
  model.links[1].visuals[0].mesh_path = "/nonexistent/thigh.obj";
  try {
    Renderer r(model, {}, o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/thigh.obj"), std::string::npos);
  }
}

namespace {

Frame fullFrame(const robot::RobotModel& model, double shift) {
  Frame f = knownFrame(model);
  f.t_s += shift;
  f.reference.T_W_root.translation().x() += shift;
  f.reference.q_rad.array() += shift;
  f.theory = f.reference;
  f.theory->T_W_root.linear() = rotationFromEuler({0.2, 0.1 + shift, -0.1});
  f.arrows.push_back({ForceArrow::Kind::lift, Vec3(0.8 + shift, -0.3, -0.6), Vec3(-2.0, 0.5, 1.0)});
  return f;
}

RenderOptions everything(GlBackend gl) {
  RenderOptions o = plainSide();
  o.hud = o.floor = o.particles = true;
  o.gl = gl;
  return o;
}

}  // namespace

// The pipelined read-back gives each frame's own pixels, in the order submitted, the same as
// render() one frame at a time.
TEST(Renderer, SubmittedFramesAreCollectedInOrderWithRendersPixels) {
  const robot::RobotModel model = beaver();
  Renderer one(model, {}, everything(GlBackend::automatic)), piped(model, {}, everything(GlBackend::automatic));
  constexpr int kFrames = 5;
  std::vector<Image> expected;
  for (int k = 0; k < kFrames; ++k) expected.emplace_back(one.render(fullFrame(model, 0.03 * k)));
  EXPECT_NE(expected[0].rgba, expected[1].rgba);
  std::vector<std::uint8_t> got(static_cast<std::size_t>(kW * kH * 4));
  int collected = 0;
  for (int k = 0; k < kFrames; ++k) {
    piped.submit(fullFrame(model, 0.03 * k));
    if (piped.pending() == Renderer::kInFlight) {
      piped.collect(got.data());
      EXPECT_EQ(got, expected[static_cast<std::size_t>(collected++)].rgba) << "frame " << collected - 1;
    }
  }
  EXPECT_THROW(piped.render(fullFrame(model, 0.0)), std::logic_error) << "render() while a frame waits";
  while (piped.pending() > 0) {
    piped.collect(got.data());
    EXPECT_EQ(got, expected[static_cast<std::size_t>(collected++)].rgba);
  }
  EXPECT_EQ(collected, kFrames);
  EXPECT_THROW(piped.collect(got.data()), std::logic_error) << "nothing in flight";
  piped.submit(fullFrame(model, 0.0));
  piped.submit(fullFrame(model, 0.03));
  EXPECT_THROW(piped.submit(fullFrame(model, 0.06)), std::logic_error) << "a third frame in flight";
  piped.collect(got.data());
  EXPECT_EQ(got, expected[0].rgba);
  piped.collect(got.data());
  EXPECT_EQ(got, expected[1].rgba);
}

// Frames are drawn into framebuffer objects. The frames drawn into the context's own
// (window-system) framebuffer (reference_frames/, written by the renderer of 6322f56 with EGL)
// bound these, with both backends: no channel more than 2 levels off, a PSNR of 50 dB or more.
// These frames are the determinism reference, by their SHA-256 on the llvmpipe they were recorded
// with (kRecordedOn; another rasteriser may differ within the bound). With Mesa's
// GL_MESA_framebuffer_flip_y (renderer.cpp) those digests are the reference frames' too.
TEST(Renderer, FramesStayWithinTwoLevelsOfTheStoredReferenceFramesAndReproduceTheirDigests) {
  const robot::RobotModel model = beaver();
  constexpr const char* kRecordedOn = "llvmpipe (LLVM 15.0.6, 256 bits)";
  const std::pair<double, const char*> frames[] = {
      {0.00, "c50e62eaa92a60a6bba7b3a31a69abff5c13d2627e97aa064425d02ff940cc32"},
      {0.07, "64b05034c55b043258e989cad6bd235247bd60dbe6f991229e93ab7ab442b52f"},
      {0.21, "8f41840c3f8de2a2f9ef67bddac36494fd6869f28707cf4206e177f9d56ab068"},
  };
  for (GlBackend gl : {GlBackend::egl, GlBackend::osmesa}) {
    Renderer r(model, {}, everything(gl));
    const bool recorded_here = r.glDescription().find(kRecordedOn) != std::string::npos;
    for (const auto& [shift, sha] : frames) {
      char name[64];
      std::snprintf(name, sizeof name, "/tests/render/reference_frames/full_%.2f.png", shift);
      const test::RgbPicture ref = test::readRgbPicture(std::string(CASTOR_SOURCE_DIR) + name);
      ASSERT_EQ(ref.width, kW) << name;
      ASSERT_EQ(ref.height, kH) << name;
      const Image img(r.render(fullFrame(model, shift)));
      int worst = 0;
      double squares = 0.0;
      for (std::size_t i = 0; i < static_cast<std::size_t>(kW * kH); ++i)
        for (std::size_t c = 0; c < 3; ++c) {
          const int d = int(img.rgba[4 * i + c]) - int(ref.rgb[3 * i + c]);
          worst = std::max(worst, std::abs(d));
          squares += d * d;
        }
      const double mse = squares / (3.0 * kW * kH);
      const double psnr_db = mse > 0.0 ? 10.0 * std::log10(255.0 * 255.0 / mse) : INFINITY;
      EXPECT_LE(worst, 2) << glBackendName(gl) << " " << name;
      EXPECT_GE(psnr_db, 50.0) << glBackendName(gl) << " " << name;
      RecordProperty(std::string(glBackendName(gl)) + name, std::to_string(psnr_db) + " dB, worst " + std::to_string(worst));
      if (recorded_here)
        EXPECT_EQ(io::sha256Hex(std::string(img.rgba.begin(), img.rgba.end())), sha) << glBackendName(gl) << " " << name;
    }
  }
}

// Both contexts drive the same llvmpipe here, so the same frame is the same picture.
TEST(Renderer, EglAndOsmesaDrawTheSamePixels) {
  const robot::RobotModel model = beaver();
  Renderer egl(model, {}, everything(GlBackend::egl)), osmesa(model, {}, everything(GlBackend::osmesa));
  EXPECT_EQ(egl.backend(), GlBackend::egl);
  EXPECT_EQ(osmesa.backend(), GlBackend::osmesa);
  EXPECT_EQ(egl.glDescription().rfind("egl: ", 0), 0u) << egl.glDescription();
  EXPECT_EQ(osmesa.glDescription().rfind("osmesa: ", 0), 0u) << osmesa.glDescription();
  for (double shift : {0.0, 0.07}) {
    const Image a(egl.render(fullFrame(model, shift))), b(osmesa.render(fullFrame(model, shift)));
    int worst = 0;
    for (std::size_t i = 0; i < a.rgba.size(); ++i) worst = std::max(worst, std::abs(int(a.rgba[i]) - int(b.rgba[i])));
    EXPECT_EQ(worst, 0) << "largest difference of a channel between EGL and OSMesa";
  }
}

TEST(Renderer, AutomaticBackendTakesEglFirstAndTheNamesParse) {
  const robot::RobotModel model = beaver();
  Renderer r(model, {}, plainSide());
  EXPECT_EQ(r.backend(), GlBackend::egl) << r.glDescription();
  EXPECT_EQ(parseGlBackend("egl", "--gl"), GlBackend::egl);
  EXPECT_EQ(parseGlBackend("osmesa", "--gl"), GlBackend::osmesa);
  EXPECT_EQ(parseGlBackend("auto", "--gl"), GlBackend::automatic);
  try {
    parseGlBackend("vulkan", "--gl");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--gl"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("vulkan"), std::string::npos) << e.what();
  }
}

TEST(Renderer, AnEglDeviceThatDoesNotExistIsAnInputErrorNamingTheVariable) {
  const robot::RobotModel model = beaver();
  ASSERT_EQ(setenv("CASTOR_EGL_DEVICE", "9999", 1), 0);
  try {
    Renderer r(model, {}, everything(GlBackend::egl));
    unsetenv("CASTOR_EGL_DEVICE");
    FAIL() << "device 9999";
  } catch (const InputError& e) {
    unsetenv("CASTOR_EGL_DEVICE");
    EXPECT_NE(std::string(e.what()).find("CASTOR_EGL_DEVICE"), std::string::npos) << e.what();
  }
  // Device 0 exists wherever EGL enumerates devices at all (Mesa lists its software device).
  ASSERT_EQ(setenv("CASTOR_EGL_DEVICE", "0", 1), 0);
  Renderer r(model, {}, plainSide());
  unsetenv("CASTOR_EGL_DEVICE");
  const Image img(r.render(knownFrame(model)));
  EXPECT_EQ(r.backend(), GlBackend::egl);
  EXPECT_EQ(Image(Renderer(model, {}, plainSide()).render(knownFrame(model))).rgba, img.rgba);
}
