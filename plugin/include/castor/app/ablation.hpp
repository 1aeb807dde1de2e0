#pragma once
// `castor ablation` as a library call: what each of the paper's simplifications costs.
// For each scene the reference runs once and every theory variant steps beside it in lockstep,
// compared online (constant memory), so an ablation over N variants costs one reference run and
// N theory runs. Variants switch the theory's simplifications on one at a time from the theory at
// full fidelity, then together, then the paper's model term for term.

#include <array>
#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "castor/analysis/comparison.hpp"
#include "castor/io/paper_results.hpp"
#include "castor/scene/scene.hpp"

namespace castor::app {

struct AblationVariant {
  std::string name;         // short label for the table
  std::string description;  // what is switched, with the paper's equation
  scene::TheorySpec spec;
  /// Changes the theory's copy of the scene only (the reference keeps the scene as given), for
  /// terms the paper's model leaves out that the theory otherwise shares with the reference.
  std::function<void(scene::Scene&)> theory_scene;
  bool compare_with_paper = false;  // the paper's ADAMS-vs-MATLAB maxima are printed beside this one
};

/// Full fidelity; point masses; diagonal M_RB (3-32); full M_RB (3-31); no body-motion feedback
/// (3-1...3-3); small-angle integration (3-41); foot force at the centre only (3-20); no
/// hydrostatics; no limb drag, no foot added mass, no Munk moment (each force the paper leaves
/// out, left out of the theory alone); the paper-faithful combination of all of them, and the same with hydrostatics
/// kept (without a restoring moment the paper-faithful posture is not bounded).
/// Full fidelity; each of the paper's simplifications alone (point-mass limbs, constant diagonal
/// or full M_RB, legs on a still base, small-angle integration, one foot point, no weight or
/// buoyancy); the paper's five kinematic and inertial simplifications together with hydrostatics
/// kept (the variant the paper's own errors are printed beside) and without; and the paper's model
/// term for term (also without hull damping and added mass, which the paper does not have).
std::vector<AblationVariant> standardAblationVariants();

struct AblationRow {
  AblationVariant variant;
  analysis::ComparisonResult comparison;
  std::array<double, 3> theory_amplitude_rad{};  // roll, pitch, yaw peak-to-peak after the settle time
  std::string message;                           // non-empty if this theory diverged
};

struct AblationResult {
  std::string scene_path;
  gait::GaitType gait = gait::GaitType::alternate;
  bool paper_scene = false;                // the scene's [analysis] paper_scene: the paper's figures are printed beside it
  std::optional<io::PaperMaxError> paper;  // those figures, when the paper gives them for the gait
  double settle_s = 0.0;
  std::array<double, 3> reference_amplitude_rad{};
  std::string reference_message;  // non-empty if the reference diverged (the rows stop there too)
  std::vector<AblationRow> rows;
};

/// Runs the scene's reference once with every variant's theory beside it.
AblationResult runAblation(const scene::Scene& scene, const std::vector<AblationVariant>& variants,
                           const std::atomic<bool>* stop = nullptr);

/// Markdown: one table of maximum and one of RMS posture errors after the settle time, a
/// column per angle and scene, a row per variant, and the variants' descriptions.
std::string ablationMarkdown(const std::vector<AblationResult>& results);

}  // namespace castor::app
