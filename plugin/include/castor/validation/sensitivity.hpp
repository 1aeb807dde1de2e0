#pragma once
// Which uncertain inputs of the robot matter most (`castor validate --sensitivity`): each input
// is scaled by 0.5 and 1.5 one at a time, the theory (fast) gives the posture amplitudes of each
// scene, and the three inputs that move the scenes' dominant swing most are rerun in the reference
// to confirm. It tells a researcher what to measure on the real robot first.

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "castor/scene/scene.hpp"

namespace castor::validation {

struct SensitivityInput {
  std::string name;
  std::function<void(scene::Scene&, double)> scale;  // scales the input by the factor; throws if absent
};

/// Body inertia, foot coefficients, hull damping (linear, quadratic), added mass, limb drag,
/// centre-of-buoyancy height (the hull's, above the body's centre of mass), gait frequency.
std::vector<SensitivityInput> standardSensitivityInputs();

struct SensitivityRow {
  std::string input;
  double factor = 1.0;
  std::vector<std::array<double, 3>> theory_deg;     // per scene: roll, pitch, yaw peak-to-peak after settle
  std::vector<std::array<double, 3>> reference_deg;  // per scene, only for the confirmed inputs (else empty)
  std::string note;                                  // why the row could not run, or a divergence
};

struct SensitivityResult {
  std::vector<std::string> scenes;
  std::vector<int> dominant_axis;  // per scene: 0 roll, 1 pitch, 2 yaw (largest baseline swing)
  std::vector<std::array<double, 3>> baseline_theory_deg, baseline_reference_deg;
  std::vector<SensitivityRow> rows;
  std::vector<std::string> confirmed;  // inputs rerun in the reference, largest effect first
};

SensitivityResult runSensitivity(const std::vector<scene::Scene>& scenes, const std::vector<SensitivityInput>& inputs,
                                 std::size_t confirm = 3);
std::string sensitivityMarkdown(const SensitivityResult& result);

}  // namespace castor::validation
