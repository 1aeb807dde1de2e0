#pragma once
// `castor trim` as a library call (physics.md 4.7): finds the ballast (a point mass, negative for
// a float, scene/ballast.hpp) that makes the robot swim level, i.e. zero mean vertical speed and
// zero mean pitch over whole gait cycles after the settle time.
//
// The unknowns are the ballast's mass m and its x; y and z stay where the scene's [ballast] puts
// them (0 without one). The search runs on the theory (fast, and it agrees with the reference to
// hundredths of a degree) as a damped Newton iteration on (m, m x), whose hydrostatic effect is
// smooth through m = 0 (a weight m g or a float's buoyancy -m g, acting at x either way), with a
// forward-difference Jacobian; the rounded result is then run in the reference, and corrected
// there with the last Jacobian if the reference's residuals are outside the tolerances.

#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

#include "castor/scene/scene.hpp"
#include "castor/scene/scene_loader.hpp"

namespace castor::app {

/// The scene cannot be levelled (no ballast within the allowed mass and the hull does it, the
/// iteration does not converge, or a simulation diverges): exit status 3.
class TrimFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct TrimOptions {
  double max_mass_fraction = 0.25;        // |m| <= this times the robot's mass: more is a redesign, not trim
  double theory_tolerance_mps = 0.001;    // the search's target, |mean vertical speed|
  double theory_tolerance_deg = 0.05;     // and |mean pitch|
  double reference_tolerance_mps = 0.01;  // what the reference must confirm
  double reference_tolerance_deg = 1.0;
  int max_iterations = 15;
  int max_reference_corrections = 3;
  const std::atomic<bool>* stop = nullptr;
};

struct TrimEvaluation {
  scene::Ballast ballast;
  double mean_vertical_speed_mps = 0.0;
  double mean_pitch_rad = 0.0;
  std::size_t whole_cycles = 0;
  bool reference = false;  // false: the theory
};

struct TrimResult {
  scene::Ballast ballast;                  // rounded as printed: 0.1 g, 0.01 mm
  std::vector<TrimEvaluation> iterations;  // the Newton iterates (theory), then reference runs
  TrimEvaluation theory;                   // at the result
  TrimEvaluation reference;                // at the result
  int simulations = 0;                     // theory and reference runs in all
};

/// Mean vertical speed and mean pitch of `scene` with ballast `b`, from the theory or the reference.
TrimEvaluation evaluateLevel(const scene::Scene& scene, const scene::Ballast& b, bool reference);

/// Throws InputError if the theory cannot model the scene, TrimFailure if it cannot be levelled.
TrimResult trimScene(const scene::Scene& scene, const TrimOptions& options);

/// A scene file that extends `input_path` with the result's [ballast] (and the --set overrides,
/// as dotted keys), paths relative to `out_path`'s folder, headed by the command that made it.
std::string trimmedSceneText(const std::string& input_path, const std::string& out_path,
                             const std::vector<scene::Override>& overrides, const TrimResult& result, const std::string& command);

/// The [ballast] keys to add, with comments.
std::string ballastToml(const TrimResult& result, const std::string& command);

}  // namespace castor::app
