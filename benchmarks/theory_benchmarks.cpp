// The theory side of castor_bench: one step of the analytic posture model (target: at
// least 1,000,000 steps/s), and the same step with the slower evaluations it is tested against.

#include <benchmark/benchmark.h>

#include <string>

#include "bench_util.hpp"
#include "bullet_world.hpp"
#include "castor/theory/leg_terms_table.hpp"
#include "castor/theory/posture_dynamics.hpp"
#include "castor/theory/theory_simulation.hpp"

namespace castor::bench {
namespace {

using Evaluation = theory::TheorySimulation::Evaluation;

// One RK4 step of theory::TheorySimulation on scenes/alternate.toml with the scene's [theory]
// options (full fidelity). The theory's start-up is two gait cycles, stepped untimed: the ramp,
// then the cycle whose legs' terms the tabulated evaluation stores (leg_terms_table.hpp).
void runTheory(benchmark::State& state, Evaluation evaluation) {
  const scene::Scene sc = paperScene();
  theory::TheorySimulation sim(sc, sc.theory, evaluation);
  for (int i = 0; i < 2 * kWarmupSteps; ++i) sim.step();
  if (evaluation == Evaluation::tabulated && !sim.legTerms().complete())
    state.SkipWithError("the legs' terms of a gait period are not stored after the start-up");
  for (auto _ : state) sim.step();
  const std::string div = sim.divergence();
  if (!div.empty()) state.SkipWithError(("diverged: " + div).c_str());
  reportRate(state);
}

void BM_TheoryStep(benchmark::State& state) { runTheory(state, Evaluation::tabulated); }
BENCHMARK(BM_TheoryStep);

// Every instant's legs' terms computed (once) instead of read from the stored period.
void BM_TheoryStep_BodyFrame(benchmark::State& state) { runTheory(state, Evaluation::body_frame); }
BENCHMARK(BM_TheoryStep_BodyFrame);

// The straightforward Newton-Euler evaluation (PostureDynamics::evaluate) at every stage.
void BM_TheoryStep_NewtonEuler(benchmark::State& state) { runTheory(state, Evaluation::newton_euler); }
BENCHMARK(BM_TheoryStep_NewtonEuler);

}  // namespace
}  // namespace castor::bench
