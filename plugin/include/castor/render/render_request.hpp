#pragma once
// What a render of a finished run folder asks for and what it gives back: the options and the
// result of castor::render::renderRunFolder (render/render_folder.hpp), which castor::app::renderRun
// (app/render_run.hpp) reaches through the renderer module with the same types.

#include <atomic>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "castor/render/camera.hpp"
#include "castor/render/gl_backend.hpp"

namespace castor::render {

struct RenderRunOptions {
  std::string out_path;  // the video; "" = <run_dir>/video.mp4. Stills go next to it.
  int width = 960;       // 960x540 renders a 40 s run at 30 fps in about 10 s of CPU here
  int height = 540;
  int fps = 30;
  CameraMode camera = CameraMode::follow;
  double camera_distance_m = 1.3;     // tracking cameras
  std::vector<double> still_times_s;  // a PNG per time, <out stem>_t<T>s.png
  bool video = true;                  // false: stills only
  bool hud = true;
  bool foot_forces = true;  // arrows, when reference.csv has the force columns
  int msaa_samples = 0;
  int crf = 20;
  GlBackend gl = GlBackend::automatic;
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

/// Number of video frames for a run of `duration_s` at `fps`: round(duration x fps), at least 1.
/// Frame k shows t_begin + k / fps.
inline std::size_t videoFrameCount(double duration_s, int fps) {
  const double n = std::round(duration_s * fps);
  return n < 1.0 ? 1 : static_cast<std::size_t>(n);
}

}  // namespace castor::render
