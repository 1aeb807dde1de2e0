// Loading a scene: what each run of a sweep does twice (once when the sweep validates every
// combination before running any, once in the run's own process), so at 10,000 runs its cost
// counts beside the run itself (benchmarks/README.md, "Sweeps"). A sweep loads through its
// LoadCache (the parsed scene tree, robot and meshes kept); a plain load keeps nothing.

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "castor/scene/load_cache.hpp"
#include "castor/scene/scene_loader.hpp"
#include "sweep_run_sets.hpp"

namespace castor::bench {
namespace {

// scenes/alternate.toml with the 15 overrides of one run of sweeps/default_gait.toml.
void BM_LoadScene_SweepRun(benchmark::State& state) {
  const std::string path = std::string(CASTOR_SOURCE_DIR) + "/scenes/alternate.toml";
  const std::vector<scene::Override> sets = defaultGaitRunSets();
  for (auto _ : state) {
    const scene::Scene sc = scene::loadScene(path, sets);
    benchmark::DoNotOptimize(sc.duration_s);
  }
}
BENCHMARK(BM_LoadScene_SweepRun)->Unit(benchmark::kMicrosecond);

// The same through a sweep's cache, filled by a first load outside the timing.
void BM_LoadScene_SweepRun_Cached(benchmark::State& state) {
  const std::string path = std::string(CASTOR_SOURCE_DIR) + "/scenes/alternate.toml";
  const std::vector<scene::Override> sets = defaultGaitRunSets();
  scene::LoadCache cache;
  scene::loadScene(path, sets, cache);
  for (auto _ : state) {
    const scene::Scene sc = scene::loadScene(path, sets, cache);
    benchmark::DoNotOptimize(sc.duration_s);
  }
}
BENCHMARK(BM_LoadScene_SweepRun_Cached)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace castor::bench
