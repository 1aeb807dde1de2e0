#pragma once
// What the renderer module (libcastor_render.so) and the castor that loads it share: the two
// functions it exports, by name, and how an error crosses back (rethrown by the loader as the
// same castor::InputError or castor::WriteError, so the exit status stays 2 or 4). Both sides
// are built from one tree; the tag below refuses a module built elsewhere, whose types could
// differ in layout.

#include <string>

#include "castor/render/render_request.hpp"

namespace castor::render::module {

inline constexpr const char* kTagSymbol = "castor_render_module_tag";
inline constexpr const char* kRunSymbol = "castor_render_module_run";

struct Error {
  enum class Kind { none, input, write, other };
  Kind kind = Kind::none;
  std::string file, where, detail;  // InputError's parts
  std::string path, held, reason;   // WriteError's parts
  std::string message;              // what() of any other exception
};

using TagFunction = const char* (*)();
using RunFunction = void (*)(const std::string& run_dir, const RenderRunOptions& options, RenderRunResult& result, Error& error);

/// The build (CASTOR_RENDER_MODULE_BUILD, the build tree's path), the compiler and the layouts
/// of the types that cross.
inline std::string tag() {
  return std::string("castor render module 1; build ") + CASTOR_RENDER_MODULE_BUILD + "; " + __VERSION__ + "; sizes " +
         std::to_string(sizeof(RenderRunOptions)) + " " + std::to_string(sizeof(RenderRunResult)) + " " +
         std::to_string(sizeof(Error)) + " " + std::to_string(sizeof(std::string));
}

}  // namespace castor::render::module
