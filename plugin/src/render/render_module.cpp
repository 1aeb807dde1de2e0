// The renderer module's two exported functions (render_module_abi.hpp). Everything else in the
// module, castor's own libraries included, is hidden: the castor that loads it keeps its own.

#include <exception>

#include "castor/core/errors.hpp"
#include "castor/render/render_folder.hpp"
#include "render_module_abi.hpp"

#define CASTOR_MODULE_EXPORT extern "C" __attribute__((visibility("default")))

CASTOR_MODULE_EXPORT const char* castor_render_module_tag() {
  static const std::string tag = castor::render::module::tag();
  return tag.c_str();
}

CASTOR_MODULE_EXPORT void castor_render_module_run(const std::string& run_dir, const castor::render::RenderRunOptions& options,
                                                   castor::render::RenderRunResult& result,
                                                   castor::render::module::Error& error) {
  using Kind = castor::render::module::Error::Kind;
  try {
    result = castor::render::renderRunFolder(run_dir, options);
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
    error.message = "the renderer failed with an exception that is not a std::exception";
  }
}
