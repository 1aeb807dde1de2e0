// Tests for plugin/src/validation/sensitivity.cpp: each input scales what it names, the run ranks
// the inputs by their effect on the dominant swing and confirms the largest in the reference.
#include <gtest/gtest.h>

#include "castor/scene/scene_loader.hpp"
#include "castor/validation/sensitivity.hpp"

namespace castor::validation {

namespace {

scene::Scene shortScene(const char* file) {
  return scene::loadScene(std::string(CASTOR_SOURCE_DIR) + "/scenes/" + file,
                          {scene::parseOverride("simulation.duration=4"), scene::parseOverride("analysis.settle_time=2")});
}

const SensitivityInput& input(const std::string& name) {
  static const std::vector<SensitivityInput> all = standardSensitivityInputs();
  for (const SensitivityInput& i : all)
    if (i.name == name) return i;
  throw std::runtime_error("no input " + name);
}

}  // namespace

TEST(Sensitivity, EachInputScalesWhatItNames) {
  const scene::Scene base = shortScene("synchronous.toml");
  scene::Scene s = base;
  input("body inertia").scale(s, 0.5);
  EXPECT_NEAR(s.robot.links[0].inertial.inertia_com_L(1, 1), 0.5 * base.robot.links[0].inertial.inertia_com_L(1, 1), 1e-15);
  EXPECT_EQ(s.robot.links[1].inertial.inertia_com_L, base.robot.links[1].inertial.inertia_com_L);
  s = base;
  input("centre-of-buoyancy height").scale(s, 1.5);
  const double z0 = base.robot.links[0].inertial.com_L.z();
  EXPECT_NEAR(s.link_buoyancy[0].centre_L.z() - z0, 1.5 * (base.link_buoyancy[0].centre_L.z() - z0), 1e-15);
  s = base;
  input("gait frequency").scale(s, 1.5);
  EXPECT_DOUBLE_EQ(s.gait.frequency_hz, 1.5 * base.gait.frequency_hz);
  s = base;
  input("foot coefficients").scale(s, 0.5);
  ASSERT_FALSE(s.feet[0].coefficients.table.drag.empty());
  EXPECT_NEAR(s.feet[0].coefficients.table.drag.back(), 0.5 * base.feet[0].coefficients.table.drag.back(), 1e-15);
  s = base;
  input("limb drag").scale(s, 1.5);
  ASSERT_FALSE(s.limb_drag_segments.empty());
  for (std::size_t i = 0; i < s.limb_drag_segments.size(); ++i)
    EXPECT_DOUBLE_EQ(s.limb_drag_segments[i].segment.drag_coefficient, 1.5 * base.limb_drag_segments[i].segment.drag_coefficient);
}

TEST(Sensitivity, RanksInputsAndConfirmsTheLargestInTheReference) {
  const std::vector<scene::Scene> scenes{shortScene("synchronous.toml")};
  const SensitivityResult r = runSensitivity(scenes, {input("added mass"), input("body inertia")}, /*confirm=*/1);
  EXPECT_EQ(r.dominant_axis.at(0), 1);  // synchronous paddling swings most in pitch
  ASSERT_EQ(r.confirmed.size(), 1u);
  EXPECT_EQ(r.confirmed[0], "body inertia");  // halving it moves pitch far more than the added mass does
  for (const SensitivityRow& row : r.rows) {
    if (row.input == "body inertia") {
      ASSERT_EQ(row.reference_deg.size(), 1u);
      // The reference confirms the theory's swing to a few percent.
      EXPECT_NEAR(row.reference_deg[0][1], row.theory_deg[0][1], 0.05 * row.theory_deg[0][1]);
    }
  }
  // Lighter body, larger swing.
  EXPECT_GT(r.rows[2].theory_deg[0][1], r.baseline_theory_deg[0][1]);
  EXPECT_NE(sensitivityMarkdown(r).find("| body inertia | 0.5 |"), std::string::npos);
}

}  // namespace castor::validation
