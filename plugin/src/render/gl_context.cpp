#include "gl_context.hpp"

#include <cstdio>
#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <vector>

#include "castor/core/errors.hpp"

#if CASTOR_HAVE_OSMESA
#include <GL/osmesa.h>
#endif
#if CASTOR_HAVE_EGL
#include <EGL/egl.h>
#include <EGL/eglext.h>
#endif

namespace castor::render::detail {

namespace {

// The context this thread made current last through either backend. EGL and OSMesa each keep
// their own idea of the current context, but both dispatch through Mesa's one glapi table: after
// eglMakeCurrent, OSMesaGetCurrentContext still names the OSMesa context while OpenGL calls go to
// the EGL one, and eglMakeCurrent of the context EGL thinks current changes nothing. So a context
// taking over from the other backend's releases that one first.
thread_local GlContext* tl_current = nullptr;

void releaseOther(const GlContext* self) {
  if (tl_current && tl_current != self) tl_current->release();
  tl_current = nullptr;
}

#if CASTOR_HAVE_OSMESA
class OsMesaContext final : public GlContext {
 public:
  OsMesaContext(int width, int height)
      : width_(width), height_(height), buffer_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4, 0) {
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           24,
                           OSMESA_STENCIL_BITS,
                           0,
                           OSMESA_PROFILE,
                           OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           3,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           3,
                           0};
    ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!ctx_) throw std::runtime_error("OSMesa cannot create an OpenGL 3.3 core context");
    makeCurrent();
  }
  ~OsMesaContext() override {
    if (OSMesaGetCurrentContext() == ctx_) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    if (tl_current == this) tl_current = nullptr;
    OSMesaDestroyContext(ctx_);
  }
  void makeCurrent() override {
    if (tl_current == this && OSMesaGetCurrentContext() == ctx_) return;
    releaseOther(this);
    // buffer_ is the window-system framebuffer's memory.
    if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_))
      throw std::runtime_error("OSMesaMakeCurrent failed");
    tl_current = this;
  }
  void release() override {
    if (OSMesaGetCurrentContext()) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  }
  void* proc(const char* name) const override { return reinterpret_cast<void*>(OSMesaGetProcAddress(name)); }
  GlBackend backend() const override { return GlBackend::osmesa; }

 private:
  OSMesaContext ctx_ = nullptr;
  int width_, height_;
  std::vector<unsigned char> buffer_;
};
#endif

#if CASTOR_HAVE_EGL
// eglTerminate ends a display for every context on it: each display is shared by all renderers
// of the process and terminated when the last one goes. Two of them: the primary, and the
// secondary on another EGL platform (openDisplay), which Mesa gives a screen of its own.
struct SharedDisplay {
  std::mutex mutex;
  EGLDisplay display = EGL_NO_DISPLAY;
  int users = 0;
};
SharedDisplay& sharedDisplay(bool secondary) {
  static SharedDisplay d[2];
  return d[secondary ? 1 : 0];
}

std::string eglErrorText() {
  char hex[16];
  std::snprintf(hex, sizeof hex, "0x%04x", static_cast<unsigned>(eglGetError()));
  return std::string("EGL error ") + hex;
}

// The first device of EGL_EXT_device_enumeration that is Mesa's software renderer
// (EGL_MESA_device_software), or -1.
long softwareDevice(const std::vector<EGLDeviceEXT>& devices) {
  auto queryString = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(eglGetProcAddress("eglQueryDeviceStringEXT"));
  if (!queryString) return -1;
  for (std::size_t i = 0; i < devices.size(); ++i) {
    const char* ext = queryString(devices[i], EGL_EXTENSIONS);
    if (ext && std::strstr(ext, "EGL_MESA_device_software")) return static_cast<long>(i);
  }
  return -1;
}

