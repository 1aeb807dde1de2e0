#pragma once
// What the live module (libcastor_live.so: pictures of a running simulation, off-screen and in a
// window) and the castor that loads it share. Like the renderer's module (render_module_abi.hpp)
// it holds its own hidden copy of the renderer and is loaded on first use, so that neither GLFW
// nor OpenGL is loaded by a castor that never draws. The loader is castor::app's live_view.cpp.
//
// The host keeps the simulation: it hands the module a Source to step and to ask for the Frame of
// now. An error in the module comes back as render::module::Error; the host's own errors (a
// Python exception in a controller, an interrupt) stay in the host, which stops the loop by
// returning false from Source::advance.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "castor/render/frame.hpp"
#include "castor/render/renderer.hpp"
#include "render_module_abi.hpp"

namespace castor::render::live {

inline constexpr const char* kTagSymbol = "castor_live_module_tag";
inline constexpr const char* kNewRendererSymbol = "castor_live_renderer_new";
inline constexpr const char* kRenderSymbol = "castor_live_renderer_render";
inline constexpr const char* kDeleteRendererSymbol = "castor_live_renderer_delete";
inline constexpr const char* kViewSymbol = "castor_live_view";

/// What the renderer draws of a scene: the robot, its webbed feet, the picture's options.
struct Scenery {
  const robot::RobotModel* robot = nullptr;
  std::vector<WebFoot> webs;
  RenderOptions options;
};

/// The host's running simulation, as the window steps and draws it.
class Source {
 public:
  virtual ~Source() = default;
  virtual double time() const = 0;
  virtual double dt() const = 0;
  virtual bool finished() const = 0;
  /// "running", "completed", "diverged", "interrupted".
  virtual std::string status() const = 0;
  /// Up to n internal steps (fewer at the end). False: stop now (the host keeps why).
  virtual bool advance(std::size_t n) = 0;
  /// Asked every frame, paused or not: false closes the window (an interrupt the host saw).
  virtual bool alive() = 0;
  virtual Frame frame() const = 0;
};

struct ViewOptions {
  std::string window_title;  // the scene, e.g. "alternate.toml"
  double speed = 1.0;        // simulated seconds per second of wall time, 0.25 to 4
  bool start_paused = false;
  double pause_at_s = -1.0;     // >= 0: run to this time, then pause
  std::string screenshot_path;  // with pause_at_s: the window's picture there, as PNG
  bool close_after_screenshot = false;
};

using TagFunction = const char* (*)();
using NewRendererFunction = void* (*)(const Scenery& scenery, module::Error& error);
/// rgb: width x height x 3 bytes, top row first. camera: the rig to draw with (null: the scenery's).
using RenderFunction = void (*)(void* renderer, const Frame& frame, const CameraRig* camera, std::uint8_t* rgb,
                                module::Error& error);
using DeleteRendererFunction = void (*)(void* renderer);
using ViewFunction = void (*)(const Scenery& scenery, const ViewOptions& options, Source& source, module::Error& error);

/// The build (CASTOR_RENDER_MODULE_BUILD, the build tree's path), the compiler and the layouts of
/// the types that cross.
inline std::string tag() {
  return std::string("castor live module 1; build ") + CASTOR_RENDER_MODULE_BUILD + "; " + __VERSION__ + "; sizes " +
         std::to_string(sizeof(Scenery)) + " " + std::to_string(sizeof(ViewOptions)) + " " + std::to_string(sizeof(Frame)) + " " +
         std::to_string(sizeof(RenderOptions)) + " " + std::to_string(sizeof(robot::RobotModel)) + " " +
         std::to_string(sizeof(module::Error)) + " " + std::to_string(sizeof(std::string));
}

}  // namespace castor::render::live
