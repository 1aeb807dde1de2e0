#pragma once
// An OpenGL 3.3 core context with no window: Mesa's EGL on the surfaceless platform, or OSMesa.
// Both give llvmpipe on a machine without a GPU driver; EGL is the path that uses a GPU where
// Mesa has a hardware driver (OSMesa is software only, and removed from Mesa as of 25.1). Either
// way the context comes with an off-screen window-system framebuffer, RGBA 8 bits and a 24-bit
// depth buffer (OSMesa's own buffer; an EGL pbuffer), which each backend needs to make a context
// current; the renderer draws into framebuffer objects of its own (renderer.cpp), so this one can
// be small.

#include <memory>
#include <string>

#include "castor/render/renderer.hpp"

namespace castor::render::detail {

class GlContext {
 public:
  virtual ~GlContext() = default;
  /// Makes the context current on the calling thread (cheap when it already is).
  virtual void makeCurrent() = 0;
  /// Makes no context of this backend current on the calling thread.
  virtual void release() = 0;
  /// An OpenGL entry point by name ("glDrawArrays"), or nullptr.
  virtual void* proc(const char* name) const = 0;
  /// egl or osmesa, never automatic.
  virtual GlBackend backend() const = 0;
};

/// `automatic`: EGL, then OSMesa, the first that creates a context. Throws std::runtime_error
/// saying why each asked-for backend failed (InputError for a bad CASTOR_EGL_DEVICE).
/// width, height: the window-system framebuffer's size.
std::unique_ptr<GlContext> createGlContext(GlBackend requested, int width, int height);

/// A context of the same backend on a second screen, which Mesa gives a rasteriser of its own
/// (threads, queue, fences): with EGL, a display on the other platform (surfaceless, or Mesa's
/// software device); nullptr where there is none (OSMesa has one screen per process).
std::unique_ptr<GlContext> createSecondaryGlContext(const GlContext& primary, int width, int height);

}  // namespace castor::render::detail
