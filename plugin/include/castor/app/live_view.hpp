#pragma once
// Pictures of a running simulation: the off-screen frames of castor.Renderer (Python) and castor
// view's window (the command line and castor.view), both drawn by the renderer castor render
// uses, from a RunSession as it steps. The drawing lives in a module loaded on first use,
// libcastor_live.so (GLFW, OpenGL), found as the renderer's module is (docs/architecture.md §3):
// $CASTOR_LIVE_MODULE, next to the program, the installation's lib/castor/, the build tree.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "castor/app/run_session.hpp"
#include "castor/render/camera.hpp"
#include "castor/render/frame.hpp"
#include "castor/render/gl_backend.hpp"

namespace castor::app {

struct LivePictureOptions {
  int width = 640;
  int height = 480;
  render::CameraRig camera;  // follow, side, top (tracking the body) or fixed (beside the start)
  bool hud = true;
  bool foot_forces = true;
  render::GlBackend gl = render::GlBackend::automatic;
};

/// The picture of the session now: the reference robot, the theory's posture as the ghost at the
/// reference's position (as castor render draws a run folder), the feet's forces, the HUD's gait
/// and both simulators' angles. The tracking cameras turn with the travel over the last 1.5 s of
/// the recorded samples (rows kept in memory; a session streaming to files turns with the yaw).
render::Frame liveFrame(RunSession& session);

/// A scene's camera rig for live pictures: mode and distance as given; `fixed` stands beside the
/// start (a live run has no path yet to stand beside).
render::CameraRig liveCameraRig(const scene::Scene& scene, render::CameraMode mode, double distance_m);

/// Off-screen frames of live sessions of one scene (castor.Renderer). Not thread-safe.
class LiveRenderer {
 public:
  /// InputError for bad options; std::runtime_error if the module or an OpenGL context cannot be had.
  LiveRenderer(const scene::Scene& scene, const LivePictureOptions& options);
  ~LiveRenderer();
  LiveRenderer(const LiveRenderer&) = delete;
  LiveRenderer& operator=(const LiveRenderer&) = delete;
  /// The frame as RGB, height x width x 3 bytes, top row first.
  void render(const render::Frame& frame, std::uint8_t* rgb);
  int width() const { return options_.width; }
  int height() const { return options_.height; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  LivePictureOptions options_;
};

struct ViewRequest {
  LivePictureOptions picture;
  double speed = 1.0;  // simulated seconds per wall second, 0.25 to 4
  bool start_paused = false;
  double pause_at_s = -1.0;     // >= 0: run to this time and pause there
  std::string screenshot_path;  // with pause_at_s: write the window's picture there (PNG)
  bool close_after_screenshot = false;
};

/// castor view's window on the session: steps it in real time by calling `advance(n)` (which
/// runs n steps and returns false to stop the window, keeping its own reason), asks `alive()`
/// every frame, paused or not (false closes it: an interrupt), and draws liveFrame. Returns when
/// the window is closed. InputError (exit status 2) where no window can be opened: no display.
void viewSession(RunSession& session, const ViewRequest& request, const std::function<bool(std::size_t)>& advance,
                 const std::function<bool()>& alive);

}  // namespace castor::app
