// Tests benchmarks/robot_variants.cpp: the generated legs keep the robot's mass, displaced volume,
// leg length and total knee bend, so BM_ReferenceStep_LinksPerLeg/N changes the cost only.

#include <gtest/gtest.h>

#include <cmath>

#include "bullet_world.hpp"
#include "castor/reference/reference_simulation.hpp"
#include "robot_variants.hpp"

namespace castor::bench {
namespace {

double totalVolume(const scene::Scene& sc) {
  double v = 0.0;
  for (const scene::LinkBuoyancy& b : sc.link_buoyancy) v += b.volume_m3;
  return v;
}

// Distance from the hip to the ankle along the leg, summed over the generated joints' offsets.
double legLength(const scene::Scene& sc, int foot) {
  double l = 0.0;
  const std::vector<int> chain = sc.robot.chainTo(sc.feet[static_cast<std::size_t>(foot)].link);
  for (std::size_t k = 1; k < chain.size(); ++k)
    l += sc.robot.joints[static_cast<std::size_t>(chain[k])].T_LpJ.translation().norm();
  return l;
}

TEST(RobotVariants, ThreeLinksGiveThePaperLegsJointsAndGait) {
  const scene::Scene base = paperScene();
  const scene::Scene sc = withLinksPerHindLeg(base, 3);
  ASSERT_EQ(sc.robot.numJoints(), base.robot.numJoints());
  ASSERT_EQ(sc.robot.links.size(), base.robot.links.size());
  for (std::size_t j = 0; j < base.robot.numJoints(); ++j) {
    const int jj = sc.robot.jointIndex(base.robot.joints[j].name);
    ASSERT_GE(jj, 0) << base.robot.joints[j].name;
    const gait::JointMotion& a = base.joint_motions[j];
    const gait::JointMotion& b = sc.joint_motions[static_cast<std::size_t>(jj)];
    EXPECT_EQ(a.leg, b.leg);
    EXPECT_DOUBLE_EQ(a.offset_rad, b.offset_rad);
    EXPECT_DOUBLE_EQ(a.amplitude_rad, b.amplitude_rad);
    EXPECT_DOUBLE_EQ(a.phase_lag_rad, b.phase_lag_rad);
  }
  for (std::size_t k = 0; k < base.feet.size(); ++k)
    EXPECT_EQ(sc.robot.links[static_cast<std::size_t>(sc.feet[k].link)].name,
              base.robot.links[static_cast<std::size_t>(base.feet[k].link)].name);
}

TEST(RobotVariants, ManyLinksKeepMassVolumeLengthAndKneeBend) {
  const scene::Scene base = paperScene();
  for (int n : {4, 7, 23}) {
    const scene::Scene sc = withLinksPerHindLeg(base, n);
    EXPECT_EQ(sc.robot.numJoints(), base.robot.numJoints() + 2 * static_cast<std::size_t>(n - 3)) << n;
    EXPECT_NEAR(sc.robot.totalMass_kg(), base.robot.totalMass_kg(), 1e-12 * base.robot.totalMass_kg()) << n;
    EXPECT_NEAR(totalVolume(sc), totalVolume(base), 1e-12 * totalVolume(base)) << n;
    for (int foot = 0; foot < static_cast<int>(sc.feet.size()); ++foot) {
      EXPECT_NEAR(legLength(sc, foot), legLength(base, foot), 1e-12) << n;
      // Middle joints share the knee: their offsets and amplitudes sum to the knee's.
      const std::vector<int> chain = sc.robot.chainTo(sc.feet[static_cast<std::size_t>(foot)].link);
      const std::vector<int> base_chain = base.robot.chainTo(base.feet[static_cast<std::size_t>(foot)].link);
      ASSERT_EQ(chain.size(), static_cast<std::size_t>(n));
      double amp = 0.0, off = 0.0;
      for (std::size_t k = 1; k + 1 < chain.size(); ++k) {
        amp += sc.joint_motions[static_cast<std::size_t>(chain[k])].amplitude_rad;
        off += sc.joint_motions[static_cast<std::size_t>(chain[k])].offset_rad;
      }
      const gait::JointMotion& knee = base.joint_motions[static_cast<std::size_t>(base_chain[1])];
      EXPECT_NEAR(amp, knee.amplitude_rad, 1e-12) << n;
      EXPECT_NEAR(off, knee.offset_rad, 1e-12) << n;
    }
  }
}

TEST(RobotVariants, ALongLegRobotSwimsWithoutDiverging) {
  const scene::Scene sc = withLinksPerHindLeg(paperScene(), 40);
  reference::ReferenceSimulation sim(sc);
  for (int k = 0; k < 2000; ++k) sim.step();
  EXPECT_EQ(sim.divergence(), "");
  // The shipped drive is 15 Hz (the light body): tracking 0.038 rad on 40 links with the hull's CFD
  // damping (0.023 with the earlier estimates, 0.019 before the webs' added-mass rate terms, which
  // the drive meets through the plugin's lagged acceleration).
  EXPECT_LT(sim.maxTrackingError(), 0.05);
}

TEST(RobotVariants, RejectsFewerThanThreeLinks) { EXPECT_THROW(withLinksPerHindLeg(paperScene(), 2), std::invalid_argument); }

}  // namespace
}  // namespace castor::bench
