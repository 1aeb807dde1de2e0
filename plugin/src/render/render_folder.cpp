#include "castor/render/render_folder.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <sstream>

#include "castor/core/progress.hpp"
#include "castor/core/errors.hpp"
#include "castor/core/file_checks.hpp"
#include "castor/io/folder_lock.hpp"
#include "castor/io/run_folder.hpp"
#include "castor/render/png_writer.hpp"
#include "castor/render/renderer.hpp"
#include "castor/render/run_data.hpp"
#include "castor/render/thread_cpu.hpp"
#include "castor/render/video_writer.hpp"

namespace castor::render {

namespace fs = std::filesystem;

namespace {

std::string stillPath(const fs::path& video, double t_s) {
  char name[64];
  std::snprintf(name, sizeof name, "_t%.2fs.png", t_s);
  return (video.parent_path() / (video.stem().string() + name)).string();
}

}  // namespace

RenderRunResult renderRunFolder(const std::string& run_dir, const RenderRunOptions& opt) {
  if (const std::string why = whyNotDirectory(run_dir); !why.empty()) throw InputError(run_dir, "", "run folder " + why);
  const fs::path out = opt.out_path.empty() ? fs::path(run_dir) / "video.mp4" : fs::path(opt.out_path);
  const fs::path out_dir = out.parent_path().empty() ? fs::path(".") : out.parent_path();
  if (const std::string why = whyNotDirectory(out_dir.string()); !why.empty())
    throw InputError(out.string(), "--out", "the folder '" + out_dir.string() + "' " + why);
  // Writing into the run folder is part of the run: the folder is locked, and the video and
  // stills join summary.json's record. Writing elsewhere only reads the run folder, under a
  // shared lock so that no run publishes into it meanwhile. Another run's folder is not a place
  // for this run's video.
  std::optional<io::FolderLock> lock;
  std::error_code ec;
  const bool into_run_folder = fs::equivalent(out_dir, run_dir, ec);
  if (!opt.folder_locked) {
    if (into_run_folder) {
      lock.emplace(run_dir, io::FolderLock::Mode::exclusive, "castor render " + run_dir, "");
    } else {
      if (fs::exists(out_dir / "summary.json", ec))
        throw InputError(out.string(), "--out",
                         "the folder '" + out_dir.string() + "' holds another run (it has a summary.json); a video of '" +
                             run_dir + "' there would mix two runs");
      lock.emplace(run_dir, io::FolderLock::Mode::shared, "castor render " + run_dir, "");
    }
  }
  const RunData run = RunData::load(run_dir);
  if (opt.fps < 1 || opt.fps > 240) throw InputError("", "--fps", "frame rate must be 1 to 240, not " + std::to_string(opt.fps));
  for (double t : opt.still_times_s)
    if (!(t >= run.beginTime() - 1e-9 && t <= run.endTime() + 1e-9)) {
      std::ostringstream m;
      m << "t = " << t << " s is outside the run (" << run.beginTime() << " to " << run.endTime() << " s)";
      throw InputError(run_dir, "--still", m.str());
    }

  RenderOptions ro;
  ro.width = opt.width;
  ro.height = opt.height;
  ro.hud = opt.hud;
  ro.arrows = opt.foot_forces;
  ro.msaa_samples = opt.msaa_samples;
  ro.gl = opt.gl;
  ro.floor_z_m = run.floorHeight();
  const fs::path titled = opt.title_dir.empty() ? fs::path(run_dir) : fs::path(opt.title_dir);
  ro.title = titled.lexically_normal().filename().string();
  if (ro.title.empty()) ro.title = titled.lexically_normal().parent_path().filename().string();
  ro.camera.mode = opt.camera;
  ro.camera.distance_m = opt.camera_distance_m;
  if (opt.camera == CameraMode::fixed) ro.camera = run.fixedRig(ro.camera.vertical_fov_rad);

  const auto t0 = std::chrono::steady_clock::now();
  RenderRunResult result;
  // The writer opens the output before any frame is drawn: an unwritable path fails at once.
  std::unique_ptr<VideoWriter> video;
  if (opt.video) {
    VideoOptions vo;
    vo.crf = opt.crf;
    video = std::make_unique<VideoWriter>(out.string(), opt.width, opt.height, opt.fps, vo);
  }
  Renderer renderer(run.robot(), run.webs(), ro);
  result.gl_description = renderer.glDescription();

  for (double t : opt.still_times_s) {
    const std::string path = stillPath(out, t);
    writePng(renderer.render(run.frameAt(t)), path);
    result.still_paths.push_back(path);
  }

  if (video) {
    const std::size_t n = videoFrameCount(run.endTime() - run.beginTime(), opt.fps);
    Progress progress("castor render", opt.progress);
    const auto w0 = std::chrono::steady_clock::now();
    const double draw0 = threadCpuSeconds();
    const std::map<std::string, double> threads0 = threadCpuByName();
    // Frame k is collected after frame k+1 is submitted, so that its rasterising and read-back
    // overlap the next drawing (renderer.hpp). The writer's queue takes it from there.
    auto collectOne = [&] {
      renderer.collect(video->frameBuffer());
      video->commitFrame();
    };
    for (std::size_t k = 0; k < n; ++k) {
      if (opt.stop && opt.stop->load(std::memory_order_relaxed)) {
        result.interrupted = true;
        break;
      }
      const double t = run.beginTime() + static_cast<double>(k) / opt.fps;
      renderer.submit(run.frameAt(t));
      if (renderer.pending() == Renderer::kInFlight) collectOne();
      if ((k & 15) == 0) {
        std::ostringstream d;
        d.precision(1);
        d << std::fixed << "t = " << t << " / " << run.endTime() << " s";
        progress.update(static_cast<double>(k) / static_cast<double>(n), d.str());
      }
    }
    if (!result.interrupted)
      while (renderer.pending() > 0) collectOne();
    const std::map<std::string, double> threads1 = threadCpuByName();
    result.stages.draw_cpu_s = threadCpuSeconds() - draw0;
    const auto llvmpipe = [](const std::map<std::string, double>& m) {
      const auto it = m.find("llvmpipe");
      return it == m.end() ? 0.0 : it->second;
    };
    result.stages.raster_cpu_s = llvmpipe(threads1) - llvmpipe(threads0);
    progress.finish();
    if (!result.interrupted) {
      video->close();
      result.video_path = video->path();
      result.frames = video->framesWritten();
      result.stages.convert_cpu_s = video->stageTimes().convert_cpu_s;
      result.stages.encode_cpu_s = video->stageTimes().encode_cpu_s;
    }
    result.stages.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
    video.reset();  // interrupted: removes the partial file
  }
  if (into_run_folder && !opt.folder_locked) {
    std::vector<std::string> made;
    if (!result.video_path.empty()) made.push_back(fs::path(result.video_path).filename().string());
    for (const auto& p : result.still_paths) made.push_back(fs::path(p).filename().string());
    if (!made.empty()) io::recordFilesInSummary(run_dir, made);
  }
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace castor::render
