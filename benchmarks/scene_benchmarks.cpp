// Loading a scene: what each run of a sweep does twice (once when the sweep validates every
// combination before running any, once in the run's own process), so at 10,000 runs its cost
// counts beside the run itself (benchmarks/README.md, "Sweeps").

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "castor/scene/scene_loader.hpp"

namespace castor::bench {
namespace {

// scenes/alternate.toml with the 15 overrides of one run of sweeps/default_gait.toml.
void BM_LoadScene_SweepRun(benchmark::State& state) {
  const std::string path = std::string(CASTOR_SOURCE_DIR) + "/scenes/alternate.toml";
  std::vector<scene::Override> sets = {{"theory.max_dt", "0.01"}, {"gait.frequency", "0.93"}};
  for (const char* side : {"left", "right"}) {
    const std::string s = side;
    sets.push_back({"gait.joints." + s + "_hip.offset_deg", "12.5"});
    sets.push_back({"gait.joints." + s + "_hip.amplitude_deg", "31.0"});
    sets.push_back({"gait.joints." + s + "_knee.amplitude_deg", "24.0"});
    sets.push_back({"gait.joints." + s + "_ankle.amplitude_deg", "27.0"});
    sets.push_back({"gait.joints." + s + "_knee.phase_lag_deg", "80.0"});
    sets.push_back({"gait.joints." + s + "_ankle.phase_lag_deg", "150.0"});
  }
  sets.push_back({"analysis.settle_time", "10"});
  for (auto _ : state) {
    const scene::Scene sc = scene::loadScene(path, sets);
    benchmark::DoNotOptimize(sc.duration_s);
  }
}
BENCHMARK(BM_LoadScene_SweepRun)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace castor::bench
