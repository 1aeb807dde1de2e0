#include "viewer_window.hpp"

#define GLFW_INCLUDE_NONE
#include <GL/gl.h>
#include <GLFW/glfw3.h>
#if CASTOR_HAVE_EGL
#include <EGL/egl.h>
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "castor/core/errors.hpp"
#include "castor/render/orbit_camera.hpp"
#include "castor/render/png_writer.hpp"

namespace castor::render::live {

namespace {

constexpr double kMinSpeed = 0.25, kMaxSpeed = 4.0;
constexpr double kFramePeriod_s = 1.0 / 60.0;
constexpr double kMaxSimPerFrame_s = 0.25;  // a slow machine falls behind rather than freezing
constexpr double kOrbitPerPixel_rad = 0.006;
constexpr double kZoomPerNotch = 0.9;

std::string g_glfw_error;  // the last GLFW error's text (GLFW reports through a callback)
extern "C" void onGlfwError(int, const char* text) { g_glfw_error = text ? text : "unknown error"; }

// The few GL 1.x calls the window needs, taken from the window's own context: the process also
// has the renderer's EGL or OSMesa, whose libraries export GL symbols of their own.
struct WindowGl {
  void(APIENTRY* DrawPixels)(GLsizei, GLsizei, GLenum, GLenum, const void*) = nullptr;
  void(APIENTRY* ReadPixels)(GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, void*) = nullptr;
  void(APIENTRY* WindowPos2i)(GLint, GLint) = nullptr;
  void(APIENTRY* PixelStorei)(GLenum, GLint) = nullptr;
  void(APIENTRY* ReadBuffer)(GLenum) = nullptr;
  void(APIENTRY* Viewport)(GLint, GLint, GLsizei, GLsizei) = nullptr;

  void load() {
    auto get = [](const char* name) {
      void* p = reinterpret_cast<void*>(glfwGetProcAddress(name));
      if (!p) throw std::runtime_error(std::string("castor view: the window's OpenGL has no ") + name);
      return p;
    };
    DrawPixels = reinterpret_cast<decltype(DrawPixels)>(get("glDrawPixels"));
    ReadPixels = reinterpret_cast<decltype(ReadPixels)>(get("glReadPixels"));
    WindowPos2i = reinterpret_cast<decltype(WindowPos2i)>(get("glWindowPos2i"));
    PixelStorei = reinterpret_cast<decltype(PixelStorei)>(get("glPixelStorei"));
    ReadBuffer = reinterpret_cast<decltype(ReadBuffer)>(get("glReadBuffer"));
    Viewport = reinterpret_cast<decltype(Viewport)>(get("glViewport"));
  }
};

struct Glfw {
  Glfw() {
    glfwSetErrorCallback(onGlfwError);
    if (!glfwInit())
      throw InputError("", "view",
                       "cannot open a window: " + g_glfw_error +
                           " (no display: run it on a desktop, through ssh -X, or under xvfb-run; castor render and "
                           "castor.Renderer draw without one)");
  }
  ~Glfw() { glfwTerminate(); }
};

// What the keys and the mouse asked for since the last frame.
struct Controls {
  bool paused = false;
  int steps_asked = 0;  // single steps pressed since the last frame (key repeat can give several)
  bool screenshot = false;
  bool camera_reset = false;
  double speed = 1.0;
  double d_azimuth = 0.0, d_elevation = 0.0, pan_right_px = 0.0, pan_up_px = 0.0, zoom = 1.0;
  bool orbiting = false, panning = false;
  bool redraw = true;  // the window lost its picture (exposed) or the controls changed
  double last_x = 0.0, last_y = 0.0;
  bool moved_camera() const {
    return d_azimuth != 0.0 || d_elevation != 0.0 || pan_right_px != 0.0 || pan_up_px != 0.0 || zoom != 1.0;
  }
};

// A thread has one current context across GLX and EGL (libglvnd refuses a GLX context while an EGL
// one is current): the renderer's EGL context is let go before the window's is made current (the
// renderer makes its own current again when it draws).
void makeWindowCurrent(GLFWwindow* w) {
#if CASTOR_HAVE_EGL
  if (eglGetCurrentContext() != EGL_NO_CONTEXT)
    eglMakeCurrent(eglGetCurrentDisplay(), EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
#endif
  glfwMakeContextCurrent(w);
}

Controls& controls(GLFWwindow* w) { return *static_cast<Controls*>(glfwGetWindowUserPointer(w)); }

extern "C" void onKey(GLFWwindow* w, int key, int, int action, int) {
  if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
  Controls& c = controls(w);
  switch (key) {
    case GLFW_KEY_SPACE: c.paused = !c.paused; break;
    case GLFW_KEY_RIGHT:
    case GLFW_KEY_PERIOD:
      c.paused = true;
      ++c.steps_asked;
      break;
    case GLFW_KEY_EQUAL:
    case GLFW_KEY_KP_ADD:
    case GLFW_KEY_UP: c.speed = std::min(kMaxSpeed, 2.0 * c.speed); break;
    case GLFW_KEY_MINUS:
    case GLFW_KEY_KP_SUBTRACT:
    case GLFW_KEY_DOWN: c.speed = std::max(kMinSpeed, 0.5 * c.speed); break;
    case GLFW_KEY_R: c.camera_reset = true; break;
    case GLFW_KEY_S: c.screenshot = true; break;
    case GLFW_KEY_Q:
    case GLFW_KEY_ESCAPE: glfwSetWindowShouldClose(w, GLFW_TRUE); break;
    default: break;
  }
}

extern "C" void onCursorEnter(GLFWwindow* w, int entered) {
  if (entered) glfwGetCursorPos(w, &controls(w).last_x, &controls(w).last_y);
}

extern "C" void onMouseButton(GLFWwindow* w, int button, int action, int) {
  Controls& c = controls(w);
  const bool down = action == GLFW_PRESS;
  if (button == GLFW_MOUSE_BUTTON_LEFT) c.orbiting = down;
  if (button == GLFW_MOUSE_BUTTON_RIGHT || button == GLFW_MOUSE_BUTTON_MIDDLE) c.panning = down;
  // The drag starts where the last motion event put the pointer (not where the pointer is now:
  // the events of a fast drag may all be waiting already).
}

extern "C" void onCursor(GLFWwindow* w, double x, double y) {
  Controls& c = controls(w);
  const double dx = x - c.last_x, dy = y - c.last_y;
  c.last_x = x;
  c.last_y = y;
  if (c.orbiting) {
    c.d_azimuth -= kOrbitPerPixel_rad * dx;
    c.d_elevation += kOrbitPerPixel_rad * dy;
  } else if (c.panning) {
    c.pan_right_px -= dx;
    c.pan_up_px += dy;
  }
}

extern "C" void onScroll(GLFWwindow* w, double, double dy) { controls(w).zoom *= std::pow(kZoomPerNotch, dy); }

extern "C" void onRefresh(GLFWwindow* w) { controls(w).redraw = true; }

std::string speedText(double speed) {
  char s[16];
  std::snprintf(s, sizeof s, "x%g", speed);
  return s;
}

}  // namespace

void runViewer(const Scenery& scenery, const ViewOptions& o, Source& source) {
  if (!scenery.robot) throw std::invalid_argument("castor view: no robot");
  if (!(o.speed >= kMinSpeed && o.speed <= kMaxSpeed))
    throw InputError("", "--speed", "must be 0.25 to 4 (times real time), not " + std::to_string(o.speed));
  Glfw glfw;
  glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
  glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_API);
  const RenderOptions& ro0 = scenery.options;
  GLFWwindow* window = glfwCreateWindow(ro0.width, ro0.height, ("castor view " + o.window_title).c_str(), nullptr, nullptr);
  if (!window) throw InputError("", "view", "cannot open a window: " + g_glfw_error);
  struct WindowGuard {
    GLFWwindow* w;
    ~WindowGuard() { glfwDestroyWindow(w); }
  } guard{window};
  int fb_w = 0, fb_h = 0;
  glfwGetFramebufferSize(window, &fb_w, &fb_h);
  RenderOptions ro = ro0;
  ro.width = fb_w;
  ro.height = fb_h;

