#pragma once
// castor::app::renderRun done in this process, for a program that links castor::render itself.
// castor::app::renderRun (app/render_run.hpp) reaches the same code through the renderer module,
// libcastor_render.so, loaded when a render is first asked for: a castor that does not render
// then starts without OpenGL, LLVM and FFmpeg (docs/architecture.md §3).
//
//   castor::render::RenderRunOptions o;
//   o.still_times_s = {12.5};
//   castor::render::renderRunFolder("out/alternate", o);

#include <string>

#include "castor/render/render_request.hpp"

namespace castor::render {

/// The contract of castor::app::renderRun: the same errors, files and result.
RenderRunResult renderRunFolder(const std::string& run_dir, const RenderRunOptions& options);

}  // namespace castor::render
