// The theory side of castor_bench: one step of the analytic posture model (issue 5 target:
// at least 1,000,000 steps/s).

#include <benchmark/benchmark.h>

#include <string>

#include "bench_util.hpp"
#include "bullet_world.hpp"
#include "castor/theory/theory_simulation.hpp"

namespace castor::bench {
namespace {

// One RK4 step of theory::TheorySimulation on scenes/alternate.toml at full fidelity (the
// scene's [theory] options), after the start-up.
void BM_TheoryStep(benchmark::State& state) {
  const scene::Scene sc = paperScene();
  theory::TheorySimulation sim(sc);
  for (int i = 0; i < kWarmupSteps; ++i) sim.step();
  for (auto _ : state) sim.step();
  const std::string div = sim.divergence();
  if (!div.empty()) state.SkipWithError(("diverged: " + div).c_str());
  reportRate(state);
}
BENCHMARK(BM_TheoryStep);

}  // namespace
}  // namespace castor::bench