// CASTOR_EGL_DEVICE=N: the N-th device of EGL_EXT_device_enumeration on EGL_PLATFORM_DEVICE_EXT
// (a GPU among several); unset: Mesa's surfaceless platform, which takes the first render node
// with a hardware driver and falls back to llvmpipe. `secondary`: a display on the other of the
// two platforms, Mesa's software device on the device platform if the primary is surfaceless,
// the surfaceless platform if it is a device: a second screen with rasteriser threads of its own.
EGLDisplay openDisplay(bool secondary) {
  auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!getPlatformDisplay) throw std::runtime_error("EGL has no eglGetPlatformDisplayEXT");
  const char* device = std::getenv("CASTOR_EGL_DEVICE");
  const bool surfaceless = !device || !*device;
  if (secondary) {
    if (!surfaceless) {
      EGLDisplay d = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
      if (d == EGL_NO_DISPLAY) throw std::runtime_error("EGL has no surfaceless platform (EGL_MESA_platform_surfaceless)");
      return d;
    }
    auto queryDevices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    if (!queryDevices) throw std::runtime_error("EGL has no eglQueryDevicesEXT (EGL_EXT_device_enumeration)");
    EGLint count = 0;
    if (!queryDevices(0, nullptr, &count)) throw std::runtime_error("eglQueryDevicesEXT failed: " + eglErrorText());
    std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
    queryDevices(count, devices.data(), &count);
    const long software = softwareDevice(devices);
    if (software < 0) throw std::runtime_error("EGL lists no software device (EGL_MESA_device_software)");
    EGLDisplay d = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[static_cast<std::size_t>(software)], nullptr);
    if (d == EGL_NO_DISPLAY) throw std::runtime_error("EGL cannot open its software device: " + eglErrorText());
    return d;
  }
  if (surfaceless) {
    EGLDisplay d = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (d == EGL_NO_DISPLAY) throw std::runtime_error("EGL has no surfaceless platform (EGL_MESA_platform_surfaceless)");
    return d;
  }
  char* end = nullptr;
  const long index = std::strtol(device, &end, 10);
  if (*end || index < 0)
    throw InputError("", "CASTOR_EGL_DEVICE", std::string("expected a device number 0, 1, ..., not '") + device + "'");
  auto queryDevices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  if (!queryDevices) throw std::runtime_error("EGL has no eglQueryDevicesEXT (EGL_EXT_device_enumeration)");
  EGLint count = 0;
  if (!queryDevices(0, nullptr, &count)) throw std::runtime_error("eglQueryDevicesEXT failed: " + eglErrorText());
  std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
  queryDevices(count, devices.data(), &count);
  if (index >= count)
    throw InputError("", "CASTOR_EGL_DEVICE",
                     "device " + std::to_string(index) + " does not exist: EGL lists " + std::to_string(count));
  EGLDisplay d = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[static_cast<std::size_t>(index)], nullptr);
  if (d == EGL_NO_DISPLAY) throw std::runtime_error("EGL cannot open device " + std::to_string(index) + ": " + eglErrorText());
  return d;
}

