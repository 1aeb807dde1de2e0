// One theory-only run of a sweep (sweeps/default_gait.toml: the 40 s alternate scene, 10 ms
// theory steps, the summary only), in this process: the scene loaded with the run's --set list
// through a LoadCache that holds the scene, as the sweep's validation leaves it for the run, then
// run as a sweep's run does (runScene, no reference, no theory.csv). The sweep's target,
// 10,000 such gaits in 3 minutes on 2 cores, is 36 ms of CPU a gait (report.py checks it). A
// sweep forks a fresh process per run, which this leaves out (page faults of the new process,
// fork and exit: benchmarks/sweep_bench.sh times whole sweeps); what it isolates is the run's own
// work, for changes to the theory and the run.

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "castor/app/run.hpp"
#include "castor/scene/load_cache.hpp"
#include "sweep_run_sets.hpp"

namespace castor::bench {
namespace {

void BM_SweepRun_TheoryOnly(benchmark::State& state) {
  const std::string path = std::string(CASTOR_SOURCE_DIR) + "/scenes/alternate.toml";
  const std::vector<scene::Override> sets = defaultGaitRunSets();
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / ("castor_bench_sweep_run_" + std::to_string(::getpid()));
  app::RunOptions o;
  o.progress = false;
  o.reference = false;
  o.records = false;
  scene::LoadCache cache;
  scene::loadScene(path, sets, cache);  // the sweep's validation
  int k = 0;
  for (auto _ : state) {
    o.out_dir = (out / std::to_string(k++)).string();  // a run folder of its own, as in a sweep
    const scene::Scene sc = scene::loadScene(path, sets, cache);
    const app::RunResult r = app::runScene(sc, o);
    if (r.status != app::RunStatus::completed) state.SkipWithError(("the run did not complete: " + r.message).c_str());
  }
  std::error_code ec;
  std::filesystem::remove_all(out, ec);
}
BENCHMARK(BM_SweepRun_TheoryOnly)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace castor::bench
