#pragma once
// Off-screen renderer: OpenGL 3.3 core through EGL on Mesa's surfaceless platform or OSMesa
// (GlBackend), so it runs on machines with no display and no GPU (llvmpipe) and, with EGL, on a
// GPU where Mesa has a driver. Meshes are the URDF's
// visuals, loaded once with assimp and kept in GL buffers; each render() draws one Frame into a
// framebuffer object and reads it back into memory; submit() and collect() overlap the
// rasterising and read-back of one frame with the drawing of the next: on a GPU through
// pixel-buffer objects, on llvmpipe by drawing frame k + 1 on a second screen (its own rasteriser
// threads) while the first rasterises frame k (renderer.cpp).
//
// The picture: the reference robot shaded and lit, the theory's posture as a translucent ghost
// (only where it differs from the solid robot), optional foot-force arrows, a sand floor with a
// 0.25 m / 1 m grid and drifting particles so motion shows, an underwater look (per-channel
// light extinction with distance towards the water colour, brighter upward), and a heads-up
// overlay in DejaVu Sans Mono rasterised by FreeType.
//
//   castor::render::Renderer r(model, webs, options);
//   castor::render::ImageView img = r.render(frame);   // valid until the next render()
//
//   r.submit(frame0); r.submit(frame1);                 // a video: two frames in flight
//   r.collect(buffer);                                  // frame0's pixels
//
// Not thread-safe: one Renderer per thread. Several Renderers may live in one process.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "castor/render/camera.hpp"
#include "castor/render/frame.hpp"
#include "castor/render/gl_backend.hpp"
#include "castor/render/image.hpp"
#include "castor/robot/robot_model.hpp"

namespace castor::render {

struct RenderOptions {
  int width = 640;
  int height = 480;
  CameraRig camera;
  bool hud = true;
  bool floor = true;
  bool particles = true;
  bool arrows = true;                 // draw Frame::arrows
  double floor_z_m = -1.0;            // world height of the floor plane
  double force_scale_m_per_N = 0.05;  // arrow length per newton
  /// Meshes are drawn simplified wherever that moves their surface by less than this (the
  /// physics uses the meshes as they are). 0: every triangle. Negative (default): half a pixel
  /// at the camera's distance, 1 mm at 640x480, which draws 40 % of the beaver's triangles.
  double mesh_tolerance_m = -1.0;
  /// Multisample anti-aliasing, 0 (off) or 2..8 (llvmpipe: 4). Costs about 3x the frame time here.
  int msaa_samples = 0;
  std::string font_path = "/usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf";
  std::string title;  // first HUD line, e.g. the run folder
  GlBackend gl = GlBackend::automatic;
};

/// The renderer's picture of the world and its colours, for checks and legends.
struct Palette {
  static constexpr float ghost_rgba[4] = {0.80f, 0.95f, 1.00f, 0.42f};
  static constexpr float drag_rgb[3] = {1.00f, 0.35f, 0.20f};
  static constexpr float lift_rgb[3] = {0.45f, 1.00f, 0.35f};
};

class Renderer {
 public:
  /// Loads every visual's mesh (InputError naming the file if one is missing or unreadable), the
  /// font (InputError if missing), creates the GL context (std::runtime_error saying why if the
  /// backend asked for, or with `automatic` neither, can; InputError for a bad CASTOR_EGL_DEVICE).
  /// width and height: 16..8192.
  Renderer(const robot::RobotModel& model, std::vector<WebFoot> webs, const RenderOptions& options);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Draws the frame and reads it back. The view points into the renderer and stays valid until
  /// the next render() or the renderer's destruction. Same frame in, same pixels out.
  ImageView render(const Frame& frame);

  /// Draws the frame and queues it for rasterising (and, on a GPU, the read-back into a
  /// pixel-buffer object); returns without waiting for either. At most kInFlight frames may wait
  /// for collect() (std::logic_error).
  void submit(const Frame& frame);
  /// Waits for the oldest submitted frame and copies its pixels to `rgba` (width * height * 4
  /// bytes, top row first). The same pixels render() gives for that frame. std::logic_error if
  /// none is pending.
  void collect(std::uint8_t* rgba);
  std::size_t pending() const;
  static constexpr std::size_t kInFlight = 2;
  /// The backend in use: egl or osmesa.
  GlBackend backend() const;

  const RenderOptions& options() const;
  /// The camera from the next frame on (the live viewer's orbit, render/orbit_camera.hpp).
  void setCamera(const CameraRig& camera);
  /// e.g. "egl: 4.5 (Core Profile) Mesa 22.3.6, llvmpipe (LLVM 15.0.6, 256 bits)".
  std::string glDescription() const;
  /// Number of triangles drawn for one robot (all visuals).
  std::size_t robotTriangles() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace castor::render