class EglContext final : public GlContext {
 public:
  EglContext(int width, int height, bool secondary) : secondary_(secondary) {
    SharedDisplay& s = sharedDisplay(secondary);
    std::lock_guard<std::mutex> lock(s.mutex);
    if (s.users == 0) {
      EGLDisplay d = openDisplay(secondary);
      EGLint major = 0, minor = 0;
      if (!eglInitialize(d, &major, &minor)) throw std::runtime_error("eglInitialize failed: " + eglErrorText());
      s.display = d;
    }
    display_ = s.display;
    try {
      if (!eglBindAPI(EGL_OPENGL_API)) throw std::runtime_error("EGL has no desktop OpenGL: " + eglErrorText());
      const EGLint config_attribs[] = {EGL_SURFACE_TYPE,
                                       EGL_PBUFFER_BIT,
                                       EGL_RENDERABLE_TYPE,
                                       EGL_OPENGL_BIT,
                                       EGL_RED_SIZE,
                                       8,
                                       EGL_GREEN_SIZE,
                                       8,
                                       EGL_BLUE_SIZE,
                                       8,
                                       EGL_ALPHA_SIZE,
                                       8,
                                       EGL_DEPTH_SIZE,
                                       24,
                                       EGL_NONE};
      EGLint count = 0;
      eglChooseConfig(display_, config_attribs, nullptr, 0, &count);
      std::vector<EGLConfig> configs(static_cast<std::size_t>(std::max(count, 0)));
      if (count < 1 || !eglChooseConfig(display_, config_attribs, configs.data(), count, &count))
        throw std::runtime_error("EGL has no OpenGL pbuffer configuration with RGBA 8 bits and a 24-bit depth buffer");
      // EGL sorts deeper colour first; take exactly 8 bits a channel, 24 of depth, no stencil,
      // as OSMesa's buffer has.
      EGLConfig config = configs[0];
      for (EGLConfig c : configs) {
        EGLint r = 0, g = 0, b = 0, a = 0, depth = 0, stencil = 0;
        eglGetConfigAttrib(display_, c, EGL_RED_SIZE, &r);
        eglGetConfigAttrib(display_, c, EGL_GREEN_SIZE, &g);
        eglGetConfigAttrib(display_, c, EGL_BLUE_SIZE, &b);
        eglGetConfigAttrib(display_, c, EGL_ALPHA_SIZE, &a);
        eglGetConfigAttrib(display_, c, EGL_DEPTH_SIZE, &depth);
        eglGetConfigAttrib(display_, c, EGL_STENCIL_SIZE, &stencil);
        if (r == 8 && g == 8 && b == 8 && a == 8 && depth == 24 && stencil == 0) {
          config = c;
          break;
        }
      }
      const EGLint context_attribs[] = {
          EGL_CONTEXT_MAJOR_VERSION,           3,       EGL_CONTEXT_MINOR_VERSION, 3, EGL_CONTEXT_OPENGL_PROFILE_MASK,
          EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
      ctx_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, context_attribs);
      if (ctx_ == EGL_NO_CONTEXT) throw std::runtime_error("EGL cannot create an OpenGL 3.3 core context: " + eglErrorText());
      const EGLint surface_attribs[] = {EGL_WIDTH, width, EGL_HEIGHT, height, EGL_NONE};
      surface_ = eglCreatePbufferSurface(display_, config, surface_attribs);
      if (surface_ == EGL_NO_SURFACE) {
        const std::string why = eglErrorText();
        eglDestroyContext(display_, ctx_);
        throw std::runtime_error("EGL cannot create a " + std::to_string(width) + " x " + std::to_string(height) +
                                 " pbuffer: " + why);
      }
      ++s.users;
    } catch (...) {
      if (s.users == 0) {
        eglTerminate(s.display);
        s.display = EGL_NO_DISPLAY;
      }
      throw;
    }
    makeCurrent();
  }
  ~EglContext() override {
    if (eglGetCurrentContext() == ctx_) eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (tl_current == this) tl_current = nullptr;
    eglDestroySurface(display_, surface_);
    eglDestroyContext(display_, ctx_);
    SharedDisplay& s = sharedDisplay(secondary_);
    std::lock_guard<std::mutex> lock(s.mutex);
    if (--s.users == 0) {
      eglTerminate(s.display);
      s.display = EGL_NO_DISPLAY;
    }
  }
  void makeCurrent() override {
    if (tl_current == this && eglGetCurrentContext() == ctx_) return;
    releaseOther(this);
    if (!eglMakeCurrent(display_, surface_, surface_, ctx_)) throw std::runtime_error("eglMakeCurrent failed: " + eglErrorText());
    tl_current = this;
  }
  void release() override {
    if (eglGetCurrentContext() != EGL_NO_CONTEXT) eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
  void* proc(const char* name) const override { return reinterpret_cast<void*>(eglGetProcAddress(name)); }
  GlBackend backend() const override { return GlBackend::egl; }

 private:
  bool secondary_ = false;
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext ctx_ = EGL_NO_CONTEXT;
  EGLSurface surface_ = EGL_NO_SURFACE;
};
#endif

std::unique_ptr<GlContext> create(GlBackend b, int width, int height) {
  if (b == GlBackend::egl) {
#if CASTOR_HAVE_EGL
    return std::make_unique<EglContext>(width, height, false);
#else
    throw std::runtime_error("this build has no EGL (libegl-dev was not found)");
#endif
  }
#if CASTOR_HAVE_OSMESA
  return std::make_unique<OsMesaContext>(width, height);
#else
  throw std::runtime_error("this build has no OSMesa (libosmesa6-dev was not found)");
#endif
}

}  // namespace

std::unique_ptr<GlContext> createSecondaryGlContext(const GlContext& primary, int width, int height) {
#if CASTOR_HAVE_EGL
  if (primary.backend() == GlBackend::egl) {
    try {
      return std::make_unique<EglContext>(width, height, true);
    } catch (const std::exception&) {
      return nullptr;
    }
  }
#endif
  (void)primary;
  (void)width;
  (void)height;
  return nullptr;
}

std::unique_ptr<GlContext> createGlContext(GlBackend requested, int width, int height) {
  if (requested != GlBackend::automatic) {
    try {
      return create(requested, width, height);
    } catch (const InputError&) {
      throw;
    } catch (const std::exception& e) {
      throw std::runtime_error(std::string("renderer: ") + glBackendName(requested) + ": " + e.what());
    }
  }
  std::string why;
  for (GlBackend b : {GlBackend::egl, GlBackend::osmesa}) {
    try {
      return create(b, width, height);
    } catch (const InputError&) {
      throw;
    } catch (const std::exception& e) {
      why += std::string(why.empty() ? "" : "; ") + glBackendName(b) + ": " + e.what();
    }
  }
  throw std::runtime_error("renderer: no OpenGL context (" + why + ")");
}

}  // namespace castor::render::detail
