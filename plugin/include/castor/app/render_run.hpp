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

#include <atomic>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "castor/render/camera.hpp"
#include "castor/render/gl_backend.hpp"

namespace castor::app {

struct RenderRunOptions {
  std::string out_path;  // the video; "" = <run_dir>/video.mp4. Stills go next to it.
  int width = 960;       // 960x540 renders a 40 s run at 30 fps in about 10 s of CPU here
  int height = 540;
  int fps = 30;
  render::CameraMode camera = render::CameraMode::follow;
  double camera_distance_m = 1.3;     // tracking cameras
  std::vector<double> still_times_s;  // a PNG per time, <out stem>_t<T>s.png
  bool video = true;                  // false: stills only
  bool hud = true;
  bool foot_forces = true;  // arrows, when reference.csv has the force columns
  int msaa_samples = 0;
  int crf = 20;
  render::GlBackend gl = render::GlBackend::automatic;
  bool progress = true;                     // on a terminal only
  const std::atomic<bool>* stop = nullptr;  // set asynchronously to stop; the partial video is removed
  /// The caller holds the run folder's lock and records the files itself (castor run --video,
  /// rendering its staged run). Otherwise renderRun locks the run folder (exclusive when the
  /// output goes into it, and then adds the video and stills to its summary.json; shared when
  /// it only reads it).
  bool folder_locked = false;
  std::string title_dir;  // the folder whose name the overlay shows; "" = the run folder
};

/// CPU seconds of each stage of the video (stills not included), and its wall time.
struct RenderStageTimes {
  double draw_cpu_s = 0.0;     // the calling thread: frames from the run data, OpenGL commands, read-back copies
  double raster_cpu_s = 0.0;   // llvmpipe's rasteriser threads (0 on a GPU)
  double convert_cpu_s = 0.0;  // RGBA to yuv420p
  double encode_cpu_s = 0.0;   // libx264 and the MP4 muxer
  double wall_s = 0.0;         // first frame drawn to the file closed
  double cpu_s() const { return draw_cpu_s + raster_cpu_s + convert_cpu_s + encode_cpu_s; }
};

struct RenderRunResult {
  std::string video_path;  // "" if no video or interrupted
  std::vector<std::string> still_paths;
  std::size_t frames = 0;  // video frames written
  double wall_s = 0.0;
  bool interrupted = false;
  std::string gl_description;  // the OpenGL backend and driver used, Renderer::glDescription()
  RenderStageTimes stages;     // of the video
};

/// Throws castor::InputError (the command line exits 2) for a missing or empty run folder, one
/// whose files do not match its summary.json, one another process is writing, an output path
/// that cannot be written or that is another run's folder, a still time outside the run, or a
/// bad size or frame rate; castor::WriteError (exit 4) if the system refuses a write;
/// std::runtime_error if the renderer module cannot be loaded (naming the paths it tried).
RenderRunResult renderRun(const std::string& run_dir, const RenderRunOptions& options);

/// Number of video frames for a run of `duration_s` at `fps`: round(duration x fps), at least 1.
/// Frame k shows t_begin + k / fps.
inline std::size_t videoFrameCount(double duration_s, int fps) {
  const double n = std::round(duration_s * fps);
  return n < 1.0 ? 1 : static_cast<std::size_t>(n);
}

}  // namespace castor::app