  WindowGl gl;
  makeWindowCurrent(window);
  gl.load();
  glfwSwapInterval(1);
  glfwMakeContextCurrent(nullptr);  // the renderer's context is made current by it, one at a time

  Renderer renderer(*scenery.robot, scenery.webs, ro);
  Controls c;
  c.paused = o.start_paused;
  c.speed = o.speed;
  glfwSetWindowUserPointer(window, &c);
  glfwSetKeyCallback(window, onKey);
  glfwSetMouseButtonCallback(window, onMouseButton);
  glfwSetCursorEnterCallback(window, onCursorEnter);
  glfwGetCursorPos(window, &c.last_x, &c.last_y);
  glfwSetCursorPosCallback(window, onCursor);
  glfwSetScrollCallback(window, onScroll);
  glfwSetWindowRefreshCallback(window, onRefresh);

  std::optional<OrbitCamera> orbit;  // none: the scene's camera mode, as castor render draws it
  const std::size_t row = static_cast<std::size_t>(fb_w) * 4;
  std::vector<std::uint8_t> flipped(row * static_cast<std::size_t>(fb_h)), shot(flipped.size());
  bool reached_pause = o.pause_at_s < 0.0, screenshot_due = false;
  double sim_debt_s = 0.0;  // simulated time owed to the wall clock
  auto last = std::chrono::steady_clock::now();
  std::string last_title;

