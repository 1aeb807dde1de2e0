// BM_RenderFrame/W/H (issue 5): one frame of the off-screen renderer with readback, the robot,
// its theory ghost, foot-force arrows, floor, particles and overlay all drawn. Frames come from a
// short run of the alternate scene written once per process. llvmpipe renders on its own threads,
// so the rate is per second of wall time (UseRealTime), the time a video waits for.
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <filesystem>
#include <string>

#include "castor/app/run.hpp"
#include "castor/render/renderer.hpp"
#include "castor/render/run_data.hpp"
#include "castor/scene/scene_loader.hpp"

namespace {

const castor::render::RunData& runData() {
  static const castor::render::RunData data = [] {
    const std::string dir = (std::filesystem::temp_directory_path() / ("castor_bench_render_run_" + std::to_string(::getpid()))).string();
    const castor::scene::Scene sc =
        castor::scene::loadScene(std::string(CASTOR_SOURCE_DIR) + "/scenes/alternate.toml",
                                 {castor::scene::parseOverride("simulation.duration=4"),
                                  castor::scene::parseOverride("analysis.settle_time=1")});
    castor::app::RunOptions opt;
    opt.out_dir = dir;
    opt.progress = false;
    castor::app::runScene(sc, opt);
    return castor::render::RunData::load(dir);
  }();
  return data;
}

void BM_RenderFrame(benchmark::State& state) {
  const castor::render::RunData& data = runData();
  castor::render::RenderOptions o;
  o.width = static_cast<int>(state.range(0));
  o.height = static_cast<int>(state.range(1));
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
