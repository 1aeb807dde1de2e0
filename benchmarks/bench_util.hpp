#pragma once
// Helpers shared by the benchmark files.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "castor/gait/gait.hpp"

namespace castor::bench {

/// Steps taken before timing starts: one gait cycle of the paper scenes, so the start-up ramp is
/// over and the robot paddles at full amplitude.
inline constexpr int kWarmupSteps = 1000;

/// Reports the iterations as a rate (per second of the benchmark's CPU time) under `name`.
inline void reportRate(benchmark::State& state, const char* name = "steps_per_s") {
  state.counters[name] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

/// Largest |q_d(t) - q(t)| over every joint after each of `steps` further steps (untimed): the
/// tracking while swimming, after the start-up. Sim needs step(), time() and jointPosition(j).
template <class Sim>
double swimmingTrackingError(Sim& sim, const gait::Gait& gait, int steps) {
  double e = 0.0;
  for (int k = 0; k < steps; ++k) {
    sim.step();
    for (std::size_t j = 0; j < gait.numJoints(); ++j)
      e = std::max(e, std::abs(gait.joint(j, sim.time()).q_rad - sim.jointPosition(static_cast<int>(j))));
  }
  return e;
}

}  // namespace castor::bench
