// The Bullet side of castor_bench: bare Bullet, the full reference step, the plugin alone, and
// how the reference step's cost grows with links per leg, robots per world and blade elements.

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "bench_util.hpp"
#include "bullet_world.hpp"
#include "castor/reference/reference_simulation.hpp"
#include "robot_variants.hpp"

namespace castor::bench {
namespace {

// ReferenceSimulation seen through the interface swimmingTrackingError needs.
struct ReferenceJoints {
  reference::ReferenceSimulation& sim;
  void step() { sim.step(); }
  double time() const { return sim.time(); }
  double jointPosition(int j) const { return sim.robot().jointPosition(j); }
};

// Steps a ReferenceSimulation of `sc` under the benchmark loop and reports steps per second and
// the joint tracking error; a diverging run is an error, not a number.
void runReference(benchmark::State& state, const scene::Scene& sc) {
  reference::ReferenceSimulation sim(sc);
  for (int i = 0; i < kWarmupSteps; ++i) sim.step();
  for (auto _ : state) sim.step();
  const std::string div = sim.divergence();
  if (!div.empty()) state.SkipWithError(("diverged: " + div).c_str());
  reportRate(state);
  state.counters["tracking_rad"] = sim.maxTrackingError();
  state.counters["joints"] = static_cast<double>(sc.robot.numJoints());
  ReferenceJoints joints{sim};
  state.counters["swim_tracking_rad"] = swimmingTrackingError(joints, sim.gait(), kWarmupSteps);
}

void BM_BareBulletStep(benchmark::State& state) {
  const scene::Scene sc = paperScene();
  SwimmerWorld world(sc, 1, /*fluid=*/false);
  for (int i = 0; i < kWarmupSteps; ++i) world.step();
  for (auto _ : state) world.step();
  reportRate(state);
  state.counters["tracking_rad"] = world.maxTrackingError();
}
BENCHMARK(BM_BareBulletStep);

void BM_ReferenceStep(benchmark::State& state) { runReference(state, paperScene()); }
BENCHMARK(BM_ReferenceStep);

// The same world stepped through btMultiBodyDynamicsWorld::stepSimulation instead of the lean
// MultiBodyStepper: what the lean step saves (the trajectories are bit-identical).
void BM_ReferenceStep_StepSimulation(benchmark::State& state) {
  const scene::Scene sc = paperScene();
  SwimmerWorld world(sc, 1, /*fluid=*/true);
  for (int i = 0; i < kWarmupSteps; ++i) world.stepSimulation();
  for (auto _ : state) world.stepSimulation();
  reportRate(state);
  state.counters["tracking_rad"] = world.maxTrackingError();
}
BENCHMARK(BM_ReferenceStep_StepSimulation);

// The plugin's per-step work (read the link states, force laws, add the wrenches to the
// multibody), at a state reached by swimming. The link states are the robot's, computed once a
// step and shared with the joint drive's feed-forward, which needs them all
// (BulletRobot::currentLinkStates; BM_LinkStates measures that pass): here they are computed on
// the first call and read after, as the second of the step's two users reads them. What the plugin
// adds to a step is this; BM_ReferenceStep - BM_BareBulletStep measures the same thing from
// outside. The wrenches pile up in Bullet's accumulators because no step clears them; that does
// not change the work.
void pluginForces(benchmark::State& state, const scene::Scene& sc) {
  SwimmerWorld world(sc, 1, /*fluid=*/true);
  for (int i = 0; i < kWarmupSteps; ++i) world.step();
  Water& hydro = *world.swimmer(0).water();
  const double t = kWarmupSteps * sc.dt_s;
  for (auto _ : state) hydro.apply(t, sc.dt_s);
  reportRate(state, "calls_per_s");
}
void BM_PluginForces(benchmark::State& state) { pluginForces(state, paperScene()); }
BENCHMARK(BM_PluginForces);

// The paper's forces alone (the feet's lift and drag, the CFD fit and hull damping, buoyancy, the
// hull's added mass), without the three docs/physics.md §4.6 adds: the limbs' drag (eight segments),
// the webs' added mass with its counter-inertia, and the Munk moment. The plugin's 5 % target was
// set on this force set; the two benchmarks give its share of a step with it.
std::vector<std::string> paperForcesOnly() {
  return {"hydro.limb_drag=false", "hydro.foot_added_mass=false", "hydro.munk_moment=false"};
}
void BM_ReferenceStep_PaperForces(benchmark::State& state) { runReference(state, paperScene(paperForcesOnly())); }
BENCHMARK(BM_ReferenceStep_PaperForces);
void BM_PluginForces_PaperForces(benchmark::State& state) { pluginForces(state, paperScene(paperForcesOnly())); }
BENCHMARK(BM_PluginForces_PaperForces);

// The link-state pass the plugin and the drive share: every link's orientation, centre of mass
// and velocities from Bullet's cached joint transforms, once a step.
void BM_LinkStates(benchmark::State& state) {
  const scene::Scene sc = paperScene();
  SwimmerWorld world(sc, 1, /*fluid=*/true);
  for (int i = 0; i < kWarmupSteps; ++i) world.step();
  reference::BulletRobot& robot = world.swimmer(0).robot();
  std::vector<reference::LinkState> states;
  for (auto _ : state) {
    robot.linkStates(states);
    benchmark::DoNotOptimize(states.data());
    benchmark::ClobberMemory();
  }
  reportRate(state, "passes_per_s");
}
BENCHMARK(BM_LinkStates);

void BM_ReferenceStep_LinksPerLeg(benchmark::State& state) {
  const scene::Scene sc = withLinksPerHindLeg(paperScene(), static_cast<int>(state.range(0)));
  runReference(state, sc);
}
BENCHMARK(BM_ReferenceStep_LinksPerLeg)->Arg(3)->Arg(5)->Arg(10)->Arg(15)->Arg(20)->Arg(30)->Arg(40);

void BM_ReferenceStep_Robots(benchmark::State& state) {
  const scene::Scene sc = paperScene();
  const int robots = static_cast<int>(state.range(0));
  SwimmerWorld world(sc, robots, /*fluid=*/true);
  for (int i = 0; i < kWarmupSteps; ++i) world.step();
  for (auto _ : state) world.step();
  reportRate(state);
  state.counters["robot_steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * robots, benchmark::Counter::kIsRate);
  state.counters["tracking_rad"] = world.maxTrackingError();
}
BENCHMARK(BM_ReferenceStep_Robots)->RangeMultiplier(2)->Range(1, 16);

void BM_FootBladeElements(benchmark::State& state) {
  const std::string n = std::to_string(state.range(0));
  runReference(state, paperScene({"feet.left_foot.blade_elements=" + n, "feet.right_foot.blade_elements=" + n}));
}
BENCHMARK(BM_FootBladeElements)->RangeMultiplier(2)->Range(1, 32);

}  // namespace
}  // namespace castor::bench
