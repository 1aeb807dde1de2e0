// BM_MuJoCoStep: the paper robot, forces and drive in MuJoCo (mujoco_swimmer.hpp), to set
// beside BM_ReferenceStep in the same run.

#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include "bench_util.hpp"
#include "bullet_world.hpp"
#include "mujoco_swimmer.hpp"

namespace castor::bench {
namespace {

void BM_MuJoCoStep(benchmark::State& state) {
  const scene::Scene sc = paperScene();
  MuJoCoSwimmer sim(sc);
  for (int i = 0; i < kWarmupSteps; ++i) sim.step();
  for (auto _ : state) sim.step();
  if (!sim.rootPosition_W().allFinite()) state.SkipWithError("diverged: the root position is not finite");
  reportRate(state);
  state.counters["tracking_rad"] = sim.maxTrackingError();
  state.counters["swim_tracking_rad"] = swimmingTrackingError(sim, sc.makeGait(), kWarmupSteps);
  state.SetLabel(std::string("MuJoCo ") + mj_versionString());
}
BENCHMARK(BM_MuJoCoStep);

}  // namespace
}  // namespace castor::bench
