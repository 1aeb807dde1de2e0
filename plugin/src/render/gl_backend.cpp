#include "castor/render/gl_backend.hpp"

#include "castor/core/errors.hpp"

namespace castor::render {

GlBackend parseGlBackend(const std::string& name, const std::string& where) {
  if (name == "auto") return GlBackend::automatic;
  if (name == "egl") return GlBackend::egl;
  if (name == "osmesa") return GlBackend::osmesa;
  throw InputError("", where, "expected egl, osmesa or auto, not '" + name + "'");
}

const char* glBackendName(GlBackend b) {
  switch (b) {
    case GlBackend::automatic: return "auto";
    case GlBackend::egl: return "egl";
    case GlBackend::osmesa: return "osmesa";
  }
  return "?";
}

}  // namespace castor::render
