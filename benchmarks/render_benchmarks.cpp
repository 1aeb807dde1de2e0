// BM_RenderFrame/W/H: one frame of the off-screen renderer with readback, the robot,
// its theory ghost, foot-force arrows, floor, particles and overlay all drawn. Frames come from a
// short run of the alternate scene written once per process. llvmpipe renders on its own threads,
// so the rate is per second of wall time (UseRealTime), the time a video waits for.
//
// BM_VideoRun/W/H: `castor render` of that finished run folder (4 s, 120 frames at 30 fps) to an
// MP4 on disk, everything included (meshes, context, encoder set-up), through the pipeline of
// render_run.hpp. Counters: frames per second of wall time, whole call and frame loop; the CPU
// milliseconds per frame of each stage (draw: the calling thread; raster: llvmpipe's threads;
// convert: swscale; encode: libx264's threads and the muxer); and `busy`, the stages' CPU over
// cores x wall time of the frame loop (1 = every core busy all the time; the target
// wall <= 1.1 x CPU / cores is busy >= 0.91). load_1min is the machine's load when it ran.
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "castor/app/render_run.hpp"
#include "castor/app/run.hpp"
#include "castor/render/renderer.hpp"
#include "castor/render/run_data.hpp"
#include "castor/scene/scene_loader.hpp"
#include "keep_freed_heap.hpp"  // tools/: the heap as castor sets it when it renders

namespace {

const std::string& runDir() {
  static const std::string dir = [] {
    static const std::string path =
        (std::filesystem::temp_directory_path() / ("castor_bench_render_run_" + std::to_string(::getpid()))).string();
    std::atexit([] {  // the run folder is the benchmarks' input only
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    });
    const castor::scene::Scene sc = castor::scene::loadScene(
        std::string(CASTOR_SOURCE_DIR) + "/scenes/alternate.toml",
        {castor::scene::parseOverride("simulation.duration=4"), castor::scene::parseOverride("analysis.settle_time=1")});
    castor::app::RunOptions opt;
    opt.out_dir = path;
    opt.progress = false;
    castor::app::runScene(sc, opt);
    return path;
  }();
  return dir;
}

const castor::render::RunData& runData() {
  static const castor::render::RunData data = castor::render::RunData::load(runDir());
  return data;
}

void BM_RenderFrame(benchmark::State& state) {
  const castor::render::RunData& data = runData();
  castor::render::RenderOptions o;
  o.width = static_cast<int>(state.range(0));
  o.height = static_cast<int>(state.range(1));
  castor::tools::keepFreedHeapForRendering();
  castor::render::Renderer renderer(data.robot(), data.webs(), o);
  constexpr int kFrames = 60;  // two seconds at 30 fps, cycled: the robot moves from frame to frame
  std::vector<castor::render::Frame> frames;
  for (int k = 0; k < kFrames; ++k) frames.push_back(data.frameAt(1.5 + k / 30.0));
  for (int k = 0; k < 10; ++k) renderer.render(frames[static_cast<std::size_t>(k)]);  // warm-up
  std::size_t k = 0;
  for (auto _ : state) {
    const castor::render::ImageView img = renderer.render(frames[k++ % kFrames]);
    benchmark::DoNotOptimize(img.rgba);
  }
  state.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderFrame)->Args({640, 480})->Args({1280, 720})->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace

namespace {

double loadAverage() {
  double load = 0.0;
  std::ifstream("/proc/loadavg") >> load;
  return load;
}

void BM_VideoRun(benchmark::State& state) {
  const std::string& dir = runDir();
  castor::app::RenderRunOptions o;
  o.width = static_cast<int>(state.range(0));
  o.height = static_cast<int>(state.range(1));
  o.out_path = dir + "/bench_" + std::to_string(o.width) + "x" + std::to_string(o.height) + ".mp4";
  castor::tools::keepFreedHeapForRendering();
  o.progress = false;
  castor::app::RenderStageTimes sum;
  double call_wall_s = 0.0;
  std::size_t frames = 0;
  for (auto _ : state) {
    const castor::app::RenderRunResult r = castor::app::renderRun(dir, o);
    if (r.frames == 0) state.SkipWithError("no frames written");
    frames += r.frames;
    call_wall_s += r.wall_s;
    sum.draw_cpu_s += r.stages.draw_cpu_s;
    sum.raster_cpu_s += r.stages.raster_cpu_s;
    sum.convert_cpu_s += r.stages.convert_cpu_s;
    sum.encode_cpu_s += r.stages.encode_cpu_s;
    sum.wall_s += r.stages.wall_s;
  }
  const double n = static_cast<double>(frames > 0 ? frames : 1);
  const double cores = static_cast<double>(std::max(1u, std::thread::hardware_concurrency()));
  state.counters["fps_call"] = n / call_wall_s;
  state.counters["fps_frames"] = n / sum.wall_s;
  state.counters["draw_ms"] = 1e3 * sum.draw_cpu_s / n;
  state.counters["raster_ms"] = 1e3 * sum.raster_cpu_s / n;
  state.counters["convert_ms"] = 1e3 * sum.convert_cpu_s / n;
  state.counters["encode_ms"] = 1e3 * sum.encode_cpu_s / n;
  state.counters["cpu_ms"] = 1e3 * sum.cpu_s() / n;
  state.counters["busy"] = sum.cpu_s() / (cores * sum.wall_s);
  state.counters["load_1min"] = loadAverage();
}
BENCHMARK(BM_VideoRun)->Args({640, 480})->Args({960, 540})->Args({1280, 720})->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
