// The live module's exported functions (live_module_abi.hpp): off-screen frames of a running
// simulation, and castor view's window. Everything else in the module is hidden.

#include <exception>
#include <memory>

#include "castor/core/errors.hpp"
#include "castor/render/renderer.hpp"
#include "live_module_abi.hpp"
#include "viewer_window.hpp"

#define CASTOR_MODULE_EXPORT extern "C" __attribute__((visibility("default")))

namespace {

using castor::render::module::Error;

template <class F>
void guarded(Error& error, F&& f) {
  using Kind = Error::Kind;
  try {
    f();
  } catch (const castor::InputError& e) {
    error.kind = Kind::input;
    error.file = e.file();
    error.where = e.where();
    error.detail = e.detail();
  } catch (const castor::WriteError& e) {
    error.kind = Kind::write;
    error.path = e.path();
    error.held = e.held();
    error.reason = e.reason();
  } catch (const std::exception& e) {
    error.kind = Kind::other;
    error.message = e.what();
  } catch (...) {
    error.kind = Kind::other;
    error.message = "the live module failed with an exception that is not a std::exception";
  }
}

}  // namespace

CASTOR_MODULE_EXPORT const char* castor_live_module_tag() {
  static const std::string tag = castor::render::live::tag();
  return tag.c_str();
}

CASTOR_MODULE_EXPORT void* castor_live_renderer_new(const castor::render::live::Scenery& scenery, Error& error) {
  castor::render::Renderer* r = nullptr;
  guarded(error, [&] { r = new castor::render::Renderer(*scenery.robot, scenery.webs, scenery.options); });
  return r;
}

CASTOR_MODULE_EXPORT void castor_live_renderer_render(void* renderer, const castor::render::Frame& frame,
                                                      const castor::render::CameraRig* camera, std::uint8_t* rgb, Error& error) {
  guarded(error, [&] {
    auto& r = *static_cast<castor::render::Renderer*>(renderer);
    if (camera) r.setCamera(*camera);
    const castor::render::ImageView v = r.render(frame);
    const std::size_t n = static_cast<std::size_t>(v.width) * static_cast<std::size_t>(v.height);
    for (std::size_t i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k) rgb[3 * i + static_cast<std::size_t>(k)] = v.rgba[4 * i + static_cast<std::size_t>(k)];
  });
}

CASTOR_MODULE_EXPORT void castor_live_renderer_delete(void* renderer) { delete static_cast<castor::render::Renderer*>(renderer); }

CASTOR_MODULE_EXPORT void castor_live_view(const castor::render::live::Scenery& scenery,
                                           const castor::render::live::ViewOptions& options, castor::render::live::Source& source,
                                           Error& error) {
  guarded(error, [&] { castor::render::live::runViewer(scenery, options, source); });
}