  while (!glfwWindowShouldClose(window) && source.alive()) {
    const auto now = std::chrono::steady_clock::now();
    const double wall_dt = std::chrono::duration<double>(now - last).count();
    last = now;

    // Step the simulation: real time times the speed, or one step, or to the pause time.
    const double dt = source.dt();
    std::size_t steps = 0;
    if (c.steps_asked > 0) {
      steps = static_cast<std::size_t>(c.steps_asked);
      c.steps_asked = 0;
      sim_debt_s = 0.0;
    } else if (!c.paused && !source.finished()) {
      sim_debt_s = std::min(sim_debt_s + wall_dt * c.speed, kMaxSimPerFrame_s);
      steps = static_cast<std::size_t>(std::floor(sim_debt_s / dt + 1e-9));
      sim_debt_s -= static_cast<double>(steps) * dt;
    } else {
      sim_debt_s = 0.0;
    }
    if (!reached_pause) {
      const double left = (o.pause_at_s - source.time()) / dt;
      const auto to_pause = left > 0.0 ? static_cast<std::size_t>(std::llround(left)) : std::size_t{0};
      if (steps >= to_pause) {
        steps = to_pause;
        reached_pause = true;
        c.paused = true;
        screenshot_due = !o.screenshot_path.empty();
      }
    }
    if (steps > 0 && !source.advance(steps)) break;

    // Nothing new to show (paused, the mouse still): wait for an event instead of drawing again.
    const bool changed = steps > 0 || c.redraw || c.moved_camera() || c.camera_reset || c.screenshot || screenshot_due;
    char title[256];
    std::snprintf(
        title, sizeof title,
        "castor view %s   t = %.3f s   %s   %s   (space pause, right step, +/- speed, drag orbit/pan, wheel zoom, s shot)",
        o.window_title.c_str(), source.time(), speedText(c.speed).c_str(),
        source.finished() ? source.status().c_str()
        : c.paused        ? "paused"
                          : "running");
    if (title != last_title) {
      glfwSetWindowTitle(window, title);
      last_title = title;
    }
    if (!changed) {
      glfwWaitEventsTimeout(c.paused || source.finished() ? 0.25 : kFramePeriod_s);
      continue;
    }
    c.redraw = false;

    // The camera: the scene's mode until the mouse moves it, then an orbit about the body.
    const Frame frame = source.frame();
    const Vec3 body_W = frame.reference.T_W_root.translation();
    if (c.camera_reset) {
      orbit.reset();
      c.camera_reset = false;
    }
    if (c.moved_camera()) {
      if (!orbit) orbit = OrbitCamera::around(placeCamera(ro.camera, body_W, frame.camera_heading_rad), body_W);
      orbit->orbit(c.d_azimuth, c.d_elevation);
      const double metres_per_px = 2.0 * orbit->distance_m * std::tan(0.5 * ro.camera.vertical_fov_rad) / fb_h;
      orbit->pan(c.pan_right_px * metres_per_px, c.pan_up_px * metres_per_px);
      orbit->zoom(c.zoom);
      c.d_azimuth = c.d_elevation = c.pan_right_px = c.pan_up_px = 0.0;
      c.zoom = 1.0;
    }
    renderer.setCamera(orbit ? orbit->rig(body_W, ro.camera.vertical_fov_rad) : ro.camera);
    const ImageView picture = renderer.render(frame);

    // Into the window as it is: rows bottom-up for glDrawPixels.
    for (int y = 0; y < fb_h; ++y)
      std::copy_n(picture.rgba + static_cast<std::size_t>(y) * row, row,
                  flipped.data() + static_cast<std::size_t>(fb_h - 1 - y) * row);
    makeWindowCurrent(window);
    gl.Viewport(0, 0, fb_w, fb_h);
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl.WindowPos2i(0, 0);
    gl.DrawPixels(fb_w, fb_h, GL_RGBA, GL_UNSIGNED_BYTE, flipped.data());
    if (c.screenshot || screenshot_due) {
      // What the window holds (its back buffer, about to be shown), not the renderer's copy.
      gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
      gl.ReadBuffer(GL_BACK);
      gl.ReadPixels(0, 0, fb_w, fb_h, GL_RGBA, GL_UNSIGNED_BYTE, flipped.data());
      for (int y = 0; y < fb_h; ++y)
        std::copy_n(flipped.data() + static_cast<std::size_t>(fb_h - 1 - y) * row, row,
                    shot.data() + static_cast<std::size_t>(y) * row);
      char name[64];
      std::snprintf(name, sizeof name, "castor_view_t%.3fs.png", source.time());
      const std::string path = screenshot_due ? o.screenshot_path : std::string(name);
      glfwMakeContextCurrent(nullptr);
      writePng(ImageView{fb_w, fb_h, shot.data()}, path);
      glfwMakeContextCurrent(window);
      std::printf("castor view: wrote %s (t = %.3f s)\n", path.c_str(), source.time());
      std::fflush(stdout);
      if (screenshot_due && o.close_after_screenshot) glfwSetWindowShouldClose(window, GLFW_TRUE);
      c.screenshot = screenshot_due = false;
    }
    glfwSwapBuffers(window);
    glfwMakeContextCurrent(nullptr);
    const double spent = std::chrono::duration<double>(std::chrono::steady_clock::now() - now).count();
    glfwWaitEventsTimeout(std::max(0.0, kFramePeriod_s - spent));
  }
}

}  // namespace castor::render::live
