#pragma once
// The theory simulator (physics.md 2): the posture model of posture_dynamics.hpp
// integrated on its own, without Bullet, at the scene's time step, so it can run in lockstep
// with the reference and be compared sample by sample.
//
// Integrator: classical fourth-order Runge-Kutta at the scene's dt. The state is only the body's
// (eta, nu): the legs are prescribed analytically by the gait and evaluated exactly at every stage
// time. The right-hand side is smooth but for a few kinks: the web area switches C1-smoothly, the
// foot and damping laws are C1 in the velocity, and the CFD lift fit's -0.5 |u| is C0 where the
// surge speed crosses 0 (during the start-up). It is not stiff at dt = 1 ms: the fastest body mode
// is the rotation damped by the feet's drag, rho C_D A |v| r^2 ~ 1 N m s against ~0.3 kg m^2, a
// time constant ~0.3 s, and RK4 is stable for steps up to about 2.8 tau (~0.8 s here). The global
// error is O(dt^4) away from the kinks, so the theory's own discretisation is orders of magnitude
// under the differences the comparison is meant to show. theory_simulation_test checks the fourth
// order (without the |u| kink, which caps any fixed-step method's order where it is crossed) and
// that the shipped scene at dt = 1 ms is within 1e-8 of a step four times finer; halving the
// reference's dt moves it towards the theory, the theory does not move. Four evaluations a step;
// the added-mass inertia is implicit in the evaluation, so no lag and no filter.
//
// How the right-hand side is evaluated (Evaluation; the rates agree to round-off):
//   tabulated    body_frame_dynamics.hpp from the legs' time-only terms, each instant computed
//                once and, after the start-up ramp, one gait period stored and read back
//                (leg_terms_table.hpp). The default.
//   body_frame   the same without storing a period: every instant's terms are computed once.
//   newton_euler PostureDynamics::evaluate, the straightforward recursion: the reference
//                implementation the others are tested against.
// Joint torques and hip wrenches (legsNow, legsAtStepStart) always come from the straightforward
// recursion, on demand; at a step's end it runs at the body acceleration of the rates the next
// step starts from.
//
// Step. Beside the reference the theory steps with it, at simulation.dt. Alone it may take longer
// steps (theory.max_dt, docs/physics.md §5): the largest not above max_dt that divides the gait's
// period, so that one period of leg terms is still tabulated whatever the frequency. Samples then
// fall between steps and are read from the step's cubic Hermite interpolant (stateAt), built from
// the states and rates at both ends: its error is O(h^4), the order of RK4's own.

#include <cstdint>
#include <memory>
#include <string>

#include "castor/control/gait_modulation.hpp"
#include "castor/io/posture.hpp"
#include "castor/scene/scene.hpp"
#include "castor/theory/body_state.hpp"

namespace castor::theory {

// castor's own (theory/posture_dynamics.hpp, leg_terms_table.hpp): named here, used by castor's
// code and tests, which include their headers.
struct LegOutputs;
struct Rates;
class LegTermsTable;

/// Why the theory cannot follow this scene ("" if it can): it prescribes the joints' motion from
/// the gait, so a scene whose joints are passive (drive.enabled = false) is not one it models.
std::string theoryUnsupported(const scene::Scene& scene);

class TheorySimulation {
 public:
  enum class Evaluation { tabulated, body_frame, newton_euler };

  /// With the scene's [theory] options. The scene must outlive the simulation.
  explicit TheorySimulation(const scene::Scene& scene);
  /// With other options (the ablation), and a step of step_s (0: the scene's simulation.dt). The
  /// scene must outlive the simulation.
  TheorySimulation(const scene::Scene& scene, const scene::TheorySpec& spec, Evaluation evaluation = Evaluation::tabulated,
                   double step_s = 0.0);
  ~TheorySimulation();
  TheorySimulation(const TheorySimulation&) = delete;
  TheorySimulation& operator=(const TheorySimulation&) = delete;

  /// The step of a theory running alone: simulation.dt without theory.max_dt, else the largest
  /// step not above it that divides the gait's period (max_dt itself when the gait has none).
  static double aloneStep(const scene::Scene& scene);

  /// One RK4 step of stepSize().
  void step();
  double stepSize() const;
  double time() const;
  /// The state at t_s within the last step [time() - stepSize(), time()], from the step's cubic
  /// Hermite interpolant (at either end: that end's state exactly).
  BodyState stateAt(double t_s);
  io::PostureSample posture(double t_s, const BodyState& x, const io::PostureSample* previous) const;
  const BodyState& state() const;
  const scene::TheorySpec& spec() const;
  const robot::RobotModel& model() const;

  io::PostureSample posture(const io::PostureSample* previous) const;

  const gait::Gait& gait() const;
  Evaluation evaluation() const;

  /// The gait's modulation when the scene runs a controller ([control], docs/physics.md §4.9),
  /// else null. Once it is active the legs' terms are computed at every instant, not tabulated.
  const std::shared_ptr<control::ModulationSource>& modulation() const;

  /// True once the CFD fit has been used beyond its fitted speed.
  bool cfdExtrapolated() const;

  /// Empty while the state is finite and within the scene's limits; otherwise says what is not.
  std::string divergence() const;

  // The legs and rates (types of theory/posture_dynamics.hpp).
  /// Joint torques, hip wrenches and the body's rates at (t_s, x), by the straightforward recursion
  /// (at the last step's end, at the body-frame rates the next step starts from).
  Rates evaluateLegs(double t_s, const BodyState& x, LegOutputs& legs);
  /// Joint torques and hip wrenches now (time(), state()); evaluated on demand.
  const LegOutputs& legsNow();
  /// The body's rates now (time(), state()): its accelerations, exact for this state, evaluated
  /// with legsNow and cached with it (the IMU's motion, physics.md 4.8).
  const Rates& ratesNow();
  /// The same at the start of the last step, the instant the reference's drive computes the
  /// torque it applies over a step: the reference's recorded torque at t pairs with this one.
  const LegOutputs& legsAtStepStart();
  /// The legs' terms of the body-frame evaluations (tests and benchmarks).
  const LegTermsTable& legTerms() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace castor::theory
