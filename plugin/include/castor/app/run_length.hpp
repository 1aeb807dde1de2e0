#pragma once
// How many steps a run of a scene takes, and the limit on it. A run is bounded before it starts:
// a time step or a theory step small against the duration would otherwise run for hours or
// years with nothing to show until it ends. Past kMaxRunSteps a run needs --allow-long
// (RunOptions::allow_long); past 2^53 steps no run is possible (t = n dt is no longer exact).

#include <cstddef>

#include "castor/scene/scene.hpp"

namespace castor::app {

/// Steps a run may take without --allow-long, per simulator.
constexpr double kMaxRunSteps = 1e8;

/// The steps the reference takes (simulation.duration / simulation.dt) or, for the theory alone,
/// the theory's (its step from theory.max_dt, theory::TheorySimulation::aloneStep).
double runSteps(const scene::Scene& scene, bool theory_alone);

/// InputError naming simulation.dt, or theory.max_dt for the theory alone, when the run would take
/// more than kMaxRunSteps steps and allow_long is false, or more than 2^53 steps at all.
void checkRunLength(const scene::Scene& scene, bool theory_alone, bool allow_long);

}  // namespace castor::app
