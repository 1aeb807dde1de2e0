#pragma once
// Helpers shared by the benchmark files.

#include <benchmark/benchmark.h>

#include <string>

namespace castor::bench {

/// Steps taken before timing starts: one gait cycle of the paper scenes, so the start-up ramp is
/// over and the robot paddles at full amplitude.
inline constexpr int kWarmupSteps = 1000;

/// Reports the iterations as a rate (per second of the benchmark's CPU time) under `name`.
inline void reportRate(benchmark::State& state, const char* name = "steps_per_s") {
  state.counters[name] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

}  // namespace castor::bench
