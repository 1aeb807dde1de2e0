#pragma once
// `castor render` as a library call: renders a finished run folder (run_data.hpp) to an MP4
// (H.264, yuv420p) and PNG stills. The video is a pipeline (nothing but the frames in flight is
// kept): this thread draws frame k+1 while frame k is read back, converted and encoded on the
// writer's threads (video_writer.hpp), so the slowest stage sets the pace.
// `castor run --video` calls it on the folder it has just written.
//
//   castor::app::RenderRunOptions o;
//   o.camera = castor::render::CameraMode::side;
//   o.still_times_s = {12.5};
//   castor::app::renderRun("out/alternate", o);   // out/alternate/video.mp4, video_t12.50s.png
//
// Built when CASTOR_BUILD_RENDER is on; then CASTOR_HAS_RENDER is defined to 1 for users of castor::app.
// The renderer itself is a module, libcastor_render.so, loaded on the first call (found next to
// the program as installed, in the build tree, or at $CASTOR_RENDER_MODULE); a program linking
// castor::render can call castor::render::renderRunFolder (render/render_folder.hpp) instead.

#include <string>

#include "castor/render/render_request.hpp"

namespace castor::app {

// The request and the result are the renderer's (render/render_request.hpp).
using RenderRunOptions = render::RenderRunOptions;
using RenderStageTimes = render::RenderStageTimes;
using RenderRunResult = render::RenderRunResult;
using render::videoFrameCount;

/// Throws castor::InputError (the command line exits 2) for a missing or empty run folder, one
/// whose files do not match its summary.json, one another process is writing, an output path
/// that cannot be written or that is another run's folder, a still time outside the run, or a
/// bad size or frame rate; castor::WriteError (exit 4) if the system refuses a write;
/// std::runtime_error if the renderer module cannot be loaded (naming the paths it tried).
RenderRunResult renderRun(const std::string& run_dir, const RenderRunOptions& options);

}  // namespace castor::app
